#include "io/manifest.hpp"

namespace io {

namespace {
OrderedJson vec(const std::array<double, 3>& v) { return OrderedJson::array({v[0], v[1], v[2]}); }
}  // namespace

OrderedJson light_json(const Light& l) {
  OrderedJson j;
  j["type"] = light_type_name(l.type);
  j["color"] = vec(l.color);
  j["intensity"] = l.intensity;
  if (l.type == LightType::Distant) j["direction"] = vec(l.direction);
  if (l.type == LightType::Point) j["position"] = vec(l.position);
  return j;
}

OrderedJson camera_json(const Camera& c) {
  OrderedJson j;
  j["eye"] = vec(c.eye);
  j["target"] = vec(c.target);
  j["up"] = vec(c.up);
  j["fov_y_deg"] = c.fov_y_deg;
  if (c.distance) j["distance"] = {(*c.distance)[0], (*c.distance)[1]};
  if (c.viewport) j["viewport"] = {(*c.viewport)[0], (*c.viewport)[1]};
  return j;
}

ManifestObject& object_entry(Manifest& manifest, const std::string& name) {
  for (ManifestObject& o : manifest.objects)
    if (o.name == name) return o;
  manifest.objects.emplace_back().name = name;
  return manifest.objects.back();
}

OrderedJson manifest_json(const Manifest& m) {
  OrderedJson j;
  j["format"] = "shadebake-bake";
  j["version"] = 1;
  j["scene"] = m.scene;
  j["camera"] = camera_json(m.camera);
  j["lights"] = OrderedJson::array();
  for (const Light& l : m.lights) j["lights"].push_back(light_json(l));
  j["objects"] = OrderedJson::array();
  for (const ManifestObject& o : m.objects) {
    OrderedJson oj;
    oj["name"] = o.name;
    oj["material"] = o.material;
    oj["shader"] = o.shader;
    oj["gltf"] = o.gltf;
    oj["display"] = o.display;
    if (!o.texture.value.empty()) {
      oj["texture"] = {{"value", o.texture.value}};
      if (!o.texture.error.empty()) oj["texture"]["error"] = o.texture.error;
      if (!o.texture.stats.empty()) oj["texture"]["stats"] = o.texture.stats;
    }
    if (!o.lightfield.container.empty())
      oj["lightfield"] = {{"container", o.lightfield.container},
                          {"stats", o.lightfield.stats},
                          {"contact_sheet", o.lightfield.contact_sheet}};
    if (const auto& s = o.svbrdf)
      oj["svbrdf"] = {{"diffuse", s->diffuse}, {"specular", s->specular}, {"lobe", s->lobe},  {"normal", s->normal},
                      {"ambient", s->ambient}, {"error", s->error},       {"stats", s->stats}};
    j["objects"].push_back(oj);
  }
  return j;
}

void write_manifest(const std::filesystem::path& path, const Manifest& m) {
  write_json_atomically(path, manifest_json(m));
}

Manifest read_manifest(const std::filesystem::path& path) {
  const Json doc = read_json_file(path);
  const JsonNode root(doc, path.string(), "");
  if (!root.is_object()) root.fail("a bake manifest must be a JSON object");
  if (root.at("format").string() != "shadebake-bake")
    root.at("format").fail("not a shadebake bake manifest (format is not \"shadebake-bake\")");
  if (root.at("version").integer() != 1)
    root.at("version").fail("version " + std::to_string(root.at("version").integer()) +
                            " is not supported (version 1 is)");
  Manifest m;
  m.scene = root.has("scene") ? root.at("scene").string() : path.parent_path().filename().string();
  m.has_camera = root.has("camera");
  if (m.has_camera) {
    const JsonNode cam = root.at("camera");
    m.camera.eye = cam.at("eye").vec3();
    m.camera.target = cam.at("target").vec3();
    if (cam.has("up")) m.camera.up = cam.at("up").vec3();
    if (cam.has("fov_y_deg")) {
      m.camera.fov_y_deg = cam.at("fov_y_deg").number();
      if (!(m.camera.fov_y_deg > 0.0 && m.camera.fov_y_deg < 180.0))
        cam.at("fov_y_deg").fail("must be between 0 and 180 degrees");
    }
  }
  if (const auto lights = root.find("lights")) {
    lights->require_array();
    for (std::size_t i = 0; i < lights->size(); ++i) {
      const JsonNode n = (*lights)[i];
      Light l;
      const std::string type = n.at("type").string();
      if (type == "ambient") {
        l.type = LightType::Ambient;
      } else if (type == "distant") {
        l.type = LightType::Distant;
        l.direction = n.at("direction").vec3();
      } else if (type == "point") {
        l.type = LightType::Point;
        l.position = n.at("position").vec3();
      } else {
        n.at("type").fail("unknown light type \"" + type + "\"");
      }
      if (n.has("color")) l.color = n.at("color").vec3();
      if (n.has("intensity")) l.intensity = n.at("intensity").number();
      m.lights.push_back(l);
    }
  }
  const JsonNode objects = root.at("objects");
  objects.require_array();
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const JsonNode n = objects[i];
    ManifestObject o;
    o.name = n.at("name").string();
    if (n.has("material")) o.material = n.at("material").string();
    if (n.has("shader")) o.shader = n.at("shader").string();
    o.gltf = n.at("gltf").string();
    if (n.has("display")) o.display = n.at("display").string();
    if (auto t = n.find("texture")) {
      o.texture.value = t->at("value").string();
      if (t->has("error")) o.texture.error = t->at("error").string();
      if (t->has("stats")) o.texture.stats = t->at("stats").string();
    }
    if (auto l = n.find("lightfield")) {
      o.lightfield.container = l->at("container").string();
      if (auto st = l->find("stats")) o.lightfield.stats = st->string();
      if (auto cs = l->find("contact_sheet")) o.lightfield.contact_sheet = cs->string();
    }
    if (auto s = n.find("svbrdf")) {
      ManifestSvbrdf v;
      v.diffuse = s->at("diffuse").string();
      v.specular = s->at("specular").string();
      v.lobe = s->at("lobe").string();
      v.normal = s->at("normal").string();
      v.ambient = s->at("ambient").string();
      v.error = s->at("error").string();
      v.stats = s->at("stats").string();
      o.svbrdf = v;
    }
    const bool known =
        o.display == "gltf" || o.display == "texture" || o.display == "lightfield" || o.display == "svbrdf";
    if (!known) n.at("display").fail("unknown display mode '" + o.display + "'");
    if ((o.display == "texture" && o.texture.value.empty()) ||
        (o.display == "lightfield" && o.lightfield.container.empty()) || (o.display == "svbrdf" && !o.svbrdf))
      n.fail("object '" + o.name + "' is shown as \"" + o.display + "\" but has no \"" + o.display + "\" entry");
    m.objects.push_back(o);
  }
  return m;
}

}  // namespace io
