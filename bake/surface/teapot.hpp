#pragma once
// The Utah teapot from its public-domain patch data: 32 bicubic Bezier patches, rotated from the
// data's z-up to glTF's +Y up ((x, y, z) -> (x, z, -y)), base at y = 0, scaled by `scale`
// (the data's height is 3.15). Each patch is a chart of the grid atlas.
#include <array>
#include <memory>
#include <vector>

#include "surface/parametric_surface.hpp"

namespace surface {

using BezierControl = std::array<std::array<Vec3<double>, 4>, 4>;

// Control points of the 32 patches in +Y-up coordinates, and the sign that makes each patch's
// dPdu x dPdv point out of the teapot.
std::vector<BezierControl> teapot_patches(double scale = 1.0);
std::vector<double> teapot_patch_flips();

std::shared_ptr<ParametricSurface> make_teapot(double scale = 1.0, double gutter = 1.0 / 256.0);

}  // namespace surface
