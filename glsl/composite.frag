#version 450
#extension GL_GOOGLE_include_directive : require
// Final pass into the output image (offscreen or swapchain): the opaque image (already over the
// background) and, when TRANSLUCENT is defined, the pixel's translucent fragments blended over it
// front to back; then sRGB encoding. Two variants, because llvmpipe pays for the translucent
// path's code even when a uniform branch skips it.
#include "color.glsl"

layout(set = 0, binding = 0) uniform sampler2D opaque_color;  // premultiplied, linear
#ifdef TRANSLUCENT
layout(std430, set = 0, binding = 1) readonly buffer OitCounts { uint oit_counts[]; };
layout(std430, set = 0, binding = 2) readonly buffer OitFragments { uint oit_fragments[]; };
#endif

// x: width; y: fragment slots per pixel; z: unused;
// w: bit 0 = write straight (not premultiplied) alpha, bit 1 = the output format encodes sRGB itself
layout(push_constant) uniform CompositePush { uvec4 target; } pc;

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 result = texelFetch(opaque_color, p, 0);
#ifdef TRANSLUCENT
  const uint pixel = uint(p.y) * pc.target.x + uint(p.x);
  // The renderer never asks for more slots than MAX_OIT_LAYERS (glsl/CMakeLists.txt); the constant
  // also gives the quadratic selection below a bound known when the shader is compiled.
  const uint n = min(oit_counts[pixel], min(pc.target.y, uint(MAX_OIT_LAYERS)));
  const uint first = pixel * pc.target.y;
  // Visit the fragments in (depth, slot) order by repeated selection of the next one: no local
  // arrays (slow on CPU devices), exact order, ties broken by slot.
  vec3 sum = vec3(0.0);
  float transmittance = 1.0;
  float last_depth = -1.0;
  uint last_slot = 0u;
  for (uint k = 0u; k < n; ++k) {
    float best_depth = 3.0;
    uint best_slot = 0xFFFFFFFFu;
    for (uint i = 0u; i < n; ++i) {
      const float d = uintBitsToFloat(oit_fragments[(first + i) * 3u]);
      const bool after = d > last_depth || (d == last_depth && i > last_slot);
      const bool nearer = d < best_depth || (d == best_depth && i < best_slot);
      if (after && nearer) {
        best_depth = d;
        best_slot = i;
      }
    }
    const uint base = (first + best_slot) * 3u;
    const vec4 c = vec4(unpackHalf2x16(oit_fragments[base + 1u]), unpackHalf2x16(oit_fragments[base + 2u]));
    sum += transmittance * c.rgb;
    transmittance *= 1.0 - c.a;
    last_depth = best_depth;
    last_slot = best_slot;
  }
  result = vec4(sum, 1.0 - transmittance) + transmittance * result;
#endif
  if ((pc.target.w & 1u) != 0u && result.a > 0.0) result.rgb /= result.a;
  const vec3 rgb = (pc.target.w & 2u) != 0u ? clamp(result.rgb, 0.0, 1.0) : srgb_encode(result.rgb);
  out_color = vec4(rgb, clamp(result.a, 0.0, 1.0));
}
