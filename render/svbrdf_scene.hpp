// What the viewer's BRDF mode reads from a bake: the SVBRDF parameter maps of an object
// (bake/svbrdf/maps.hpp: diffuse.exr RGB rho_d + A coverage, specular.exr rho_s, lobe.exr
// a_t a_b psi + A the lobe model, normal.exr the lobe normal in the texel frame (T0, B0, N0), ambient.exr the
// response to ambient light + A opacity, fit_error.exr) and the scene's lights. No Vulkan here.
#pragma once

#include "render/image.hpp"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace render {

// A light of the bake manifest (RenderMan's ambient, distant and point lights).
struct SceneLight {
  enum class Type { Ambient, Distant, Point };
  Type type = Type::Distant;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  glm::dvec3 direction{0.0, 0.0, -1.0};  // distant: where the light travels (to - from)
  glm::dvec3 position{0.0};              // point
};

struct BakedSvbrdf {
  std::filesystem::path diffuse_path, specular_path, lobe_path, normal_path, ambient_path, error_path, stats_path;
  Image diffuse, specular, lobe, normal, ambient;  // RGBA each (missing alpha read as 1)
  Image error;                                     // 1 channel: the fit error (relative RMS)
  float max_error = 0.0f;
  bool has_partial_alpha = false;                          // some covered texel has 0 < opacity < 1
  bool fully_opaque = true;                                // every covered texel has opacity 1
  std::vector<std::pair<std::string, std::string>> stats;  // stats.json flattened for display
};

// Reads the maps named by a manifest's "svbrdf" entry through the bake's one reader
// (io::read_svbrdf_images: channel counts and one size). Throws LoadError with a one-line message.
BakedSvbrdf load_baked_svbrdf(const std::filesystem::path& diffuse, const std::filesystem::path& specular,
                              const std::filesystem::path& lobe, const std::filesystem::path& normal,
                              const std::filesystem::path& ambient, const std::filesystem::path& error,
                              const std::filesystem::path& stats);

}  // namespace render
