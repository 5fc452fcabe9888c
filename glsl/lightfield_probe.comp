#version 450
#extension GL_GOOGLE_include_directive : require
// The light-field lookup of given (eye, surface point) pairs, written to a buffer: the test of the
// GLSL lookup against the CPU one. One invocation per pair.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform sampler2DArray lf_values;
layout(set = 0, binding = 2) uniform sampler2DArray lf_depths;
#define LF_SET 0
#define LF_TABLE_BINDING 1
layout(std430, set = 0, binding = 3) readonly buffer Pairs { vec4 pairs[]; };  // eye, point
layout(std430, set = 0, binding = 4) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform ProbePush { uint count; } probe;

#include "lightfield_lookup.glsl"

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= probe.count) return;
  results[i] = lf_lookup_point(lf_values, lf_depths, pairs[2 * i].xyz, pairs[2 * i + 1].xyz);
}
