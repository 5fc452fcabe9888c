#include "test_scenes.hpp"

#include "image_compare.hpp"
#include "test_folder.hpp"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <stdexcept>

namespace reftest {
namespace fs = std::filesystem;
using nlohmann::json;

TestMesh uv_sphere(int segments, int rings, float radius) {
  TestMesh m;
  const double pi = std::numbers::pi;
  for (int j = 0; j <= rings; ++j) {
    const double v = double(j) / rings, theta = v * pi;
    for (int i = 0; i <= segments; ++i) {
      const double u = double(i) / segments, phi = u * 2.0 * pi;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      m.positions.push_back(glm::vec3(double(radius) * n));
      m.normals.push_back(glm::vec3(n));
      m.uvs.push_back(glm::vec2(float(u), float(v)));
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (segments + 1) + i); };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      // Seen from outside, (i, j) -> (i, j+1) -> (i+1, j+1) is counter-clockwise.
      if (j > 0) m.indices.insert(m.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      if (j < rings - 1) m.indices.insert(m.indices.end(), {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
    }
  return m;
}

namespace {

void append(std::vector<std::uint8_t>& bin, const void* data, std::size_t bytes) {
  while (bin.size() % 4) bin.push_back(0);
  const auto* p = static_cast<const std::uint8_t*>(data);
  bin.insert(bin.end(), p, p + bytes);
}

}  // namespace

json gltf_json(const fs::path& file, const TestMesh& in, const GltfOptions& o, std::vector<std::uint8_t>& bin) {
  TestMesh mesh = in;
  if (o.indices == Indices::None) {  // expand to a triangle soup
    TestMesh soup;
    for (std::uint32_t i : in.indices) {
      soup.positions.push_back(in.positions[i]);
      soup.normals.push_back(in.normals[i]);
      soup.uvs.push_back(in.uvs[i]);
    }
    mesh = soup;
  }
  bin.clear();
  json views = json::array(), accessors = json::array();
  auto add_view = [&](const void* data, std::size_t bytes, int target) {
    append(bin, data, bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", bin.size() - bytes}, {"byteLength", bytes}, {"target", target}});
    return int(views.size() - 1);
  };
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const std::size_t n = mesh.positions.size();
  accessors.push_back({{"bufferView", add_view(mesh.positions.data(), n * 12, 34962)},
                       {"componentType", 5126},
                       {"count", n},
                       {"type", "VEC3"},
                       {"min", {lo.x, lo.y, lo.z}},
                       {"max", {hi.x, hi.y, hi.z}}});
  json attributes = {{"POSITION", 0}};
  if (o.normals) {
    accessors.push_back({{"bufferView", add_view(mesh.normals.data(), n * 12, 34962)},
                         {"componentType", 5126},
                         {"count", n},
                         {"type", "VEC3"}});
    attributes["NORMAL"] = accessors.size() - 1;
  }
  accessors.push_back({{"bufferView", add_view(mesh.uvs.data(), n * 8, 34962)},
                       {"componentType", 5126},
                       {"count", n},
                       {"type", "VEC2"}});
  attributes["TEXCOORD_0"] = accessors.size() - 1;
  json primitive = {{"attributes", attributes}, {"mode", 4}, {"material", 0}};
  if (o.indices != Indices::None) {
    int view = 0, type = 0;
    if (o.indices == Indices::U8) {
      std::vector<std::uint8_t> idx;
      for (auto i : mesh.indices) {
        if (i > 255) throw std::invalid_argument("gltf_json: too many vertices for u8 indices");
        idx.push_back(std::uint8_t(i));
      }
      view = add_view(idx.data(), idx.size(), 34963), type = 5121;
    } else if (o.indices == Indices::U16) {
      std::vector<std::uint16_t> idx(mesh.indices.begin(), mesh.indices.end());
      view = add_view(idx.data(), idx.size() * 2, 34963), type = 5123;
    } else {
      view = add_view(mesh.indices.data(), mesh.indices.size() * 4, 34963), type = 5125;
    }
    accessors.push_back(
        {{"bufferView", view}, {"componentType", type}, {"count", mesh.indices.size()}, {"type", "SCALAR"}});
    primitive["indices"] = accessors.size() - 1;
  }
  while (bin.size() % 4) bin.push_back(0);
  json material = {{"name", "test"},
                   {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0}}},
                   {"doubleSided", o.double_sided},
                   {"extensions", {{"KHR_materials_unlit", json::object()}}}};
  if (o.blend) material["alphaMode"] = "BLEND";
  json g = {{"asset", {{"version", "2.0"}, {"generator", "shadebake tests"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}, {"translation", {o.translation.x, o.translation.y, o.translation.z}}}}},
            {"meshes", {{{"primitives", {primitive}}}}},
            {"materials", {material}},
            {"extensionsUsed", {"KHR_materials_unlit"}},
            {"accessors", accessors},
            {"bufferViews", views},
            {"buffers", {{{"uri", file.stem().string() + ".bin"}, {"byteLength", bin.size()}}}}};
  if (!o.base_color_uri.empty()) {
    g["images"] = {{{"uri", o.base_color_uri}}};
    g["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
    g["textures"] = {{{"source", 0}, {"sampler", 0}}};
    g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  }
  return g;
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void write_bytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void write_gltf(const fs::path& file, const TestMesh& mesh, const GltfOptions& options) {
  std::vector<std::uint8_t> bin;
  const json g = gltf_json(file, mesh, options, bin);
  write_text(file, g.dump(1));
  write_bytes(file.parent_path() / (file.stem().string() + ".bin"), bin);
}

std::vector<RefTriangle> triangles_of(const TestMesh& m, bool double_sided, glm::dvec3 translation) {
  std::vector<RefTriangle> out;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    RefTriangle tri;
    for (int k = 0; k < 3; ++k) {
      tri.p[k] = glm::dvec3(m.positions[m.indices[t + k]]) + translation;
      tri.uv[k] = glm::dvec2(m.uvs[m.indices[t + k]]);
    }
    tri.double_sided = double_sided;
    out.push_back(tri);
  }
  return out;
}

render::Image test_pattern(int w, int h) {
  render::Image img{w, h, 4, std::vector<float>(std::size_t(w) * h * 4)};
  const double two_pi = 2.0 * std::numbers::pi;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w, v = (y + 0.5) / h;
      const double fine = 0.5 + 0.5 * std::sin(two_pi * 24.0 * u) * std::sin(two_pi * 12.0 * v);  // 10-texel period
      img.at(x, y, 0) = float(0.15 + 0.7 * u * (0.6 + 0.4 * fine));
      img.at(x, y, 1) = float(0.1 + 0.8 * v * v);
      img.at(x, y, 2) = float(0.2 + 0.6 * (0.5 + 0.5 * std::cos(two_pi * 3.0 * u)) * (0.7 + 0.3 * fine));
      img.at(x, y, 3) = 1.0f;
    }
  return img;
}

render::Image holes_pattern(int w, int h) {
  render::Image img{w, h, 4, std::vector<float>(std::size_t(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w, v = (y + 0.5) / h;
      // Eight bands around: opaque, ramp down, hole, ramp up (each a quarter of the period).
      const double phase = std::fmod(u * 8.0, 1.0);
      double a = phase < 0.25   ? 1.0
                 : phase < 0.5  ? 1.0 - (phase - 0.25) * 4.0
                 : phase < 0.75 ? 0.0
                                : (phase - 0.75) * 4.0;
      if (v < 0.15 || v > 0.85) a = 1.0;  // opaque caps
      const glm::dvec3 c(0.2 + 0.7 * u, 0.3 + 0.5 * v, 0.8 - 0.6 * u);
      img.at(x, y, 0) = float(c.r * a);
      img.at(x, y, 1) = float(c.g * a);
      img.at(x, y, 2) = float(c.b * a);
      img.at(x, y, 3) = float(a);
    }
  return img;
}

render::Image error_pattern(int w, int h) {
  render::Image img{w, h, 1, std::vector<float>(std::size_t(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double v = (y + 0.5) / h;
      img.at(x, y, 0) = float(v < 0.5 ? 0.0 : std::exp2(-12.0 + 12.0 * (v - 0.5) * 2.0));
    }
  return img;
}

void write_exr(const fs::path& file, const render::Image& image) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) throw std::runtime_error("cannot create " + file.string());
  OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
  if (!out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !out->close())
    throw std::runtime_error("cannot write " + file.string() + ": " + out->geterror());
}

fs::path write_bake_folder(const fs::path& dir, const std::vector<BakeObject>& objects, const json& camera) {
  fs::create_directories(dir);
  json list = json::array();
  for (const BakeObject& o : objects) {
    const fs::path obj_dir = dir / o.name;
    fs::create_directories(obj_dir / "texture");
    write_exr(obj_dir / "texture" / "value.exr", o.value);
    // The preview: sRGB 8-bit, straight alpha.
    render::Image straight = o.value;
    for (std::size_t i = 0; i < straight.pixels.size(); i += 4)
      for (int c = 0; c < 3; ++c)
        straight.pixels[i + c] = straight.pixels[i + 3] > 0 ? straight.pixels[i + c] / straight.pixels[i + 3] : 0.0f;
    render::write_png_srgb(obj_dir / "texture" / "preview.png", straight);
    json texture = {{"value", o.name + "/texture/value.exr"}, {"stats", o.name + "/texture/stats.json"}};
    if (!o.error.empty()) {
      write_exr(obj_dir / "texture" / "error.exr", o.error);
      texture["error"] = o.name + "/texture/error.exr";
    }
    write_text(
        obj_dir / "texture" / "stats.json",
        nlohmann::ordered_json{{"tolerance", 0.001},
                               {"time_s", 1.5},
                               {"area_samples_per_level", {1, 4, 16, 40}},
                               {"levels", {{{"level", 0}, {"area_samples", 1}}, {{"level", 1}, {"area_samples", 4}}}},
                               {"flags", json::array()}}
            .dump(1));
    GltfOptions g = o.gltf;
    g.base_color_uri = "texture/preview.png";
    g.blend = o.blend;
    write_gltf(obj_dir / "model.gltf", o.mesh, g);
    list.push_back({{"name", o.name},
                    {"material", "test"},
                    {"shader", "pattern"},
                    {"gltf", o.name + "/model.gltf"},
                    {"display", "texture"},
                    {"texture", texture}});
  }
  json manifest = {{"format", "shadebake-bake"}, {"version", 1}, {"scene", dir.filename().string()}, {"objects", list}};
  if (!camera.is_null()) manifest["camera"] = camera;
  write_text(dir / "manifest.json", manifest.dump(1));
  return dir / "manifest.json";
}

fs::path fresh_dir(const std::string& name) { return test_support::test_folder(name); }

}  // namespace reftest
