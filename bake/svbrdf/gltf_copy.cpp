#include "svbrdf/gltf_copy.hpp"

#include "svbrdf/gltf_material.hpp"

#include "io/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace svbrdf {

namespace {

using V = Eigen::Vector3d;

V vec(const shading::Vec3<double>& p) { return {p.x, p.y, p.z}; }

// Any unit vector orthogonal to n.
V orthogonal_to(const V& n) {
  const V a = std::abs(n.x()) < 0.9 ? V::UnitX() : V::UnitY();
  return (a - a.dot(n) * n).normalized();
}

template <class T>
void append(std::string& bin, const T& value) {
  const std::size_t at = bin.size();
  bin.resize(at + sizeof(T));
  std::memcpy(bin.data() + at, &value, sizeof(T));
}

void pad4(std::string& bin) {
  while (bin.size() % 4) bin.push_back('\0');
}

}  // namespace

std::vector<std::array<double, 4>> mesh_tangents(const surface::TriangleMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<V> sum(n, V::Zero());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const V e1 = vec(mesh.positions[b]) - vec(mesh.positions[a]);
    const V e2 = vec(mesh.positions[c]) - vec(mesh.positions[a]);
    const double s1 = mesh.texcoords[b][0] - mesh.texcoords[a][0], t1 = mesh.texcoords[b][1] - mesh.texcoords[a][1];
    const double s2 = mesh.texcoords[c][0] - mesh.texcoords[a][0], t2 = mesh.texcoords[c][1] - mesh.texcoords[a][1];
    const double det = s1 * t2 - s2 * t1;
    if (!(std::abs(det) > 0.0)) continue;  // no texture-space area: no dP/ds
    // P affine in (s, t) over the triangle: [e1 e2] = [dP/ds dP/dt] [[s1 s2] [t1 t2]].
    const V dp_ds = (e1 * t2 - e2 * t1) / det;
    // Weight by the triangle's area (|e1 x e2|): dp_ds itself carries no area.
    const double area = e1.cross(e2).norm();
    if (dp_ds.allFinite()) sum[a] += area * dp_ds, sum[b] += area * dp_ds, sum[c] += area * dp_ds;
  }
  std::vector<std::array<double, 4>> out(n);
  for (std::size_t v = 0; v < n; ++v) {
    V nrm = vec(mesh.normals[v]);
    nrm = nrm.norm() > 0 ? V(nrm.normalized()) : V::UnitZ();
    V t = sum[v] - sum[v].dot(nrm) * nrm;
    t = t.norm() > 1e-12 * std::max(1.0, sum[v].norm()) ? V(t.normalized()) : orthogonal_to(nrm);
    out[v] = {t.x(), t.y(), t.z(), 1.0};
  }
  return out;
}

void write_svbrdf_gltf(const surface::TriangleMesh& mesh, const std::filesystem::path& gltf_path,
                       const GltfCopyOptions& options) {
  using nlohmann::json;
  const std::size_t n = mesh.positions.size();
  if (n == 0 || mesh.normals.size() != n || mesh.texcoords.size() != n || mesh.indices.empty())
    throw std::invalid_argument("svbrdf glTF copy: the mesh is empty or its attributes do not match");
  const std::vector<std::array<double, 4>> tangents = mesh_tangents(mesh);

  std::string bin;
  float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  json views = json::array(), accessors = json::array();
  auto add_view = [&](std::size_t offset, std::size_t length, int target) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}, {"target", target}});
    return static_cast<int>(views.size()) - 1;
  };
  auto add_accessor = [&](int view, int component, std::size_t count, const char* type) {
    accessors.push_back({{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return static_cast<int>(accessors.size()) - 1;
  };
  constexpr int kFloat = 5126, kUint = 5125, kArray = 34962, kElements = 34963;

  std::size_t at = bin.size();
  for (const auto& p : mesh.positions) {
    const float f[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], f[c]), hi[c] = std::max(hi[c], f[c]), append(bin, f[c]);
  }
  const int position = add_accessor(add_view(at, bin.size() - at, kArray), kFloat, n, "VEC3");
  accessors[position]["min"] = {lo[0], lo[1], lo[2]};
  accessors[position]["max"] = {hi[0], hi[1], hi[2]};
  at = bin.size();
  for (const auto& v : mesh.normals) {
    V u = vec(v);
    u = u.norm() > 0 ? V(u.normalized()) : V::UnitZ();
    for (int c = 0; c < 3; ++c) append(bin, static_cast<float>(u[c]));
  }
  const int normal = add_accessor(add_view(at, bin.size() - at, kArray), kFloat, n, "VEC3");
  at = bin.size();
  for (const auto& t : tangents)
    for (int c = 0; c < 4; ++c) append(bin, static_cast<float>(t[static_cast<std::size_t>(c)]));
  const int tangent = add_accessor(add_view(at, bin.size() - at, kArray), kFloat, n, "VEC4");
  at = bin.size();
  for (const auto& uv : mesh.texcoords) append(bin, static_cast<float>(uv[0])), append(bin, static_cast<float>(uv[1]));
  const int texcoord = add_accessor(add_view(at, bin.size() - at, kArray), kFloat, n, "VEC2");
  at = bin.size();
  for (std::uint32_t i : mesh.indices) {
    if (i >= n) throw std::invalid_argument("svbrdf glTF copy: an index is out of range");
    append(bin, i);
  }
  const int indices = add_accessor(add_view(at, bin.size() - at, kElements), kUint, mesh.indices.size(), "SCALAR");
  pad4(bin);

  const std::string bin_name = gltf_path.stem().string() + ".bin";
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "shadebake bake svbrdf"}};
  doc["extensionsUsed"] = {"KHR_materials_anisotropy", "KHR_materials_specular"};
  doc["scene"] = 0;
  doc["scenes"] = {{{"nodes", {0}}}};
  doc["nodes"] = {{{"mesh", 0}, {"name", options.material_name}}};
  doc["meshes"] = {
      {{"name", options.material_name},
       {"primitives",
        {{{"attributes", {{"POSITION", position}, {"NORMAL", normal}, {"TANGENT", tangent}, {"TEXCOORD_0", texcoord}}},
          {"indices", indices},
          {"material", 0},
          {"mode", 4}}}}}};
  json material = gltf_material(options.material_name, GltfTextureIndices{}, options.blend);
  if (options.double_sided) material["doubleSided"] = true;
  doc["materials"] = {material};
  // Textures in GltfTextureIndices' order; colour textures are sRGB-encoded PNGs, the others linear.
  const char* files[5] = {GltfTextureFiles::base_color, GltfTextureFiles::metallic_roughness, GltfTextureFiles::normal,
                          GltfTextureFiles::anisotropy, GltfTextureFiles::specular_color};
  doc["images"] = json::array();
  doc["textures"] = json::array();
  for (int k = 0; k < 5; ++k) {
    doc["images"].push_back({{"uri", files[k]}});
    doc["textures"].push_back({{"source", k}, {"sampler", 0}});
  }
  // Linear filtering with mipmaps, clamped: the maps hold a chart layout, not a repeating pattern.
  doc["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33071}}};
  doc["buffers"] = {{{"uri", bin_name}, {"byteLength", bin.size()}}};
  doc["bufferViews"] = views;
  doc["accessors"] = accessors;

  io::AtomicFileSet files_out;
  io::write_file_atomically(files_out.stage(gltf_path.parent_path() / bin_name), bin);
  io::write_file_atomically(files_out.stage(gltf_path), doc.dump(1) + "\n");
  files_out.commit();
}

}  // namespace svbrdf
