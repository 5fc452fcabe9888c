#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "gltf": the material's base colour (factor times texture, straight alpha), unlit.
#include "mesh_push.glsl"

layout(set = 1, binding = 0) uniform sampler2D base_color_texture;  // sRGB: decoded by the sampler

layout(location = 0) in vec2 uv;

#include "mesh_fragment.glsl"

void main() {
  vec4 c = pc.base_color * texture(base_color_texture, uv);
  if (pc.alpha.z == 0.0) c.a = 1.0;  // alphaMode OPAQUE ignores alpha
  emit(vec4(c.rgb * c.a, c.a));
}
