// The glTF copy of a model with the SVBRDF's glTF approximation (gltf_material.hpp): a .gltf and
// .bin with POSITION, NORMAL, TANGENT, TEXCOORD_0 and u32 indices, one material with
// KHR_materials_anisotropy and KHR_materials_specular whose five textures are the gltf_*.png
// files beside it (write_gltf_textures), so any glTF 2.0 viewer shows something close to the maps.
//
// TANGENT = (T0, +1): T0 is dP/ds (frame.hpp), per vertex the area-weighted sum over the vertex's
// triangles of the triangle's dP/ds (from its positions and texture coordinates), made orthogonal
// to the vertex normal and normalised; glTF's bitangent, cross(normal, tangent) * w, is then B0.
// A vertex whose triangles have no usable dP/ds gets any unit vector orthogonal to its normal.
#pragma once

#include "surface/texture_surface.hpp"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace svbrdf {

// Per-vertex tangents (x, y, z, w = +1) of a mesh, as above.
std::vector<std::array<double, 4>> mesh_tangents(const surface::TriangleMesh& mesh);

struct GltfCopyOptions {
  std::string material_name = "svbrdf";
  bool blend = false;  // alphaMode BLEND (some texel has opacity < 1)
  bool double_sided = false;
};

// Writes `gltf_path` (and the .bin of the same stem beside it), both atomically. The textures are
// referenced by their file names (gltf_material.hpp's GltfTextureFiles) relative to the .gltf.
void write_svbrdf_gltf(const surface::TriangleMesh& mesh, const std::filesystem::path& gltf_path,
                       const GltfCopyOptions& options);

}  // namespace svbrdf
