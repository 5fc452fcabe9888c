#version 450
#extension GL_GOOGLE_include_directive : require
// The light-field lookup of given rays, written to a buffer: the test of the GLSL lookup against
// the CPU one. One invocation per ray.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform sampler2DArray lf_values;
layout(set = 0, binding = 1) uniform sampler2D lf_table;
layout(std430, set = 0, binding = 2) readonly buffer Rays { vec4 rays[]; };  // origin, direction pairs
layout(std430, set = 0, binding = 3) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform ProbePush { uint count; } probe;

#include "lightfield_lookup.glsl"

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= probe.count) return;
  results[i] = lf_lookup(lf_values, lf_table, rays[2 * i].xyz, rays[2 * i + 1].xyz);
}
