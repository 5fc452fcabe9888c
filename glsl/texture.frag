#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "texture": the baked value texture (linear, premultiplied RGBA = Ci, Oi), unlit;
// with the overlay on, the baked error map as a heat map instead of the colour.
#include "mesh_push.glsl"
#include "color.glsl"

layout(set = 1, binding = 0) uniform sampler2D value_texture;
layout(set = 1, binding = 1) uniform sampler2D error_texture;

layout(location = 0) in vec2 uv;

#include "mesh_fragment.glsl"

void main() {
  vec4 c = texture(value_texture, uv);
  if (pc.overlay.x != 0.0) {
    const float e = textureLod(error_texture, uv, 0.0).r;
    c.rgb = heat(e, pc.overlay.y, pc.overlay.z) * c.a;
  }
  emit(c);
}
