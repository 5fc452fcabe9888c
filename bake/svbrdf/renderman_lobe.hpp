// The second lobe model of the BRDF maps: RenderMan's own specular(), exactly as the shaders
// compute it (SHADERS.md, bake/shading/light.hpp), with a Lambertian term beside it:
//
//   Ci(l, v) = rho_d max(0, n.l) + rho_s pow(max(0, n.h), 1 / roughness),   h = normalize(l + v)
//
// for a distant light of intensity 1 (l towards the light, v towards the eye, unit vectors in one
// frame). Unlike the Ward lobe it has no light cosine and no normalisation: it is what Kd *
// diffuse(Nf) + Ks * specular(Nf, V, roughness) gives for one light, so a shader of that form
// (plastic, wood, marble, bumpmap, screen) is reproduced exactly by per-texel rho_d = Cs Kd-like
// factors, rho_s = the specular colour, its roughness and its (bumped) normal. Evaluation rules
// (the GLSL copy, glsl/include/renderman_lobe.glsl, follows them exactly):
//   - the diffuse term is max(0, n.l); the lobe is not cut at n.l <= 0 (specular() is not);
//   - n.h <= 0, or l + v shorter than kMinHalfLength: the lobe term is 0.
#pragma once

#include "svbrdf/ward.hpp"

namespace svbrdf {

inline constexpr double kMinHalfLength = 1e-9;

// The two basis responses: Ci_c = rho_d_c * diffuse + rho_s_c * specular. The directions have
// their own type D (plain doubles while the fit differentiates with respect to n and roughness).
template <class T>
struct RenderManTerms {
  T diffuse;   // max(0, n.l)
  T specular;  // pow(max(0, n.h), 1 / roughness)
};

// `exponent` = 1 / roughness.
template <class T, class D>
RenderManTerms<T> renderman_terms(const V3<D>& l, const V3<D>& v, const V3<T>& n, const T& exponent) {
  using std::exp;
  using std::log;
  using std::sqrt;
  T cos_i = mixed_dot(n, l);
  if (!(cos_i > 0.0)) cos_i = T(0);
  V3<D> h{l.x + v.x, l.y + v.y, l.z + v.z};
  const D length = sqrt(dot(h, h));
  if (!(length > kMinHalfLength)) return {cos_i, T(0)};
  T hn = mixed_dot(n, h) / length;
  if (!(hn > 0.0)) return {cos_i, T(0)};
  return {cos_i, T(exp(exponent * log(hn)))};
}

}  // namespace svbrdf
