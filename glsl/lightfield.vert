#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "lightfield": the proxy mesh (the model the slabs were cast against), its
// object-space position out, so each fragment can form its eye ray.
#include "mesh_push.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;  // the shared mesh vertex layout (unused attributes warn)

layout(location = 0) out vec3 object_position;
layout(location = 1) out vec2 uv;

void main() {
  gl_Position = pc.clip_from_object * vec4(in_position, 1.0);
  object_position = in_position;
  uv = in_uv;
}
