#include "render/view_scene.hpp"

#include "render/baked_lightfield.hpp"
#include "render/load_error.hpp"
#include "render/manifest_path.hpp"

#include "io/json_io.hpp"
#include "io/manifest.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

template <class Json = json>
Json read_json(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw LoadError(path.string() + ": " + what + " not found");
  std::ifstream in(path);
  if (!in) throw LoadError(path.string() + ": cannot open " + what);
  try {
    return Json::parse(in);
  } catch (const typename Json::exception& e) {
    throw LoadError(path.string() + ": malformed JSON: " + e.what());
  }
}

// Flattens a JSON value into display lines ("key", "value"), recursing into objects; keys keep
// the file's order.
void flatten(const std::string& key, const nlohmann::ordered_json& v,
             std::vector<std::pair<std::string, std::string>>& out) {
  constexpr std::size_t kMaxLines = 64, kMaxArray = 12;
  if (out.size() >= kMaxLines) return;
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      flatten(key.empty() ? it.key() : key + "." + it.key(), it.value(), out);
    return;
  }
  std::string text;
  auto scalar = [](const nlohmann::ordered_json& x) { return x.is_string() ? x.get<std::string>() : x.dump(); };
  if (v.is_array() && !v.empty() && v[0].is_object()) {
    // A table (e.g. per-level sample counts): one line per row, "name value, name value".
    for (std::size_t i = 0; i < v.size() && out.size() < kMaxLines; ++i) {
      std::string row;
      for (auto it = v[i].begin(); it != v[i].end(); ++it)
        row += (row.empty() ? "" : ", ") + it.key() + " " + scalar(it.value());
      out.emplace_back(key + "[" + std::to_string(i) + "]", row);
    }
    return;
  }
  if (v.is_string()) {
    text = v.get<std::string>();
  } else if (v.is_array()) {
    std::ostringstream s;
    s << "[";
    for (std::size_t i = 0; i < v.size() && i < kMaxArray; ++i) {
      if (i) s << ", ";
      s << (v[i].is_string() ? v[i].get<std::string>() : v[i].dump());
    }
    if (v.size() > kMaxArray) s << ", ... (" << v.size() << ")";
    s << "]";
    text = s.str();
  } else {
    text = v.dump();
  }
  out.emplace_back(key, text);
}

// A product's files must come from one bake: its images agree in size with each other and with
// the resolution its statistics record (a set mixed from two bakes is refused, not drawn).
void check_same_size(const Image& image, const fs::path& image_path, const Image& first, const fs::path& first_path) {
  if (image.width != first.width || image.height != first.height)
    throw LoadError(image_path.string() + " is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                    " but " + first_path.string() + " is " + std::to_string(first.width) + "x" +
                    std::to_string(first.height) + ": the files are from different bakes");
}

void check_recorded_resolution(const nlohmann::ordered_json& stats, const fs::path& stats_path, const Image& image,
                               const fs::path& image_path) {
  if (!stats.is_object() || !stats.contains("resolution")) return;
  const auto& r = stats["resolution"];
  if (!r.is_array() || r.size() != 2 || !r[0].is_number_integer() || !r[1].is_number_integer())
    throw LoadError(stats_path.string() + ": \"resolution\" must be [width, height]");
  if (r[0].get<std::int64_t>() != image.width || r[1].get<std::int64_t>() != image.height)
    throw LoadError(stats_path.string() + " records " + std::to_string(r[0].get<std::int64_t>()) + "x" +
                    std::to_string(r[1].get<std::int64_t>()) + " but " + image_path.string() + " is " +
                    std::to_string(image.width) + "x" + std::to_string(image.height) +
                    ": the files are from different bakes");
}

BakedTexture load_baked_texture(const io::ManifestTexture& t, const fs::path& base, const std::string& where,
                                const fs::path& file) {
  auto named = [&](const std::string& name) {
    const std::string what = where + " texture";
    return manifest_path(base, name, file.string() + ": " + what);
  };
  BakedTexture bt;
  bt.value_path = named(t.value);
  bt.value = read_image(bt.value_path, 4);
  for (std::size_t i = 3; i < bt.value.pixels.size(); i += 4) {
    const float a = bt.value.pixels[i];
    if (a < 1.0f - kAlphaEpsilon) bt.fully_opaque = false;
    if (a > kAlphaEpsilon && a < 1.0f - kAlphaEpsilon) bt.has_partial_alpha = true;
  }
  if (!t.error.empty()) {
    bt.error_path = named(t.error);
    bt.error = read_image(bt.error_path, 1);
    check_same_size(bt.error, bt.error_path, bt.value, bt.value_path);
    for (float e : bt.error.pixels)
      if (std::isfinite(e)) bt.max_error = std::max(bt.max_error, e);
  }
  if (!t.stats.empty()) {
    bt.stats_path = named(t.stats);
    const auto stats = read_json<nlohmann::ordered_json>(bt.stats_path, "statistics file");
    check_recorded_resolution(stats, bt.stats_path, bt.value, bt.value_path);
    flatten("", stats, bt.stats);
  }
  return bt;
}

glm::dvec3 dvec3_of(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

SceneLight scene_light(const io::Light& l) {
  SceneLight s;
  switch (l.type) {
    case io::LightType::Ambient:
      s.type = SceneLight::Type::Ambient;
      break;
    case io::LightType::Distant:
      s.type = SceneLight::Type::Distant;
      break;
    case io::LightType::Point:
      s.type = SceneLight::Type::Point;
      break;
  }
  s.direction = dvec3_of(l.direction);
  s.position = dvec3_of(l.position);
  s.color = glm::vec3(dvec3_of(l.color));
  s.intensity = static_cast<float>(l.intensity);
  return s;
}

void finish(ViewScene& scene) {
  for (const SceneObject& o : scene.objects) scene.bounds.add(o.model.bounds);
  for (const SceneObject& o : scene.objects)
    for (const std::string& w : o.model.warnings) scene.warnings.push_back(o.name + ": " + w);
}

}  // namespace

const char* display_mode_name(DisplayMode mode) {
  switch (mode) {
    case DisplayMode::Gltf:
      return "gltf";
    case DisplayMode::Texture:
      return "texture";
    case DisplayMode::Lightfield:
      return "lightfield";
    case DisplayMode::Svbrdf:
      return "svbrdf";
  }
  return "?";
}

std::optional<DisplayMode> parse_display_mode(const std::string& name) {
  for (DisplayMode m : {DisplayMode::Gltf, DisplayMode::Texture, DisplayMode::Lightfield, DisplayMode::Svbrdf})
    if (name == display_mode_name(m)) return m;
  return std::nullopt;
}

std::vector<DisplayMode> SceneObject::available_modes() const {
  std::vector<DisplayMode> modes{display};
  auto add = [&](DisplayMode m) {
    if (std::find(modes.begin(), modes.end(), m) == modes.end()) modes.push_back(m);
  };
  if (texture) add(DisplayMode::Texture);
  if (lightfield) add(DisplayMode::Lightfield);
  if (svbrdf) add(DisplayMode::Svbrdf);
  add(DisplayMode::Gltf);
  return modes;
}

bool SceneObject::translucent(DisplayMode mode) const {
  bool blend = false;
  for (const GltfMaterial& m : model.materials) blend = blend || m.alpha_mode == AlphaMode::Blend;
  if (mode == DisplayMode::Texture && texture) return blend || texture->has_partial_alpha;
  if (mode == DisplayMode::Svbrdf && svbrdf) return blend || svbrdf->has_partial_alpha;
  return blend;
}

ViewScene load_gltf_scene(const fs::path& gltf_file) {
  ViewScene scene;
  scene.source = gltf_file;
  scene.name = gltf_file.stem().string();
  SceneObject object;
  object.name = scene.name;
  object.model = load_gltf(gltf_file);
  object.display = DisplayMode::Gltf;
  scene.objects.push_back(std::move(object));
  finish(scene);
  return scene;
}

// The manifest through the format's one reader (bake/io/manifest.hpp), then every file it names.
ViewScene load_manifest(const fs::path& manifest_file) {
  const fs::path& f = manifest_file;
  std::error_code ec;
  if (!fs::is_regular_file(f, ec)) throw LoadError(f.string() + ": bake manifest not found");
  io::Manifest m;
  try {
    m = io::read_manifest(f);
  } catch (const io::InputError& e) {
    throw LoadError(e.what());  // "<manifest>: <key>: <what is wrong>"
  }
  if (m.objects.empty()) throw LoadError(f.string() + ": manifest has no objects");

  ViewScene scene;
  scene.source = manifest_file;
  scene.name = m.scene;
  const fs::path base = manifest_file.parent_path();
  if (m.has_camera) scene.camera = CameraHint{dvec3_of(m.camera.eye), dvec3_of(m.camera.target), m.camera.fov_y_deg};
  for (const io::Light& l : m.lights) scene.lights.push_back(scene_light(l));
  // More distant and point lights than the BRDF mode holds (glsl::kSvbrdfMaxLights) are kept: the
  // renderer says so once, when it draws a frame that has them (the viewer's --light may change them).
  for (const io::ManifestObject& o : m.objects) {
    SceneObject object;
    object.name = o.name;
    const std::string here = "object '" + object.name + "'";
    object.material = o.material;
    object.shader = o.shader;
    object.model = load_gltf(manifest_path(base, o.gltf, f.string() + ": " + here));
    if (!o.texture.value.empty()) object.texture = load_baked_texture(o.texture, base, here, f);
    if (!o.lightfield.container.empty()) {
      auto lf = std::make_shared<BakedLightField>(load_baked_lightfield(o.lightfield, base, here, f));
      if (!lf->stats_path.empty())
        flatten("", read_json<nlohmann::ordered_json>(lf->stats_path, "statistics file"), lf->stats);
      object.lightfield = std::move(lf);
    }
    if (const auto& s = o.svbrdf) {
      auto path = [&](const std::string& name) {
        return manifest_path(base, name, f.string() + ": " + here + " svbrdf");
      };
      object.svbrdf = load_baked_svbrdf(path(s->diffuse), path(s->specular), path(s->lobe), path(s->normal),
                                        path(s->ambient), path(s->error), path(s->stats));
      const auto stats = read_json<nlohmann::ordered_json>(object.svbrdf->stats_path, "statistics file");
      check_recorded_resolution(stats, object.svbrdf->stats_path, object.svbrdf->diffuse, object.svbrdf->diffuse_path);
      flatten("", stats, object.svbrdf->stats);
    }
    object.display = *parse_display_mode(o.display);  // the reader accepts known modes only
    scene.objects.push_back(std::move(object));
  }
  finish(scene);
  return scene;
}

ViewScene load_view_scene(const fs::path& input, const std::optional<fs::path>& bake_dir) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw LoadError(input.string() + ": file not found");
  if (fs::is_directory(input, ec)) {
    const fs::path manifest = input / "manifest.json";
    if (!fs::is_regular_file(manifest, ec))
      throw LoadError(input.string() + ": not a bake output folder (no manifest.json)");
    return load_manifest(manifest);
  }
  std::string ext = input.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gltf" || ext == ".glb") return load_gltf_scene(input);
  if (ext != ".json")
    throw LoadError(input.string() + ": expected a scene file (.json), a bake output folder or a .gltf/.glb model");

  const json j = read_json(input, "scene file");
  if (j.is_object() && j.contains("format") && j["format"] == "shadebake-bake") return load_manifest(input);
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string())
    throw LoadError(input.string() + ": scene file has no top-level \"name\"");
  const std::string name = j["name"].get<std::string>();
  std::vector<fs::path> candidates;
  if (bake_dir) {
    candidates.push_back(*bake_dir / "manifest.json");
    candidates.push_back(*bake_dir / name / "manifest.json");
  } else {
    candidates.push_back(fs::path("out") / name / "manifest.json");
    candidates.push_back(fs::absolute(input, ec).parent_path().parent_path().parent_path() / "out" / name /
                         "manifest.json");
  }
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec)) return load_manifest(c);
  throw LoadError(input.string() + ": no bake output for scene '" + name + "' (looked for " +
                  candidates.front().string() + "; run `bake texture " + input.string() +
                  "` first or pass --bake-dir)");
}

}  // namespace render
