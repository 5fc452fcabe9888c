#include "chart_coverage.hpp"

#include <vector>

namespace bake {

sample::ChartMask chartMask(const surface::TextureSurface& surface, std::int64_t width, std::int64_t height) {
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(width * height), 0);
  std::vector<surface::PieceId> pieces;
  const auto w = static_cast<double>(width), h = static_cast<double>(height);
  for (std::int64_t j = 0; j < height; ++j)
    for (std::int64_t i = 0; i < width; ++i) {
      pieces.clear();
      const surface::Rect r{static_cast<double>(i) / w, static_cast<double>(j) / h, static_cast<double>(i + 1) / w,
                            static_cast<double>(j + 1) / h};
      surface.pieces_overlapping(r, pieces);
      covered[static_cast<std::size_t>(j * width + i)] = pieces.empty() ? 0 : 1;
    }
  return sample::ChartMask::fromTexels(width, height, std::move(covered));
}

}  // namespace bake
