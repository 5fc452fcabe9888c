#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "texture": the baked value texture (linear, premultiplied RGBA = Ci, Oi), unlit.
// Variants (glsl/CMakeLists.txt): OVERLAY shows the baked error map as a heat map instead of the
// colour; SOLID (fully opaque textures) and TRANSLUCENT select the pass, see mesh_fragment.glsl.
// The overlay is a variant, not a uniform branch, because llvmpipe pays for both sides of a
// branch (the error lookup and the heat map's logarithm cost about a third of the frame).
#include "mesh_push.glsl"
#include "color.glsl"

layout(set = 1, binding = 0) uniform sampler2D value_texture;
#ifdef OVERLAY
layout(set = 1, binding = 1) uniform sampler2D error_texture;
#endif

layout(location = 0) in vec2 uv;

#include "mesh_fragment.glsl"

void main() {
  vec4 c = texture(value_texture, uv);
#ifdef OVERLAY
  const float e = textureLod(error_texture, uv, 0.0).r;
  c.rgb = heat(e, pc.overlay.y, pc.overlay.z) * c.a;
#endif
  emit(c);
}
