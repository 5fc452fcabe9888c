// Runs the GLSL Ward evaluation (glsl/include/ward.glsl, through glsl/svbrdf_ward_test.comp) on
// the GPU for given inputs, so a test can compare it with the CPU formula (bake/svbrdf/ward.hpp).
// This header does not include Vulkan. Test support (tests/render_hooks), not in the viewer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace render {

struct WardGlslResult {
  std::vector<float> terms;  // two per case: ward_terms().x (diffuse), .y (specular)
  std::size_t validation_messages = 0;
  std::string device;
};

// cases: 12 floats per case: l (3), v (3), n (3, unit), psi, alpha_t, alpha_b. Creates its own
// device (lavapipe when there is no GPU); validation: the Khronos layer and a counting messenger.
WardGlslResult run_ward_glsl(const std::vector<float>& cases, bool validation);

}  // namespace render
