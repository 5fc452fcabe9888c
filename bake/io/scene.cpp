#include "io/scene.hpp"

#include "io/confined_path.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <set>

namespace io {

namespace {

double length(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

std::array<double, 3> non_negative_colour(const JsonNode& n) {
  const auto c = n.vec3();
  for (double x : c)
    if (x < 0) n.fail("colour components must be >= 0");
  return c;
}

glm::dmat4 rotation(const JsonNode& n) {
  const std::vector<double> r = n.numbers();
  if (r.size() != 4) n.fail("expected [angle_deg, axis_x, axis_y, axis_z]");
  const glm::dvec3 axis(r[1], r[2], r[3]);
  if (glm::length(axis) == 0.0) n.fail("rotation axis must not be zero");
  return glm::rotate(glm::dmat4(1.0), glm::radians(r[0]), glm::normalize(axis));
}

BakeSettings parse_bake(const JsonNode& n) {
  n.require_object({"resolution", "tolerance", "arith", "spp", "subtexel", "texel_budget", "dilate"});
  BakeSettings b;
  if (auto r = n.find("resolution")) {
    std::array<std::int64_t, 2> res{};
    if (r->raw().is_array()) {
      if (r->size() != 2) r->fail("expected a number or [width, height]");
      res = {(*r)[0].integer(), (*r)[1].integer()};
    } else {
      res[0] = res[1] = r->integer();
    }
    for (auto x : res)
      if (x < 1 || x > 16384) r->fail("resolution must be between 1 and 16384 texels");
    b.resolution = res;
  }
  if (auto t = n.find("tolerance")) {
    const std::vector<double> v = t->numbers();
    if (v.size() != 1 && v.size() != 4) t->fail("expected a number or [r, g, b, a]");
    std::array<double, 4> tol{};
    for (int c = 0; c < 4; ++c)
      tol[static_cast<std::size_t>(c)] = v.size() == 1 ? v[0] : v[static_cast<std::size_t>(c)];
    for (double x : tol)
      if (!(x > 0)) t->fail("tolerance must be > 0");
    b.tolerance = tol;
  }
  if (auto a = n.find("arith")) {
    const std::string s = a->string();
    if (s != "aa" && s != "ia" && s != "ps") a->fail("expected \"aa\", \"ia\" or \"ps\", got \"" + s + "\"");
    b.arith = s;
  }
  if (auto s = n.find("spp")) {
    b.spp = s->integer();
    if (*b.spp < 1 || *b.spp > 65536) s->fail("spp must be between 1 and 65536");
  }
  if (auto s = n.find("subtexel")) {
    b.subtexel = s->integer();
    if (*b.subtexel < 0 || *b.subtexel > 8) s->fail("subtexel must be between 0 and 8");
  }
  if (auto s = n.find("texel_budget")) {
    b.texel_budget = s->integer();
    if (*b.texel_budget < 1 || *b.texel_budget > 4096) s->fail("texel_budget must be between 1 and 4096");
  }
  if (auto s = n.find("dilate")) {
    b.dilate = s->integer();
    if (*b.dilate < 0 || *b.dilate > 64) s->fail("dilate must be between 0 and 64");
  }
  return b;
}

Camera parse_camera(const JsonNode& n) {
  n.require_object({"eye", "target", "up", "fov_y_deg", "distance", "viewport"});
  Camera c;
  c.eye = n.at("eye").vec3();
  c.target = n.at("target").vec3();
  if (auto u = n.find("up")) c.up = u->vec3();
  if (auto f = n.find("fov_y_deg")) {
    c.fov_y_deg = f->number();
    if (!(c.fov_y_deg > 0 && c.fov_y_deg < 180)) f->fail("fov_y_deg must be between 0 and 180");
  }
  const std::array<double, 3> view{c.target[0] - c.eye[0], c.target[1] - c.eye[1], c.target[2] - c.eye[2]};
  if (length(view) == 0) n.fail("eye and target must differ");
  const std::array<double, 3> cross{view[1] * c.up[2] - view[2] * c.up[1], view[2] * c.up[0] - view[0] * c.up[2],
                                    view[0] * c.up[1] - view[1] * c.up[0]};
  if (!(length(cross) > 1e-12 * length(view) * length(c.up))) {
    if (n.has("up")) n.at("up").fail("up must not be parallel to the view direction");
    n.fail("the default up [0, 1, 0] is parallel to the view direction: give \"up\"");
  }
  if (auto d = n.find("distance")) {
    const std::vector<double> v = d->numbers();
    if (v.size() != 2 || !(v[0] > 0) || !(v[1] >= v[0]))
      d->fail("expected [closest, farthest] with 0 < closest <= farthest");
    c.distance = std::array<double, 2>{v[0], v[1]};
  }
  if (auto v = n.find("viewport")) {
    v->require_array();
    if (v->size() != 2) v->fail("expected [width, height]");
    const std::array<std::int64_t, 2> vp{(*v)[0].integer(), (*v)[1].integer()};
    if (vp[0] < 1 || vp[1] < 1 || vp[0] > 65536 || vp[1] > 65536) v->fail("viewport sizes must be between 1 and 65536");
    c.viewport = vp;
  }
  return c;
}

Light parse_light(const JsonNode& n) {
  if (!n.is_object()) n.fail("expected an object");
  const std::string type = n.at("type").string();
  Light l;
  if (type == "ambient") {
    n.require_object({"type", "color", "intensity"});
    l.type = LightType::Ambient;
  } else if (type == "distant") {
    n.require_object({"type", "color", "intensity", "direction"});
    l.type = LightType::Distant;
    l.direction = n.at("direction").vec3();
    if (length(l.direction) == 0) n.at("direction").fail("direction must not be zero");
  } else if (type == "point") {
    n.require_object({"type", "color", "intensity", "position"});
    l.type = LightType::Point;
    l.position = n.at("position").vec3();
  } else {
    n.at("type").fail("unknown light type \"" + type + "\" (expected ambient, distant or point)");
  }
  if (auto c = n.find("color")) l.color = non_negative_colour(*c);
  if (auto i = n.find("intensity")) {
    l.intensity = i->number();
    if (l.intensity < 0) i->fail("intensity must be >= 0");
  }
  return l;
}

MaterialSpec parse_material(const JsonNode& n) {
  n.require_object({"name", "shader", "params", "shader_transform"});
  MaterialSpec m;
  m.where = n.where();
  m.shader = n.at("shader").string();
  if (m.shader.empty()) n.at("shader").fail("must not be empty");
  m.name = m.shader;
  if (auto nm = n.find("name")) {
    m.name = nm->string();
    if (!is_safe_name(m.name)) nm->fail("names may use letters, digits, '_', '-' and '.' only");
  }
  if (auto p = n.find("params")) {
    if (!p->is_object()) p->fail("expected an object of parameter values");
    for (auto it = p->raw().begin(); it != p->raw().end(); ++it) {
      if (!it.key().empty() && it.key()[0] == '_') continue;
      p->at(it.key().c_str()).numbers();  // a number or an array of numbers
      m.params[it.key()] = it.value();
    }
  }
  if (auto t = n.find("shader_transform")) m.shader_from_object = parse_transform(*t);
  return m;
}

Model parse_model(const JsonNode& n, const std::filesystem::path& folder) {
  n.require_object({"name", "surface", "gltf", "transform", "material", "bake"});
  Model m;
  m.where = n.where();
  m.name = n.at("name").string();
  if (!is_safe_name(m.name))
    n.at("name").fail("names may use letters, digits, '_', '-' and '.' only, not starting with '.'");
  const bool has_surface = n.has("surface"), has_gltf = n.has("gltf");
  if (has_surface == has_gltf) n.fail("give exactly one of \"surface\" (a builtin surface) or \"gltf\" (a file)");
  if (has_surface) {
    m.surface = n.at("surface").string();
    if (m.surface.empty()) n.at("surface").fail("must not be empty");
  } else {
    const JsonNode g = n.at("gltf");
    // The one rule for files an input names (confined_path.hpp): inside the scene file's folder.
    try {
      m.gltf = resolve_inside(folder.empty() ? std::filesystem::path(".") : folder, g.string(), g.string());
    } catch (const ConfinementError& e) {
      g.fail(e.what());
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(m.gltf, ec)) g.fail("no such file: " + g.string());
  }
  if (auto t = n.find("transform")) m.world_from_object = parse_transform(*t);
  m.material = parse_material(n.at("material"));
  if (auto b = n.find("bake")) m.bake = parse_bake(*b);
  return m;
}

}  // namespace

glm::dmat4 parse_transform(const JsonNode& n) {
  if (n.has("matrix")) {
    n.require_object({"matrix"});
    const JsonNode m = n.at("matrix");
    const std::vector<double> v = m.numbers();
    if (v.size() != 16) m.fail("expected 16 numbers (column-major, as glTF)");
    glm::dmat4 r(1.0);
    for (int c = 0; c < 4; ++c)
      for (int row = 0; row < 4; ++row) r[c][row] = v[static_cast<std::size_t>(4 * c + row)];
    if (r[0][3] != 0 || r[1][3] != 0 || r[2][3] != 0 || r[3][3] != 1)
      m.fail("expected an affine matrix (last row 0, 0, 0, 1)");
    if (!(std::abs(glm::determinant(r)) > 0)) m.fail("matrix is singular");
    return r;
  }
  n.require_object({"translate", "rotate", "scale"});
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (auto tr = n.find("translate")) {
    const auto v = tr->vec3();
    t = glm::translate(glm::dmat4(1.0), glm::dvec3(v[0], v[1], v[2]));
  }
  if (auto ro = n.find("rotate")) {
    ro->require_array();
    if (ro->size() > 0 && (*ro)[0].raw().is_array()) {
      for (std::size_t i = 0; i < ro->size(); ++i) r = rotation((*ro)[i]) * r;
    } else {
      r = rotation(*ro);
    }
  }
  if (auto sc = n.find("scale")) {
    const std::vector<double> v = sc->numbers();
    if (v.size() != 1 && v.size() != 3) sc->fail("expected a number or [sx, sy, sz]");
    const glm::dvec3 f = v.size() == 1 ? glm::dvec3(v[0]) : glm::dvec3(v[0], v[1], v[2]);
    if (f.x == 0 || f.y == 0 || f.z == 0) sc->fail("scale factors must not be zero");
    s = glm::scale(glm::dmat4(1.0), f);
  }
  return t * r * s;
}

bool is_safe_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  for (char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

BakeSettings BakeSettings::over(const BakeSettings& base) const {
  BakeSettings r = base;
  if (resolution) r.resolution = resolution;
  if (tolerance) r.tolerance = tolerance;
  if (arith) r.arith = arith;
  if (spp) r.spp = spp;
  if (subtexel) r.subtexel = subtexel;
  if (texel_budget) r.texel_budget = texel_budget;
  if (dilate) r.dilate = dilate;
  return r;
}

Scene parse_scene(const Json& document, const std::filesystem::path& file) {
  const JsonNode root(document, file.string(), "");
  root.require_object({"format", "version", "name", "camera", "lights", "bake", "models"});
  if (root.at("format").string() != "shadebake-scene") root.at("format").fail("expected \"shadebake-scene\"");
  if (root.at("version").integer() != 1) root.at("version").fail("unsupported version (this bake reads version 1)");
  Scene scene;
  scene.file = file;
  scene.name = root.at("name").string();
  if (!is_safe_name(scene.name))
    root.at("name").fail("names may use letters, digits, '_', '-' and '.' only, not starting with '.'");
  scene.camera = parse_camera(root.at("camera"));
  const JsonNode lights = root.at("lights");
  lights.require_array();
  for (std::size_t i = 0; i < lights.size(); ++i) scene.lights.push_back(parse_light(lights[i]));
  if (auto b = root.find("bake")) scene.bake = parse_bake(*b);
  const JsonNode models = root.at("models");
  models.require_array();
  if (models.size() == 0) models.fail("a scene needs at least one model");
  std::set<std::string> names;
  for (std::size_t i = 0; i < models.size(); ++i) {
    scene.models.push_back(parse_model(models[i], file.parent_path()));
    if (!names.insert(scene.models.back().name).second)
      models[i].at("name").fail("duplicate model name \"" + scene.models.back().name + "\"");
  }
  return scene;
}

Scene read_scene(const std::filesystem::path& path) { return parse_scene(read_json_file(path), path); }

std::vector<Light> default_lights() {
  Light ambient;
  ambient.type = LightType::Ambient;
  ambient.intensity = 0.2;
  Light key;
  key.type = LightType::Distant;
  key.intensity = 1.0;
  key.direction = {-0.5, -1.0, -0.7};  // from the upper right front, travelling down and away
  return {ambient, key};
}

Camera default_camera() {
  Camera c;
  c.eye = {0.0, 2.0, 6.0};
  c.target = {0.0, 0.5, 0.0};
  return c;
}

const char* light_type_name(LightType t) {
  switch (t) {
    case LightType::Ambient:
      return "ambient";
    case LightType::Distant:
      return "distant";
    case LightType::Point:
      return "point";
  }
  return "?";
}

}  // namespace io
