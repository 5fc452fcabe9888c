// The GLSL Ward/GMD evaluation of the viewer's BRDF mode
// (glsl/include/ward.glsl, run as a compute shader on the Vulkan device, lavapipe here, under the
// validation layer) equals the CPU formula (bake/svbrdf/ward.hpp) within 1e-3 relative on random
// directions and parameters: |gpu - cpu| <= 1e-3 |cpu| + 1e-6 for both terms (the 1e-6 absolute
// floor only covers exp() underflowing in float, far below anything visible; the case counts
// below show that most lobe values are large enough for the relative part to decide).
//
// Cases: light uniform on the whole sphere (so n.l <= 0 and the lobe's h.n cut-off occur), the
// view uniform too for half the cases and near the mirror direction for the others, lobe normals within 70 degrees of the reference normal, tangent angles in
// [-pi/4, pi/4], roughnesses log-uniform in the fit's range [0.01, 1]. Cases within 1e-4 of a
// branch of the evaluation rules (n.l = 0, h.n = kMinHn) are left out: float and double may
// legitimately fall on different sides there.
#include "svbrdf/renderman_lobe.hpp"

#include "svbrdf_glsl_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using svbrdf::V3;

struct Case {
  float l[3], v[3], n[3], psi, at, ab;
};

V3<double> v3(const float* p) { return {p[0], p[1], p[2]}; }

svbrdf::WardTerms<double> cpu_terms(const Case& c, double scale_at = 1.0) {
  const svbrdf::LobeFrame<double> f = svbrdf::lobe_frame(v3(c.n), double(c.psi));
  return svbrdf::ward_terms(v3(c.l), v3(c.v), f, double(c.at) * scale_at, double(c.ab));
}

std::vector<Case> random_cases(int count) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sphere = [&] {
    const double z = 2 * u(rng) - 1, phi = 2 * svbrdf::kPi * u(rng), r = std::sqrt(1 - z * z);
    return svbrdf::Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  std::vector<Case> out;
  while (static_cast<int>(out.size()) < count) {
    Case c;
    const double tilt = std::acos(1 - u(rng) * (1 - std::cos(70.0 * svbrdf::kPi / 180))), az = 2 * svbrdf::kPi * u(rng);
    const svbrdf::Vec3 n(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
    c.psi = float((u(rng) - 0.5) * svbrdf::kPi / 2);
    c.at = float(std::exp(std::log(0.01) * u(rng)));
    c.ab = float(std::exp(std::log(0.01) * u(rng)));
    const svbrdf::Vec3 l = sphere();
    // Every other case looks near the mirror direction (within a few roughnesses), where the lobe
    // is large; the others anywhere.
    svbrdf::Vec3 v = sphere();
    if (out.size() % 2 == 0) {
      const svbrdf::Vec3 mirror = 2 * l.dot(n) * n - l;
      const double spread = 3.0 * std::max(c.at, c.ab) * u(rng);
      v = (mirror + spread * sphere()).normalized();
    }
    for (int k = 0; k < 3; ++k) c.l[k] = float(l[k]), c.v[k] = float(v[k]), c.n[k] = float(n[k]);
    // Away from the branches of the rules.
    const V3<double> nn = v3(c.n), ll = v3(c.l), vv = v3(c.v);
    const double cos_i = svbrdf::dot(nn, ll);
    const double hn = cos_i + svbrdf::dot(nn, vv);
    if (std::abs(cos_i) < 1e-4 || std::abs(hn - svbrdf::kMinHn) < 1e-4) continue;
    out.push_back(c);
  }
  return out;
}

std::vector<float> flatten(const std::vector<Case>& cases) {
  std::vector<float> f;
  for (const Case& c : cases)
    f.insert(f.end(), {c.l[0], c.l[1], c.l[2], c.v[0], c.v[1], c.v[2], c.n[0], c.n[1], c.n[2], c.psi, c.at, c.ab});
  return f;
}

bool close(double gpu, double cpu) { return std::abs(gpu - cpu) <= 1e-3 * std::abs(cpu) + 1e-6; }

// One case's GPU terms against the CPU's: counts (and reports the first few) that differ, and
// keeps the largest relative lobe difference where the lobe is above 1e-3.
void compare_case(std::size_t k, double gd, double gs, double cd, double cs, int& bad, double& worst) {
  if (!close(gd, cd) || !close(gs, cs)) {
    if (++bad <= 5)
      ADD_FAILURE() << "case " << k << ": gpu (" << gd << ", " << gs << ") cpu (" << cd << ", " << cs << ")";
  }
  if (cs > 1e-3) worst = std::max(worst, std::abs(gs - cs) / cs);
}

TEST(GlslWard, EqualsTheCpuFormulaWithinOneThousandth) {
  const std::vector<Case> cases = random_cases(20000);
  const render::LobeGlslResult r = render::run_lobe_glsl(flatten(cases), true);
  ASSERT_EQ(r.terms.size(), 2 * cases.size());
  EXPECT_EQ(r.validation_messages, 0u);
  int zero = 0, diffuse_only = 0, lobe = 0, lobe_large = 0, bad = 0, bad_perturbed = 0;
  double worst = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const svbrdf::WardTerms<double> c = cpu_terms(cases[k]);
    const double gd = r.terms[2 * k], gs = r.terms[2 * k + 1];
    if (c.diffuse == 0)
      ++zero;
    else if (c.specular == 0)
      ++diffuse_only;
    else
      ++lobe;
    if (c.specular > 1e-3) ++lobe_large;
    compare_case(k, gd, gs, c.diffuse, c.specular, bad, worst);
    // The comparison can fail: a 1 % change of one roughness is caught.
    const svbrdf::WardTerms<double> p = cpu_terms(cases[k], 1.01);
    if (!close(gs, p.specular)) ++bad_perturbed;
  }
  EXPECT_EQ(bad, 0);
  // Every branch of the rules is exercised, and the lobe mostly well above the absolute floor.
  EXPECT_GT(zero, 1000);
  EXPECT_GT(diffuse_only, 100);
  EXPECT_GT(lobe, 5000);
  EXPECT_GT(lobe_large, 3000);
  EXPECT_GT(bad_perturbed, lobe_large / 2);
  std::printf(
      "%zu cases on %s: %d with n.l <= 0, %d diffuse only, %d with the lobe (%d above 1e-3); largest "
      "relative lobe difference %.3g; a 1%% roughness change fails %d cases\n",
      cases.size(), r.device.c_str(), zero, diffuse_only, lobe, lobe_large, worst, bad_perturbed);
}

// The RenderMan lobe (glsl/include/renderman_lobe.glsl against renderman_lobe.hpp), on the same
// kind of cases (the roughness is alpha_t), within the same 1e-3 relative + 1e-6; cases within
// 1e-4 of its branches (n.h = 0) are left out.
svbrdf::RenderManTerms<double> cpu_renderman(const Case& c, double scale_roughness = 1.0) {
  return svbrdf::renderman_terms(v3(c.l), v3(c.v), v3(c.n), 1.0 / (double(c.at) * scale_roughness));
}

TEST(GlslRenderManLobe, EqualsTheCpuFormulaWithinOneThousandth) {
  std::vector<Case> cases;
  for (const Case& c : random_cases(24000)) {
    const V3<double> n = v3(c.n), l = v3(c.l), v = v3(c.v);
    const V3<double> h{l.x + v.x, l.y + v.y, l.z + v.z};
    const double length = std::sqrt(svbrdf::dot(h, h));
    if (length < 1e-3 || std::abs(svbrdf::dot(n, h) / length) < 1e-4) continue;
    if (cases.size() < 20000) cases.push_back(c);
  }
  const render::LobeGlslResult r = render::run_lobe_glsl(flatten(cases), true, true);
  ASSERT_EQ(r.terms.size(), 2 * cases.size());
  EXPECT_EQ(r.validation_messages, 0u);
  int behind = 0, lobe_large = 0, no_lobe = 0, bad = 0, bad_perturbed = 0;
  double worst = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const svbrdf::RenderManTerms<double> c = cpu_renderman(cases[k]);
    const double gd = r.terms[2 * k], gs = r.terms[2 * k + 1];
    if (c.diffuse == 0 && c.specular > 0) ++behind;  // the lobe is not cut at n.l <= 0
    if (c.specular == 0) ++no_lobe;
    if (c.specular > 1e-3) ++lobe_large;
    compare_case(k, gd, gs, c.diffuse, c.specular, bad, worst);
    if (!close(gs, cpu_renderman(cases[k], 1.01).specular)) ++bad_perturbed;
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(behind, 1000);
  EXPECT_GT(no_lobe, 1000);
  EXPECT_GT(lobe_large, 3000);
  EXPECT_GT(bad_perturbed, lobe_large / 2);
  std::printf(
      "%zu cases on %s: %d lobes behind the normal's horizon, %d without lobe, %d above 1e-3; largest relative "
      "lobe difference %.3g; a 1%% roughness change fails %d cases\n",
      cases.size(), r.device.c_str(), behind, no_lobe, lobe_large, worst, bad_perturbed);
}

}  // namespace
