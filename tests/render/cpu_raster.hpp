// CPU rasterisation of triangle coverage (the silhouette) with the viewer's camera: pixel centres,
// back faces of single-sided triangles culled. The silhouette tests compare it with the GPU.
#pragma once

#include "cpu_reference.hpp"

#include <cstdint>
#include <vector>

namespace reftest {

// 1 where a pixel centre is covered by some triangle, row-major, top row first. All vertices must
// be in front of the camera.
std::vector<std::uint8_t> rasterize_coverage(const std::vector<RefTriangle>& triangles,
                                             const render::OrbitCamera& camera, int width, int height);

}  // namespace reftest
