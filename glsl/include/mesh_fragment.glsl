// The end of every mesh fragment shader: route a premultiplied colour to the opaque pass (colour
// attachment) or to the translucent pass (k-buffer), by the thresholds in the push constants.
// Compiled twice: plain for the opaque pass, with TRANSLUCENT defined for the translucent pass.
#ifdef TRANSLUCENT
#include "oit.glsl"
#else
layout(location = 0) out vec4 out_color;
#endif

void emit(vec4 premultiplied) {
  const float a = premultiplied.a;
  if (a < pc.alpha.y) discard;  // a hole
#ifdef TRANSLUCENT
  if (a >= pc.alpha.x) discard;  // opaque: drawn by the opaque pass
  // Hidden by an opaque surface. Tested here rather than by a depth attachment with early
  // fragment tests: llvmpipe runs this shader's stores even for fragments that then fail a late
  // depth test, and a store is a side effect that a later test cannot undo.
  if (gl_FragCoord.z >= texelFetch(opaque_depth, ivec2(gl_FragCoord.xy), 0).r) discard;
  const uint pixel = uint(gl_FragCoord.y) * pc.target.x + uint(gl_FragCoord.x);
  const uint slot = atomicAdd(oit_counts[pixel], 1u);
  if (slot < pc.target.y) {
    const uint base = (pixel * pc.target.y + slot) * kOitWordsPerFragment;
    oit_fragments[base] = floatBitsToUint(gl_FragCoord.z);
    oit_fragments[base + 1u] = packHalf2x16(premultiplied.rg);
    oit_fragments[base + 2u] = packHalf2x16(premultiplied.ba);
  } else {
    atomicAdd(oit_overflow, 1u);
  }
#else
  if (a < pc.alpha.x) discard;  // translucent: drawn by the translucent pass
  out_color = vec4(premultiplied.rgb / a, 1.0);
#endif
}
