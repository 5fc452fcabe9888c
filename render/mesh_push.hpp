// The push constants of every mesh pipeline, made from the one list the GLSL block is made from
// (glsl/include/mesh_push_fields.inc). GLM only, no Vulkan: tests compare it with the SPIR-V.
#pragma once

#include <glm/glm.hpp>

namespace render {

struct MeshPush {
#define MESH_PUSH_FIELD(type, name) glm::type name;
#include "glsl/include/mesh_push_fields.inc"
#undef MESH_PUSH_FIELD
};
static_assert(sizeof(MeshPush) == 128, "push constants must fit the guaranteed 128 bytes");

}  // namespace render
