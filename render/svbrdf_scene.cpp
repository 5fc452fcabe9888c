#include "render/svbrdf_scene.hpp"

#include "render/load_error.hpp"

namespace render {

BakedSvbrdf load_baked_svbrdf(const std::filesystem::path& diffuse, const std::filesystem::path& specular,
                              const std::filesystem::path& lobe, const std::filesystem::path& normal,
                              const std::filesystem::path& ambient, const std::filesystem::path& error,
                              const std::filesystem::path& stats) {
  BakedSvbrdf b;
  b.diffuse_path = diffuse, b.specular_path = specular, b.lobe_path = lobe, b.normal_path = normal;
  b.ambient_path = ambient, b.error_path = error, b.stats_path = stats;
  b.diffuse = read_image(diffuse, 4);
  b.specular = read_image(specular, 4);
  b.lobe = read_image(lobe, 4);
  b.normal = read_image(normal, 4);
  b.ambient = read_image(ambient, 4);
  b.error = read_image(error, 1);
  for (const auto* p : {&b.specular, &b.lobe, &b.normal, &b.ambient, &b.error})
    if (p->width != b.diffuse.width || p->height != b.diffuse.height)
      throw LoadError(diffuse.parent_path().string() + ": the SVBRDF maps differ in size");
  for (std::size_t k = 0; k < b.error.pixels.size(); ++k) {
    if (b.diffuse.pixels[4 * k + 3] < 0.5f) continue;  // not a fitted texel
    const float a = b.ambient.pixels[4 * k + 3];
    if (a < 1.0f - 1.0f / 1024.0f) b.fully_opaque = false;
    if (a > 1.0f / 1024.0f && a < 1.0f - 1.0f / 1024.0f) b.has_partial_alpha = true;
    if (std::isfinite(b.error.pixels[k])) b.max_error = std::max(b.max_error, b.error.pixels[k]);
  }
  (void)stats;  // flattened by the manifest reader (view_scene.cpp), which owns the JSON helpers
  return b;
}

}  // namespace render
