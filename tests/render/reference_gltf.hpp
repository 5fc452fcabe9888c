// An independent, deliberately plain reading of a glTF file's triangles in world space (tinygltf
// for parsing, our own few lines for accessors, sparse substitution and node transforms), so the
// silhouette tests do not check the renderer's loader against itself.
#pragma once

#include "cpu_reference.hpp"

#include <filesystem>
#include <vector>

namespace reftest {

std::vector<RefTriangle> reference_triangles(const std::filesystem::path& gltf);

render::Bounds bounds_of(const std::vector<RefTriangle>& triangles);

}  // namespace reftest
