#version 450
#extension GL_GOOGLE_include_directive : require
// Every mesh pipeline's vertex stage: node transform and projection, texture coordinates out.
#include "mesh_push.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec2 in_uv;

layout(location = 0) out vec2 uv;

void main() {
  gl_Position = pc.clip_from_object * vec4(in_position, 1.0);
  uv = in_uv;
}
