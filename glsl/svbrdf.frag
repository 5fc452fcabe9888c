#version 450
#extension GL_GOOGLE_include_directive : require
// Display mode "svbrdf": per pixel, the texel of the parameter maps (bake/svbrdf/maps.hpp
// "Evaluating a texel"; its lobe model in the lobe map's alpha: Ward/GMD or RenderMan) under the frame's distant and point lights plus the ambient term.
// The texel frame: N0 = the interpolated vertex normal, T0 = dP/ds from the screen-space
// derivatives of position and texture coordinates (exact per triangle: both are affine over it),
// made orthogonal to N0; B0 = N0 x T0. With the overlay on, the fit-error map as a heat map.
#include "mesh_push.glsl"
#include "svbrdf_bindings.glsl"
#include "color.glsl"
#include "renderman_lobe.glsl"
#include "ward.glsl"

layout(location = 0) in vec2 uv;
layout(location = 1) in vec3 world_position;
layout(location = 2) in vec3 world_normal;

#include "mesh_fragment.glsl"

void main() {
  // Derivatives first, in uniform control flow.
  const vec3 dp_dx = dFdx(world_position), dp_dy = dFdy(world_position);
  const vec2 duv_dx = dFdx(uv), duv_dy = dFdy(uv);

  const vec3 n0 = normalize(world_normal);
  const float det = duv_dx.x * duv_dy.y - duv_dx.y * duv_dy.x;
  vec3 dp_ds = det != 0.0 ? (dp_dx * duv_dy.y - dp_dy * duv_dx.y) / det : vec3(0.0);
  vec3 t0 = dp_ds - dot(dp_ds, n0) * n0;
  if (!(dot(t0, t0) > 1e-20)) t0 = abs(n0.x) < 0.9 ? vec3(1, 0, 0) - n0.x * n0 : vec3(0, 1, 0) - n0.y * n0;
  t0 = normalize(t0);
  const vec3 b0 = cross(n0, t0);

  const vec4 ambient = texture(ambient_map, uv);
  const vec3 rho_d = texture(diffuse_map, uv).rgb;
  const vec3 rho_s = texture(specular_map, uv).rgb;
  const vec4 lobe = texture(lobe_map, uv);
  const bool renderman = lobe.w > 0.5;  // one model per material, so this branch is coherent
  vec3 n = texture(normal_map, uv).xyz;
  n = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
  // The Ward frame (a cos, a sin, a normalisation) only where the texel's model needs it.
  const WardFrame f = renderman ? WardFrame(n, vec3(0.0), vec3(0.0)) : ward_frame(n, lobe.z);
  const float alpha_t = clamp(lobe.x, 0.01, 1.0), alpha_b = clamp(lobe.y, 0.01, 1.0);

  const vec3 v_world = normalize(frame.eye.xyz - world_position);
  const vec3 v = vec3(dot(v_world, t0), dot(v_world, b0), dot(v_world, n0));
  vec3 ci = ambient.rgb * frame.ambient.rgb;
  for (uint k = 0u; k < frame.count.x; ++k) {
    vec3 l_world = frame.light_vector[k].xyz;
    vec3 colour = frame.light_color[k].rgb;
    if (frame.light_vector[k].w != 0.0) {  // point light: RenderMan's Cl = intensity colour / |L|^2
      l_world -= world_position;
      colour /= max(dot(l_world, l_world), 1e-20);
      l_world = normalize(l_world);
    }
    const vec3 l = vec3(dot(l_world, t0), dot(l_world, b0), dot(l_world, n0));
    const vec2 terms = renderman ? renderman_terms(l, v, n, alpha_t) : ward_terms(l, v, f, alpha_t, alpha_b);
    ci += colour * (rho_d * terms.x + rho_s * terms.y);
  }
  vec4 c = vec4(ci, ambient.a);  // Ci is premultiplied by Oi, like the shader's
  if (pc.overlay.x != 0.0) c.rgb = heat(textureLod(error_map, uv, 0.0).r, pc.overlay.y, pc.overlay.z) * c.a;
  emit(c);
}
