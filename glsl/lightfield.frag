#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "lightfield": this fragment of the proxy (the mesh the slabs were cast against) seen
// from the eye, looked up in the light field's slabs with depth correction (lightfield_lookup.glsl):
// the proxy gives the silhouette and the point every camera sample looks at. The eye's
// object-space position arrives in pc.base_color.xyz (render/lightfield_mode.cpp). The OVERLAY variant (error overlay on) tints
// each fragment by the slab its ray used (+x red, -x dark red, +y green, ...) over a checker of
// the texture coordinates. Variants rather than a uniform branch: llvmpipe runs both sides.
#include "mesh_push.glsl"

layout(set = 1, binding = 0) uniform sampler2DArray lf_values;
layout(set = 1, binding = 2) uniform sampler2DArray lf_depths;
#define LF_SET 1
#define LF_TABLE_BINDING 1

layout(location = 0) in vec3 object_position;
layout(location = 1) in vec2 uv;

#include "lightfield_lookup.glsl"
#include "mesh_fragment.glsl"

void main() {
  const vec3 eye = pc.base_color.xyz;
  const vec3 direction = object_position - eye;
  vec4 c = lf_lookup_point(lf_values, lf_depths, eye, object_position);
#ifdef OVERLAY
  {
    const vec3 ad = abs(direction);
    int axis = 0;
    if (ad.y > ad[axis]) axis = 1;
    if (ad.z > ad[axis]) axis = 2;
    vec3 tint = vec3(0.0);
    tint[axis] = direction[axis] < 0.0 ? 1.0 : 0.5;
    // Slab colours over a checker of the texture coordinates (which also shows the charts).
    const float check = (int(floor(uv.x * 16.0)) + int(floor(uv.y * 16.0))) % 2 == 0 ? 1.0 : 0.8;
    c = vec4(mix(c.rgb, tint * c.a, 0.5) * check, c.a);
  }
#else
  if (uv.x < -1e30) c = vec4(0.0);  // reads uv, which the shared vertex layout provides
#endif
  emit(c);
}
