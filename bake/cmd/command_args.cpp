#include "cmd/command_args.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "scene/bake_object.hpp"
#include "shaders/registry.hpp"

namespace fs = std::filesystem;

namespace bake {

void bad_argument(const std::string& what) { throw io::InputError(what); }

std::vector<std::string> split_on(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string piece;
  std::istringstream in(s);
  while (std::getline(in, piece, sep)) out.push_back(piece);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::array<std::int64_t, 2> parse_size(const std::string& option, const std::string& text, std::int64_t lo,
                                       std::int64_t hi) {
  std::vector<std::string> parts = split_on(text, 'x');
  if (parts.size() == 1) parts.push_back(parts[0]);
  if (parts.size() != 2) bad_argument(option + ": expected N or WxH, got \"" + text + "\"");
  std::array<std::int64_t, 2> r{};
  for (std::size_t k = 0; k < 2; ++k) {
    const double x = parse_number(option, parts[k]);
    if (x != std::floor(x) || x < static_cast<double>(lo) || x > static_cast<double>(hi))
      bad_argument(option + ": sizes must be whole numbers from " + std::to_string(lo) + " to " + std::to_string(hi) +
                   ", got \"" + text + "\"");
    r[k] = static_cast<std::int64_t>(x);
  }
  return r;
}

std::array<double, 4> parse_tolerance(const std::string& option, const std::string& text) {
  const std::vector<std::string> parts = split_on(text, ',');
  if (parts.size() != 1 && parts.size() != 4) bad_argument(option + ": expected a number or r,g,b,a");
  std::array<double, 4> t{};
  for (std::size_t c = 0; c < 4; ++c) {
    t[c] = parse_number(option, parts[parts.size() == 1 ? 0 : c]);
    if (!(t[c] > 0)) bad_argument(option + ": the tolerance must be > 0, got \"" + text + "\"");
  }
  return t;
}

void add_object_options(CLI::App& cmd, ObjectOptions& to) {
  std::string names;
  for (const auto& s : shaders::all_shaders()) names += (names.empty() ? "" : ", ") + s.name;
  cmd.add_option("scene", to.scene, "Scene file (assets/scenes/*.json)");
  cmd.add_option(
      "--model", to.model,
      "One object instead of a scene: a builtin surface (teapot, sphere, plane, cylinder, torus) or a .gltf/.glb file");
  cmd.add_option("--shader", to.shader, "Shader of the single object (" + names + ")");
  // One value per occurrence, any number of occurrences (expected(1) would allow only one in all).
  cmd.add_option("--param", to.params, "Shader parameter name=value (a number, r,g,b, or JSON); repeatable")
      ->allow_extra_args(false);
  cmd.add_option("--material", to.material, "Material name of the single object (default: the shader's name)");
  cmd.add_option("--only", to.only, "Bake only these objects of the scene (repeatable)")->allow_extra_args(false);
  cmd.add_option("--out", to.out, "Output folder (default out); writes <out>/<scene>/...");
}

double parse_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(x))
    bad_argument(option + ": \"" + text + "\" is not a number");
  return x;
}

io::Json parse_param_value(const std::string& name, const std::string& text) {
  try {
    return io::Json::parse(text);
  } catch (const std::exception&) {
  }
  const std::vector<std::string> parts = split_on(text, ',');
  io::Json a = io::Json::array();
  for (const std::string& p : parts) a.push_back(parse_number("--param " + name, p));
  return parts.size() == 1 ? a[0] : a;
}

io::Scene single_object_scene(const ObjectOptions& o) {
  if (o.model.empty() || o.shader.empty())
    bad_argument("give a scene file, or --model and --shader for one object (see --help)");
  io::Scene scene;
  scene.camera = io::default_camera();
  scene.lights = io::default_lights();
  io::Model m;
  m.where = "--model";
  const fs::path p(o.model);
  if (p.extension() == ".gltf" || p.extension() == ".glb") {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) bad_argument("--model: no such file: " + o.model);
    m.gltf = fs::absolute(p);
    m.name = p.stem().string();
  } else {
    m.surface = o.model;
    m.name = o.model;
  }
  if (!io::is_safe_name(m.name)) m.name = "object";
  m.material.where = "--shader/--param";
  m.material.shader = o.shader;
  m.material.name = o.material.empty() ? o.shader : o.material;
  if (!io::is_safe_name(m.material.name))
    bad_argument("--material: names may use letters, digits, '_', '-' and '.' only");
  for (const std::string& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) bad_argument("--param: expected name=value, got \"" + kv + "\"");
    const std::string name = kv.substr(0, eq);
    m.material.params[name] = parse_param_value(name, kv.substr(eq + 1));
  }
  scene.name = m.name + "-" + o.shader;
  if (!io::is_safe_name(scene.name)) scene.name = "object";
  scene.models.push_back(m);
  return scene;
}

io::Scene command_scene(const ObjectOptions& o) {
  if (o.scene.empty()) return single_object_scene(o);
  if (!o.model.empty() || !o.shader.empty() || !o.params.empty())
    bad_argument("give either a scene file or --model/--shader/--param, not both");
  return io::read_scene(o.scene);
}

std::vector<const io::Model*> select_models(const io::Scene& scene, const std::vector<std::string>& only) {
  for (const std::string& name : only)
    if (std::none_of(scene.models.begin(), scene.models.end(), [&](const io::Model& m) { return m.name == name; }))
      bad_argument("--only: the scene has no object \"" + name + "\"");
  std::vector<const io::Model*> selected;
  for (const io::Model& m : scene.models)
    if (only.empty() || std::find(only.begin(), only.end(), m.name) != only.end()) selected.push_back(&m);
  return selected;
}

int run_product_command(const ObjectOptions& o, bool keep_other_objects, const RunSettings& run,
                        const std::function<JobSettings(const io::Scene&, const io::Model&)>& settings_of) {
  Plan plan;
  const int rc = with_exit_code([&] {
    plan.scene = command_scene(o);
    plan.out = o.out;
    plan.keep_other_objects = keep_other_objects;
    for (const io::Model* model : select_models(plan.scene, o.only)) {
      make_bake_object(plan.scene, *model);  // checks the shader, its parameters and the surface
      const JobSettings settings = settings_of(plan.scene, *model);
      std::visit([](const auto& s) { check_settings(s); }, settings);
      plan.jobs.push_back(plan_job(plan.scene, *model, o.out, settings));
    }
  });
  if (rc != 0) return rc;
  return run_plan(plan, run);
}

}  // namespace bake
