#include "io/colour.hpp"

#include <algorithm>
#include <cmath>

namespace io {

double srgb_from_linear(double x) {
  if (!(x > 0.0)) return 0.0;  // also NaN
  if (x >= 1.0) return 1.0;
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

std::uint8_t to8bit(double unit) {
  if (!(unit > 0.0)) return 0;
  return static_cast<std::uint8_t>(std::lround(std::min(unit, 1.0) * 255.0));
}

Image8 preview_from_premultiplied(const Image& rgba) {
  Image8 out(rgba.width, rgba.height, 4);
  for (int y = 0; y < rgba.height; ++y)
    for (int x = 0; x < rgba.width; ++x) {
      const double a = std::clamp(static_cast<double>(rgba.at(x, y, 3)), 0.0, 1.0);
      for (int c = 0; c < 3; ++c) {
        const double premultiplied = rgba.at(x, y, c);
        const double straight = a > 0.0 ? premultiplied / a : 0.0;
        out.at(x, y, c) = to8bit(srgb_from_linear(straight));
      }
      out.at(x, y, 3) = to8bit(a);
    }
  return out;
}

void heat_colour(double width, std::uint8_t rgb[3]) {
  static constexpr double ramp[5][3] = {{0, 0, 4}, {87, 16, 110}, {188, 55, 84}, {249, 142, 9}, {252, 255, 164}};
  double t = 0.0;
  if (std::isnan(width) || width >= 1.0) {
    t = 1.0;
  } else if (width > 0.0) {
    t = std::clamp((std::log2(width) - kHeatLowLog2) / -kHeatLowLog2, 0.0, 1.0);
  }
  const double f = t * 4.0;
  const int i = std::min(3, static_cast<int>(f));
  const double w = f - i;
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<std::uint8_t>(std::lround(ramp[i][c] * (1.0 - w) + ramp[i + 1][c] * w));
}

Image8 heat_map(const Image& error, const std::vector<std::uint8_t>& inside) {
  Image8 out(error.width, error.height, 4);
  for (int y = 0; y < error.height; ++y)
    for (int x = 0; x < error.width; ++x) {
      if (!inside[static_cast<std::size_t>(y) * error.width + x]) continue;  // transparent black
      std::uint8_t rgb[3];
      heat_colour(error.at(x, y, 0), rgb);
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb[c];
      out.at(x, y, 3) = 255;
    }
  return out;
}

}  // namespace io
