// Writing a triangle mesh as glTF 2.0 (.gltf JSON + .bin), for the viewer and any glTF viewer.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "surface/gltf_io.hpp"

namespace surface {

namespace {

void write_file_atomically(const std::filesystem::path& path, const void* data, size_t size) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    f.write(static_cast<const char*>(data), std::streamsize(size));
    if (!f) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot rename '" + tmp.string() + "' to '" + path.string() + "': " + ec.message());
  }
}

}  // namespace

void write_gltf(const TriangleMesh& mesh, const std::string& gltf_path, const GltfWriteOptions& options) {
  const size_t nv = mesh.positions.size();
  if (nv == 0 || mesh.indices.empty()) throw std::runtime_error("write_gltf: empty mesh");
  if (mesh.normals.size() != nv || mesh.texcoords.size() != nv)
    throw std::runtime_error("write_gltf: positions, normals and texcoords must have equal counts");
  std::filesystem::path gpath(gltf_path);
  std::filesystem::path bpath = gpath;
  bpath.replace_extension(".bin");

  std::vector<unsigned char> bin;
  auto put_f = [&](float f) {
    unsigned char b[4];
    std::memcpy(b, &f, 4);
    bin.insert(bin.end(), b, b + 4);
  };
  auto put_u = [&](uint32_t u) {
    unsigned char b[4];
    std::memcpy(b, &u, 4);
    bin.insert(bin.end(), b, b + 4);
  };
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const auto& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      float f = float(p[k]);
      put_f(f);
      lo[k] = std::min(lo[k], double(f));
      hi[k] = std::max(hi[k], double(f));
    }
  }
  const size_t nrm_off = bin.size();
  for (const auto& n : mesh.normals)
    for (int k = 0; k < 3; ++k) put_f(float(n[k]));
  const size_t uv_off = bin.size();
  for (const auto& t : mesh.texcoords) {
    put_f(float(t[0]));
    put_f(float(t[1]));
  }
  const size_t idx_off = bin.size();
  for (uint32_t i : mesh.indices) {
    if (i >= nv) throw std::runtime_error("write_gltf: index out of range");
    put_u(i);
  }

  using nlohmann::json;
  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "shadebake"}};
  j["scene"] = 0;
  j["scenes"] = json::array({{{"nodes", {0}}}});
  j["nodes"] = json::array({{{"mesh", 0}, {"name", options.name}}});
  json prim = {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}, {"mode", 4}};
  json mat = {{"name", options.name}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 1.0}}}};
  if (options.base_color_uri) {
    j["images"] = json::array({{{"uri", *options.base_color_uri}}});
    j["samplers"] = json::array({{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33071}}});
    j["textures"] = json::array({{{"source", 0}, {"sampler", 0}}});
    mat["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}, {"texCoord", 0}};
  }
  if (options.unlit) {
    mat["extensions"] = {{"KHR_materials_unlit", json::object()}};
    j["extensionsUsed"] = json::array({"KHR_materials_unlit"});
  }
  if (options.blend) mat["alphaMode"] = "BLEND";
  if (options.double_sided) mat["doubleSided"] = true;
  j["materials"] = json::array({mat});
  prim["material"] = 0;
  j["meshes"] = json::array({{{"name", options.name}, {"primitives", json::array({prim})}}});
  j["buffers"] = json::array({{{"uri", bpath.filename().string()}, {"byteLength", bin.size()}}});
  j["bufferViews"] =
      json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", nrm_off}, {"target", 34962}},
                   {{"buffer", 0}, {"byteOffset", nrm_off}, {"byteLength", uv_off - nrm_off}, {"target", 34962}},
                   {{"buffer", 0}, {"byteOffset", uv_off}, {"byteLength", idx_off - uv_off}, {"target", 34962}},
                   {{"buffer", 0}, {"byteOffset", idx_off}, {"byteLength", bin.size() - idx_off}, {"target", 34963}}});
  j["accessors"] =
      json::array({{{"bufferView", 0},
                    {"componentType", 5126},
                    {"count", nv},
                    {"type", "VEC3"},
                    {"min", {lo[0], lo[1], lo[2]}},
                    {"max", {hi[0], hi[1], hi[2]}}},
                   {{"bufferView", 1}, {"componentType", 5126}, {"count", nv}, {"type", "VEC3"}},
                   {{"bufferView", 2}, {"componentType", 5126}, {"count", nv}, {"type", "VEC2"}},
                   {{"bufferView", 3}, {"componentType", 5125}, {"count", mesh.indices.size()}, {"type", "SCALAR"}}});

  write_file_atomically(bpath, bin.data(), bin.size());
  std::string text = j.dump(1);
  write_file_atomically(gpath, text.data(), text.size());
}

}  // namespace surface
