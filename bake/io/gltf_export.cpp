#include "io/gltf_export.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/json_io.hpp"

namespace bake::io {

namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

template <class T>
void append(std::string& bin, const std::vector<T>& data) {
  const std::size_t offset = bin.size();
  bin.resize(offset + data.size() * sizeof(T));
  if (!data.empty()) std::memcpy(bin.data() + offset, data.data(), data.size() * sizeof(T));
  while (bin.size() % 4) bin.push_back('\0');
}

}  // namespace

void writeTexturedGltf(const std::filesystem::path& gltfPath, const MeshData& mesh, const GltfMaterial& material,
                       const std::string& objectName) {
  const std::size_t n = mesh.positions.size();
  if (n == 0 || mesh.indices.empty() || mesh.indices.size() % 3)
    throw std::runtime_error("cannot write " + gltfPath.string() + ": empty mesh or indices not a multiple of 3");
  if (mesh.texcoords.size() != n) throw std::runtime_error("cannot write " + gltfPath.string() + ": texture coordinates missing");
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    throw std::runtime_error("cannot write " + gltfPath.string() + ": normals do not match positions");
  for (std::uint32_t i : mesh.indices)
    if (i >= n) throw std::runtime_error("cannot write " + gltfPath.string() + ": index out of range");

  std::array<float, 3> lo{}, hi{};
  for (int c = 0; c < 3; ++c) {
    lo[c] = std::numeric_limits<float>::max();
    hi[c] = std::numeric_limits<float>::lowest();
  }
  for (const auto& p : mesh.positions)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }

  std::string bin;
  OrderedJson views = OrderedJson::array(), accessors = OrderedJson::array();
  OrderedJson attributes;
  auto addView = [&](std::size_t offset, std::size_t bytes, int target) {
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    return views.size() - 1;
  };
  {
    const std::size_t offset = bin.size();
    append(bin, mesh.positions);
    const auto v = addView(offset, n * 12, kArrayBuffer);
    accessors.push_back({{"bufferView", v}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"},
                         {"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}});
    attributes["POSITION"] = accessors.size() - 1;
  }
  if (!mesh.normals.empty()) {
    const std::size_t offset = bin.size();
    append(bin, mesh.normals);
    const auto v = addView(offset, n * 12, kArrayBuffer);
    accessors.push_back({{"bufferView", v}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}});
    attributes["NORMAL"] = accessors.size() - 1;
  }
  {
    const std::size_t offset = bin.size();
    append(bin, mesh.texcoords);
    const auto v = addView(offset, n * 8, kArrayBuffer);
    accessors.push_back({{"bufferView", v}, {"componentType", kFloat}, {"count", n}, {"type", "VEC2"}});
    attributes["TEXCOORD_0"] = accessors.size() - 1;
  }
  std::size_t indexAccessor = 0;
  {
    const std::size_t offset = bin.size();
    append(bin, mesh.indices);
    const auto v = addView(offset, mesh.indices.size() * 4, kElementArrayBuffer);
    accessors.push_back({{"bufferView", v}, {"componentType", kUnsignedInt}, {"count", mesh.indices.size()}, {"type", "SCALAR"}});
    indexAccessor = accessors.size() - 1;
  }

  const std::string binName = gltfPath.stem().string() + ".bin";
  OrderedJson gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "shadebake bake"}};
  gltf["extensionsUsed"] = {"KHR_materials_unlit"};
  gltf["scene"] = 0;
  gltf["scenes"] = {{{"nodes", {0}}}};
  gltf["nodes"] = {{{"name", objectName}, {"mesh", 0}}};
  gltf["meshes"] = {{{"name", objectName},
                     {"primitives", {{{"attributes", attributes}, {"indices", indexAccessor}, {"material", 0}, {"mode", 4}}}}}};
  OrderedJson mat;
  mat["name"] = material.name;
  mat["pbrMetallicRoughness"] = {{"baseColorTexture", {{"index", 0}}}, {"metallicFactor", 0.0}, {"roughnessFactor", 1.0}};
  mat["extensions"] = {{"KHR_materials_unlit", OrderedJson::object()}};
  mat["alphaMode"] = material.blend ? "BLEND" : "OPAQUE";
  mat["doubleSided"] = true;
  gltf["materials"] = {mat};
  // Linear filtering with mipmaps, clamped at the edges (the bake is dilated beyond the charts).
  gltf["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 33071}, {"wrapT", 33071}}};
  gltf["images"] = {{{"uri", material.baseColorUri}}};
  gltf["textures"] = {{{"sampler", 0}, {"source", 0}}};
  gltf["buffers"] = {{{"uri", binName}, {"byteLength", bin.size()}}};
  gltf["bufferViews"] = views;
  gltf["accessors"] = accessors;

  writeFileAtomically(gltfPath.parent_path() / binName, bin);
  writeFileAtomically(gltfPath, gltf.dump(1) + "\n");
}

}  // namespace bake::io
