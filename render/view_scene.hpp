// What the viewer shows, read from files only: a bake output folder (manifest.json, see
// bake/io/README.md), a scene file (whose bake output is looked up in out/<name>/), or a plain glTF file.
// Each object gets its display mode here, at load time. No Vulkan here.
#pragma once

#include "render/gltf_model.hpp"
#include "render/image.hpp"
#include "render/svbrdf_scene.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace render {

// One pipeline per display mode in the renderer; the names are those of the manifest format.
enum class DisplayMode { Gltf, Texture, Lightfield, Svbrdf };

const char* display_mode_name(DisplayMode mode);
std::optional<DisplayMode> parse_display_mode(const std::string& name);

// Alpha below this is a hole (the fragment is dropped); at or above 1 - this it is opaque. The
// opaque and translucent passes split fragments at these thresholds.
inline constexpr float kAlphaEpsilon = 1.0f / 1024.0f;

struct BakedTexture {
  std::filesystem::path value_path, error_path, stats_path;
  Image value;  // RGBA, linear, premultiplied (RGB = Ci, A = Oi)
  Image error;  // 1 channel (max over channels of upper - lower); empty when the bake has none
  float max_error = 0.0f;
  bool has_partial_alpha = false;  // some texel has 0 < alpha < 1 (soft edges, translucency)
  bool fully_opaque = true;        // every texel has alpha 1: back faces can never be seen
  // stats.json flattened for display: ("key", "value") pairs in file order.
  std::vector<std::pair<std::string, std::string>> stats;
};

struct BakedLightField;  // render/baked_lightfield.hpp

struct SceneObject {
  std::string name;
  std::string material;  // bake material name ("" for plain glTF)
  std::string shader;
  Model model;
  DisplayMode display = DisplayMode::Gltf;  // chosen at load time
  std::optional<BakedTexture> texture;
  std::shared_ptr<const BakedLightField> lightfield;  // `bake lightfield` output, if any
  std::optional<BakedSvbrdf> svbrdf;                  // the manifest's "svbrdf" entry (BRDF mode)

  // The modes this object can be shown in (what its files provide), the load-time choice first.
  std::vector<DisplayMode> available_modes() const;
  // Whether fragments of this object can be partly transparent in `mode`, so that the renderer
  // must sort them (the translucent pass).
  bool translucent(DisplayMode mode) const;
};

struct CameraHint {
  glm::dvec3 eye{0.0};
  glm::dvec3 target{0.0};
  double fov_y_deg = 45.0;
};

struct ViewScene {
  std::string name;
  std::filesystem::path source;  // what was opened
  std::vector<SceneObject> objects;
  std::optional<CameraHint> camera;  // from the manifest
  std::vector<SceneLight> lights;    // from the manifest (lit display modes)
  Bounds bounds;                     // world space, all objects
  std::vector<std::string> warnings;
};

// Opens a bake output folder, a manifest.json, a scene file (.json with a top-level "name"; its
// bake output is `bake_dir/manifest.json`, `bake_dir/<name>/manifest.json`, `out/<name>/` under
// the working directory, or `out/<name>/` two folders above the scene file), or a .gltf/.glb.
// Throws LoadError with a one-line message on any missing or malformed input.
ViewScene load_view_scene(const std::filesystem::path& input,
                          const std::optional<std::filesystem::path>& bake_dir = std::nullopt);

// Reads one bake manifest (bake/io/README.md).
ViewScene load_manifest(const std::filesystem::path& manifest_file);

// A single glTF file shown in its own materials (display mode Gltf).
ViewScene load_gltf_scene(const std::filesystem::path& gltf_file);

}  // namespace render
