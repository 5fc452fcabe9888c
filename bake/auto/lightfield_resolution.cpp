#include "auto/lightfield_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "lightfield/container.hpp"
#include "lightfield/slab_geometry.hpp"
#include "lightfield/triangle_mesh.hpp"

namespace bake {

namespace {

std::uint64_t gpu_bytes(const LightFieldResolutionSettings& s, const std::array<int, 2>& camera,
                        const std::array<int, 2>& image) {
  return std::uint64_t(s.slabs) * std::uint64_t(camera[0]) * std::uint64_t(camera[1]) * std::uint64_t(image[0]) *
         std::uint64_t(image[1]) * s.sample_bits / 8;
}

std::string mib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", double(bytes) / double(1 << 20));
  return buf;
}

std::string size_text(const std::array<int, 2>& r) { return std::to_string(r[0]) + "x" + std::to_string(r[1]); }

}  // namespace

LightFieldResolution light_field_resolution(const BakeObject& object, const ResolutionCap& cap,
                                            const LightFieldResolutionSettings& s) {
  LightFieldResolution r;
  r.camera = s.camera;
  std::string why;
  if (s.image[0] > 0 && s.image[1] > 0) {
    r.image = s.image;
    why = "image plane as asked";
  } else if (cap.applies && cap.pixel_size > 0.0) {
    const lightfield::Box3 box = lightfield::bounds(object.surface->tessellate(s.mesh_resolution));
    double window = 0.0;
    for (const lightfield::Slab& slab : lightfield::default_slabs(box))
      window = std::max({window, glm::length(slab.image.edge_a), glm::length(slab.image.edge_b)});
    r.resolvable = std::int64_t(std::ceil(window / cap.pixel_size)) + 1;
    const int m = std::max(1, s.image_multiple);
    const int n = int(std::clamp<std::int64_t>((r.resolvable + m - 1) / m * m, std::max(2, m), 16384));
    r.image = {n, n};
    char buf[160];
    std::snprintf(buf, sizeof buf, "image plane %lld: windows up to %.4g wide, one sample per pixel of %.4g",
                  static_cast<long long>(r.resolvable), window, cap.pixel_size);
    why = buf;
  } else {
    why = "image plane 64 (" + cap.reason + ")";
  }
  // The budget: thin the camera plane first, then the image plane.
  while (gpu_bytes(s, r.camera, r.image) > s.budget_bytes &&
         (r.camera[0] > s.min_camera || r.camera[1] > s.min_camera)) {
    r.budget_binds = true;
    r.camera = {std::max(s.min_camera, r.camera[0] / 2), std::max(s.min_camera, r.camera[1] / 2)};
  }
  if (gpu_bytes(s, r.camera, r.image) > s.budget_bytes) {
    r.budget_binds = true;
    const double per_image = double(s.budget_bytes) / double(gpu_bytes(s, r.camera, {1, 1}));
    const double scale = std::sqrt(per_image / (double(r.image[0]) * double(r.image[1])));
    const int m = std::max(1, s.image_multiple), least = std::max(2, m);
    r.image = {std::max(least, int(std::floor(r.image[0] * scale)) / m * m),
               std::max(least, int(std::floor(r.image[1] * scale)) / m * m)};
  }
  r.gpu_bytes = gpu_bytes(s, r.camera, r.image);
  r.reason = why + "; camera plane " + size_text(r.camera) + ", image plane " + size_text(r.image) + ", " +
             std::to_string(s.slabs) + " slabs: " + mib(r.gpu_bytes) + " on the GPU" +
             (r.budget_binds ? " (thinned to the budget of " + mib(s.budget_bytes) + ", --lightfield-budget)"
                             : " (budget " + mib(s.budget_bytes) + ")");
  return r;
}

}  // namespace bake
