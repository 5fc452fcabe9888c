#include "image_compare.hpp"

#include "flip.hpp"
#include "test_folder.hpp"

#include "render/image.hpp"

#include "io/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace reftest {

Rgba8 read_png(const std::filesystem::path& path) {
  const render::Image img = render::read_image(path, 4);
  Rgba8 out{img.width, img.height, std::vector<std::uint8_t>(img.pixels.size())};
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    out.pixels[i] = std::uint8_t(std::lround(std::clamp(img.pixels[i], 0.0f, 1.0f) * 255.0f));
  return out;
}

double psnr_rgb(const Rgba8& a, const Rgba8& b, const std::vector<std::uint8_t>* mask) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("psnr_rgb: sizes differ");
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t p = 0; p < std::size_t(a.width) * a.height; ++p) {
    if (mask && !(*mask)[p]) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.pixels[4 * p + c]) - double(b.pixels[4 * p + c]);
      sum += d * d;
      ++n;
    }
  }
  if (n == 0) throw std::invalid_argument("psnr_rgb: nothing to compare");
  const double mse = sum / double(n);
  return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
}

std::vector<std::uint8_t> alpha_mask(const Rgba8& image) {
  std::vector<std::uint8_t> m(std::size_t(image.width) * image.height);
  for (std::size_t p = 0; p < m.size(); ++p) m[p] = image.pixels[4 * p + 3] >= 128 ? 1 : 0;
  return m;
}

double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("iou: sizes differ");
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += (a[i] && b[i]) ? 1 : 0;
    either += (a[i] || b[i]) ? 1 : 0;
  }
  return either == 0 ? 1.0 : double(both) / double(either);
}

std::size_t count(const std::vector<std::uint8_t>& mask) {
  return std::size_t(std::count_if(mask.begin(), mask.end(), [](std::uint8_t v) { return v != 0; }));
}

std::filesystem::path write_failure_images(const std::string& name, const Rgba8& actual, const Rgba8& reference) {
  const std::filesystem::path dir = test_support::test_case_folder();
  io::write_png(dir / (name + "-actual.png"), actual.width, actual.height, 4, actual.pixels);
  io::write_png(dir / (name + "-reference.png"), reference.width, reference.height, 4, reference.pixels);
  if (actual.width == reference.width && actual.height == reference.height) {
    std::vector<std::uint8_t> diff(actual.pixels.size());
    for (std::size_t i = 0; i < diff.size(); ++i)
      diff[i] = (i % 4 == 3)
                    ? 255
                    : std::uint8_t(std::min(255, 4 * std::abs(int(actual.pixels[i]) - int(reference.pixels[i]))));
    io::write_png(dir / (name + "-difference.png"), actual.width, actual.height, 4, diff);
    const Rgba8 heat = flip_heat_map(flip(reference, actual).flip);
    io::write_png(dir / (name + "-flip.png"), heat.width, heat.height, 4, heat.pixels);
  }
  return dir;
}

double report_mean_flip(const std::string& name, const Rgba8& actual, const Rgba8& reference) {
  const double m = mean_flip(reference, actual);
  std::printf("%s: mean FLIP %.4f\n", name.c_str(), m);
  ::testing::Test::RecordProperty(name + "_mean_flip", std::to_string(m));
  return m;
}

::testing::AssertionResult flip_at_most(const std::string& name, const Rgba8& actual, const Rgba8& reference,
                                        double threshold, double* flip_out) {
  if (actual.width != reference.width || actual.height != reference.height)
    return ::testing::AssertionFailure() << name << ": image sizes differ";
  const double m = mean_flip(reference, actual);
  if (flip_out) *flip_out = m;
  std::printf("%s: mean FLIP %.4f (threshold %.3f)\n", name.c_str(), m, threshold);
  ::testing::Test::RecordProperty(name + "_mean_flip", std::to_string(m));
  if (m <= threshold) return ::testing::AssertionSuccess();
  const auto dir = write_failure_images(name, actual, reference);
  return ::testing::AssertionFailure() << name << ": mean FLIP " << m << " > " << threshold
                                       << "; actual, reference, difference and FLIP images in " << dir;
}

}  // namespace reftest
