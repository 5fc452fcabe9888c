#version 450
#extension GL_GOOGLE_include_directive : require
// ward.glsl (or with RENDERMAN renderman_lobe.glsl) on given inputs, for the comparison with
// bake/svbrdf/ward.hpp and renderman_lobe.hpp (tests/svbrdf/glsl_ward_test.cpp). Per case 12 floats
// in: l (3), v (3), n (3, unit), psi, alpha_t, alpha_b (RENDERMAN: alpha_t is the roughness);
// out: the two terms.
#include "renderman_lobe.glsl"
#include "ward.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Cases { float cases[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Terms { vec2 terms[]; };
layout(push_constant) uniform Count { uint count; } pc;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  const uint b = 12u * i;
  const vec3 l = vec3(cases[b], cases[b + 1u], cases[b + 2u]);
  const vec3 v = vec3(cases[b + 3u], cases[b + 4u], cases[b + 5u]);
  const vec3 n = vec3(cases[b + 6u], cases[b + 7u], cases[b + 8u]);
#ifdef RENDERMAN
  terms[i] = renderman_terms(l, v, n, cases[b + 10u]);
#else
  terms[i] = ward_terms(l, v, ward_frame(n, cases[b + 9u]), cases[b + 10u], cases[b + 11u]);
#endif
}
