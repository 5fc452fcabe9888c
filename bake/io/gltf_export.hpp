#pragma once
// The glTF copy of a baked object: one triangle mesh in world space whose unlit material shows the
// baked preview texture (KHR_materials_unlit), written as model.gltf + model.bin, atomically.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bake::io {

struct MeshData {
  std::vector<std::array<float, 3>> positions;  // world space
  std::vector<std::array<float, 3>> normals;    // optional (empty or one per position)
  std::vector<std::array<float, 2>> texcoords;  // TEXCOORD_0, t = 0 at the top of the image
  std::vector<std::uint32_t> indices;           // triangles
};

struct GltfMaterial {
  std::string name;
  std::string baseColorUri;  // relative to the .gltf, e.g. "texture/preview.png"
  bool blend = false;        // alphaMode BLEND when the material has opacity < 1 somewhere
};

// Writes <stem>.gltf and <stem>.bin next to it. Throws std::runtime_error on failure; an invalid
// mesh (indices out of range, missing texture coordinates) throws before anything is written.
void writeTexturedGltf(const std::filesystem::path& gltfPath, const MeshData& mesh, const GltfMaterial& material,
                       const std::string& objectName);

}  // namespace bake::io
