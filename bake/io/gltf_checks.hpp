#pragma once
// The glTF checks that bake's reader and the viewer's loader share, beyond the per-accessor ones
// each makes while reading: what tinygltf 2.7 does not report (a negative byteOffset, byteLength,
// byteStride or count is read as 0, so the file would be drawn from other bytes than its author
// meant), morph targets and skins.
// - Morph targets with non-zero default weights (a mesh's or a node's `weights`) are refused by
//   name: neither program applies morph targets, and baking or drawing the shape at weight 0 would
//   silently show another surface. All-zero weights are the base shape and load.
// - Skinned meshes load in their bind pose: the vertex positions as stored, without the transform
//   of the node they hang on (the glTF specification has skinned meshes ignore it); a note says so.
#include <filesystem>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace io {

struct GltfReport {
  std::string error;               // empty when the document passes; one line otherwise
  std::vector<std::string> notes;  // what a user should know about how it was read (one line each)
};

// Before tinygltf reads `file` (.gltf or .glb): the sizes in its raw JSON. Returns an error (one
// line) or "" (also when the JSON does not parse: tinygltf then says why).
std::string check_gltf_sizes(const std::filesystem::path& file);

// After tinygltf read it into `model`: morph weights and skins.
GltfReport check_gltf_document(const tinygltf::Model& model);

// Whether a node's mesh is skinned: then its own transform is not applied (bind pose).
bool is_skinned_node(const tinygltf::Model& model, int node);

}  // namespace io
