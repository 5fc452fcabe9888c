// The RenderMan lobe model of the BRDF maps in GLSL: the same formula and evaluation rules as
// bake/svbrdf/renderman_lobe.hpp (keep the two in step; svbrdf_glsl_test compares them):
//   Ci(l, v) = rho_d max(0, n.l) + rho_s pow(max(0, n.h), 1 / roughness),   h = normalize(l + v)
// for a distant light of intensity 1: RenderMan's Kd diffuse() + Ks specular() for one light.
//   - the lobe is not cut at n.l <= 0;  n.h <= 0 or |l + v| <= kRenderManMinHalfLength: no lobe.

const float kRenderManMinHalfLength = 1e-9;

// (diffuse, specular) basis responses: Ci_c = rho_d_c * x + rho_s_c * y.
vec2 renderman_terms(vec3 l, vec3 v, vec3 n, float roughness) {
  const float cos_i = max(dot(n, l), 0.0);
  const vec3 h = l + v;
  const float length_h = length(h);
  if (!(length_h > kRenderManMinHalfLength)) return vec2(cos_i, 0.0);
  const float hn = dot(n, h) / length_h;
  if (!(hn > 0.0)) return vec2(cos_i, 0.0);
  return vec2(cos_i, pow(hn, 1.0 / roughness));
}
