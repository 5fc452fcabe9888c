#pragma once
// glTF input and output for surfaces.
//  - load_gltf_mesh: every triangle primitive of the default scene (or of all root nodes) in
//    world space (node transforms applied; normals by the inverse transpose), with TEXCOORD_0;
//    indices of any width or none; sparse accessors; normalised integer texcoords; triangle
//    strips and fans. A primitive without NORMAL gets flat face normals (what the glTF
//    specification asks of clients). A primitive without TEXCOORD_0 is an error (nothing to bake).
//    The document checks shared with the viewer (bake/io/gltf_checks.hpp) apply: negative sizes
//    and non-zero morph weights are refused, skinned meshes are read in their bind pose.
//  - write_gltf: a mesh as .gltf + .bin (POSITION, NORMAL, TEXCOORD_0, u32 indices), optionally
//    with a baseColor texture URI, KHR_materials_unlit and alphaMode BLEND. Written to temporary
//    files and renamed, so a failure never leaves a half-written model.
// Errors throw std::runtime_error with a one-line message naming the file.
#include <filesystem>
#include <optional>
#include <vector>
#include <string>

#include "surface/texture_surface.hpp"

namespace surface {

TriangleMesh load_gltf_mesh(const std::string& path);
// The same, also listing every file it opened (canonical paths), for tests of the confinement:
// a buffer or image URI must resolve inside the folder of `path` (`..`, percent-encoding,
// absolute paths and symlinks out of it are refused with an error naming the URI and the folder).
// `notes`, when given, receives what a user should know about how the file was read (a skinned
// mesh read in its bind pose; bake/io/gltf_checks.hpp).
TriangleMesh load_gltf_mesh(const std::string& path, std::vector<std::filesystem::path>* opened,
                            std::vector<std::string>* notes = nullptr);

struct GltfWriteOptions {
  std::optional<std::string> base_color_uri;  // relative to the .gltf, e.g. "texture/preview.png"
  bool unlit = false;                         // KHR_materials_unlit
  bool blend = false;                         // alphaMode BLEND
  bool double_sided = false;
  std::string name = "surface";
};

// Writes `gltf_path` and a .bin beside it (same stem).
void write_gltf(const TriangleMesh& mesh, const std::string& gltf_path, const GltfWriteOptions& options = {});

}  // namespace surface
