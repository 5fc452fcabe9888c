#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "svbrdf": world-space position and normal for the per-pixel Ward evaluation.
#include "mesh_push.glsl"
#include "svbrdf_bindings.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec3 in_normal;

layout(location = 0) out vec2 uv;
layout(location = 1) out vec3 world_position;
layout(location = 2) out vec3 world_normal;

void main() {
  const uint i = pc.target.z;  // the instance (svbrdf_mode.cpp)
  gl_Position = pc.clip_from_object * vec4(in_position, 1.0);
  uv = in_uv;
  world_position = (instances.world[i] * vec4(in_position, 1.0)).xyz;
  world_normal = mat3(instances.normal[i]) * in_normal;
}
