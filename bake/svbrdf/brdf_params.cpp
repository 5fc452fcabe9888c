#include "svbrdf/brdf_params.hpp"

namespace svbrdf {

const char* lobe_model_name(LobeModel m) { return m == LobeModel::RenderMan ? "renderman" : "ward"; }

LobeFrame<double> lobe_frame(const BrdfParams& p) { return lobe_frame(normalized(to_v3(p.normal)), p.tangent_angle); }

double gmd_lobe(const BrdfParams& p, const Vec3& l, const Vec3& v) {
  LobeFrame<double> f = lobe_frame(p);
  V3<double> lv = to_v3(l);
  double cos_i = dot(f.n, lv);
  if (!(cos_i > 0.0)) return 0.0;
  WardTerms<double> w = ward_terms(lv, to_v3(v), f, p.alpha_t, p.alpha_b);
  return w.specular / (kPi * cos_i);
}

Rgb brdf(const BrdfParams& p, const Vec3& l, const Vec3& v) { return p.diffuse / kPi + p.specular * gmd_lobe(p, l, v); }

Rgb radiance(const BrdfParams& p, const Vec3& l, const Vec3& v) {
  if (p.lobe == LobeModel::RenderMan) {
    const RenderManTerms<double> r = renderman_terms(to_v3(l), to_v3(v), normalized(to_v3(p.normal)), 1.0 / p.alpha_t);
    return p.diffuse * r.diffuse + p.specular * r.specular;
  }
  WardTerms<double> w = ward_terms(to_v3(l), to_v3(v), lobe_frame(p), p.alpha_t, p.alpha_b);
  return p.diffuse * w.diffuse + p.specular * w.specular;
}

BrdfParams canonical(BrdfParams p) {
  p.normal.normalize();
  if (p.lobe == LobeModel::RenderMan) {
    p.alpha_b = p.alpha_t;
    p.tangent_angle = 0.0;
    return p;
  }
  // psi into (-pi/2, pi/2]: the lobe does not change under t -> -t.
  double psi = std::remainder(p.tangent_angle, kPi);
  if (psi <= -kPi / 2) psi += kPi;
  // Then into (-pi/4, pi/4] by exchanging the tangent and the bitangent.
  if (psi > kPi / 4) {
    psi -= kPi / 2;
    std::swap(p.alpha_t, p.alpha_b);
  } else if (psi <= -kPi / 4) {
    psi += kPi / 2;
    std::swap(p.alpha_t, p.alpha_b);
  }
  p.tangent_angle = psi;
  return p;
}

}  // namespace svbrdf
