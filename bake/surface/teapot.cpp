#include "surface/teapot.hpp"

#include "surface/teapot_data.hpp"

namespace surface {

std::vector<BezierControl> teapot_patches(double scale) {
  std::vector<BezierControl> out(32);
  for (int p = 0; p < 32; ++p)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double* v = teapot_data::kVertices[teapot_data::kPatchIndices[p][i * 4 + j]];
        out[p][i][j] = Vec3<double>(v[0] * scale, v[2] * scale, -v[1] * scale);
      }
  return out;
}

std::vector<double> teapot_patch_flips() {
  // In the data's patch order (u along a row of control points, v down the rows) dPdu x dPdv
  // already points out of the teapot for all 32 patches (the rotation to +Y up is proper, so it
  // keeps orientation); tests/surface checks this against the body, spout and handle axes.
  return std::vector<double>(32, 1.0);
}

std::shared_ptr<ParametricSurface> make_teapot(double scale, double gutter) {
  std::vector<std::shared_ptr<const Patch>> patches;
  auto cps = teapot_patches(scale);
  auto flips = teapot_patch_flips();
  for (int p = 0; p < 32; ++p) patches.push_back(make_bezier(cps[p], flips[p]));
  return std::make_shared<ParametricSurface>(std::move(patches), gutter);
}

}  // namespace surface
