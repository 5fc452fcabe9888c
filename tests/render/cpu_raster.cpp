#include "cpu_raster.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reftest {

std::vector<std::uint8_t> rasterize_coverage(const std::vector<RefTriangle>& triangles,
                                             const render::OrbitCamera& camera, int width, int height) {
  std::vector<std::uint8_t> mask(std::size_t(width) * height, 0);
  for (const RefTriangle& tri : triangles) {
    glm::dvec3 s[3];
    for (int k = 0; k < 3; ++k) {
      s[k] = camera.project(tri.p[k], width, height);
      if (!(s[k].z > 0.0)) throw std::runtime_error("rasterize_coverage: a vertex is behind the camera");
    }
    // Signed area with y pointing down: negative for a counter-clockwise (front) triangle.
    const double area = (s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y);
    if (area == 0.0) continue;
    if (area > 0.0 && !tri.double_sided) continue;
    const double sign = area < 0.0 ? -1.0 : 1.0;
    const int x0 = std::max(0, int(std::floor(std::min({s[0].x, s[1].x, s[2].x}))));
    const int x1 = std::min(width - 1, int(std::ceil(std::max({s[0].x, s[1].x, s[2].x}))));
    const int y0 = std::max(0, int(std::floor(std::min({s[0].y, s[1].y, s[2].y}))));
    const int y1 = std::min(height - 1, int(std::ceil(std::max({s[0].y, s[1].y, s[2].y}))));
    // Positive inside, whichever the winding.
    auto edge = [&](const glm::dvec3& a, const glm::dvec3& b, double x, double y) {
      return sign * ((b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x));
    };
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        if (edge(s[0], s[1], cx, cy) >= 0.0 && edge(s[1], s[2], cx, cy) >= 0.0 && edge(s[2], s[0], cx, cy) >= 0.0)
          mask[std::size_t(y) * width + x] = 1;
      }
  }
  return mask;
}

}  // namespace reftest
