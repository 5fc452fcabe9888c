#include "render/svbrdf_scene.hpp"

#include "render/load_error.hpp"

#include "io/json_io.hpp"
#include "io/svbrdf_files.hpp"

namespace render {

BakedSvbrdf load_baked_svbrdf(const std::filesystem::path& diffuse, const std::filesystem::path& specular,
                              const std::filesystem::path& lobe, const std::filesystem::path& normal,
                              const std::filesystem::path& ambient, const std::filesystem::path& error,
                              const std::filesystem::path& stats) {
  BakedSvbrdf b;
  b.diffuse_path = diffuse, b.specular_path = specular, b.lobe_path = lobe, b.normal_path = normal;
  b.ambient_path = ambient, b.error_path = error, b.stats_path = stats;
  io::SvbrdfImages maps;
  try {
    maps = io::read_svbrdf_images({diffuse, specular, lobe, normal, ambient, error});
  } catch (const io::InputError& e) {
    throw LoadError(e.what());
  }
  b.diffuse = with_channels(maps.diffuse, 4);
  b.specular = with_channels(maps.specular, 4);
  b.lobe = with_channels(maps.lobe, 4);
  b.normal = with_channels(maps.normal, 4);
  b.ambient = with_channels(maps.ambient, 4);
  b.error = with_channels(maps.fit_error, 1);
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
