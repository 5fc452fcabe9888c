// The std140 uniform blocks of display mode "svbrdf" (glsl/include/svbrdf_bindings.glsl), sized by
// the constants the GLSL is compiled with (glsl/CMakeLists.txt, glsl/shared_constants.hpp). GLM
// only, no Vulkan: tests compare the layout with the SPIR-V.
#pragma once

#include "glsl/shared_constants.hpp"

#include <glm/glm.hpp>

namespace render {

// SvbrdfFrame: the frame's lights.
struct SvbrdfFrameUniforms {
  glm::vec4 eye{0.0f};
  glm::vec4 ambient{0.0f};
  glm::uvec4 count{0u};
  glm::vec4 light_vector[glsl::kSvbrdfMaxLights]{};
  glm::vec4 light_color[glsl::kSvbrdfMaxLights]{};
};
static_assert(sizeof(SvbrdfFrameUniforms) == 48 + 32 * glsl::kSvbrdfMaxLights);

// SvbrdfInstances: an object's instance transforms.
struct SvbrdfInstanceUniforms {
  glm::mat4 world[glsl::kSvbrdfMaxInstances];
  glm::mat4 normal[glsl::kSvbrdfMaxInstances];
};

}  // namespace render
