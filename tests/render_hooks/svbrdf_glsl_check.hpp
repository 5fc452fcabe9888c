// Runs the GLSL lobe evaluations (glsl/include/ward.glsl and renderman_lobe.glsl, through
// glsl/svbrdf_ward_test.comp) on the GPU for given inputs, so a test can compare them with the CPU
// formulas (bake/svbrdf/ward.hpp, renderman_lobe.hpp).
// This header does not include Vulkan. Test support (tests/render_hooks), not in the viewer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace render {

struct LobeGlslResult {
  std::vector<float> terms;  // two per case: the terms' .x (diffuse), .y (specular)
  std::size_t validation_messages = 0;
  std::string device;
};

// cases: 12 floats per case: l (3), v (3), n (3, unit), psi, alpha_t, alpha_b (renderman: the
// roughness is alpha_t; psi and alpha_b are not read). Creates its own device (lavapipe when there
// is no GPU); validation: the Khronos layer and a counting messenger.
LobeGlslResult run_lobe_glsl(const std::vector<float>& cases, bool validation, bool renderman = false);

}  // namespace render
