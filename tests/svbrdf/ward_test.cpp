// The Ward/GMD model: reciprocity, energy (quadrature over the hemisphere), limits, frames.
#include "svbrdf/directions.hpp"
#include "svbrdf/frame.hpp"
#include "svbrdf/brdf_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace svbrdf {
namespace {

BrdfParams lobe_only(double at, double ab, double psi = 0.0, Vec3 n = Vec3::UnitZ()) {
  BrdfParams p;
  p.specular = Rgb::Ones();
  p.alpha_t = at;
  p.alpha_b = ab;
  p.tangent_angle = psi;
  p.normal = n.normalized();
  return p;
}

BrdfParams random_params(Random& r) {
  BrdfParams p;
  for (int c = 0; c < 3; ++c) {
    p.specular[c] = 0.6 * r.uniform();
    p.diffuse[c] = (1.0 - p.specular[c]) * r.uniform();
  }
  p.alpha_t = 0.02 + 0.8 * r.uniform();
  p.alpha_b = 0.02 + 0.8 * r.uniform();
  p.tangent_angle = 2 * kPi * r.uniform();
  p.normal = Vec3(0.8 * (r.uniform() - 0.5), 0.8 * (r.uniform() - 0.5), 1.0).normalized();
  return p;
}

Vec3 random_upper(Random& r) { return hemisphere_direction(r.uniform(), r.uniform()); }

TEST(WardModel, ReciprocityOnRandomDirections) {
  Random r(11);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    BrdfParams p = random_params(r);
    Vec3 l = random_upper(r), v = random_upper(r);
    Rgb f_lv = brdf(p, l, v), f_vl = brdf(p, v, l);
    LobeFrame<double> f = lobe_frame(p);
    if (dot(f.n, to_v3(l)) <= 0 || dot(f.n, to_v3(v)) <= 0) continue;  // BRDF lives above n
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(f_lv[c], f_vl[c], 1e-12 * std::max(1.0, f_lv[c]));
    // Ci is f times pi times the light's cosine, so swapping the roles changes it by that ratio.
    Rgb ci_lv = radiance(p, l, v), ci_vl = radiance(p, v, l);
    double cl = dot(f.n, to_v3(l)), cv = dot(f.n, to_v3(v));
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(ci_lv[c] * cv, ci_vl[c] * cl, 1e-12 * std::max(1.0, ci_lv[c]));
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

// Directional albedo of the GMD lobe (rho_s = 1, normal z) for incident direction l, by quadrature
// in slope space: the half vector m = normalize(s_x, s_y, 1) with (s_x, s_y) = (a_t r cos phi,
// a_b r sin phi) turns the exponent into r^2, so r in [0, 6] holds all but exp(-36) of the lobe.
// Change of variables: dw_v = 4 (l.m) dw_m, dw_m = m_z^3 ds_x ds_y, ds_x ds_y = a_t a_b r dr dphi.
double albedo_slope_quadrature(double at, double ab, const Vec3& l, int nr, int nphi) {
  BrdfParams p = lobe_only(at, ab);
  LobeFrame<double> frame = lobe_frame(p);  // once: gmd_lobe() would rebuild it per call
  V3<double> lv = to_v3(l);
  double cos_i = l.z();
  double sum = 0.0, dr = 6.0 / nr, dphi = 2 * kPi / nphi;
  for (int i = 0; i < nr; ++i) {
    double rr = (i + 0.5) * dr;
    for (int j = 0; j < nphi; ++j) {
      double phi = (j + 0.5) * dphi;
      Vec3 m = Vec3(at * rr * std::cos(phi), ab * rr * std::sin(phi), 1.0).normalized();
      double lm = l.dot(m);
      if (lm <= 0) continue;
      Vec3 v = 2 * lm * m - l;
      if (v.z() <= 0) continue;
      double jacobian = 4 * lm * m.z() * m.z() * m.z() * at * ab * rr;
      // ward_terms' specular term is pi f_GMD cos_i: divide both out to get f_GMD.
      double f = ward_terms(lv, to_v3(v), frame, at, ab).specular / (kPi * cos_i);
      sum += f * v.z() * jacobian * dr * dphi;
    }
  }
  return sum;
}

// The same albedo by plain quadrature over the view hemisphere (fine for wide lobes only).
double albedo_hemisphere_quadrature(double at, double ab, const Vec3& l, int nz, int nphi) {
  BrdfParams p = lobe_only(at, ab);
  double sum = 0.0;
  for (int i = 0; i < nz; ++i)
    for (int j = 0; j < nphi; ++j) {
      Vec3 v = hemisphere_direction((i + 0.5) / nz, (j + 0.5) / nphi);
      sum += gmd_lobe(p, l, v) * v.z();
    }
  return sum * 2 * kPi / (static_cast<double>(nz) * nphi);
}

Vec3 incident(double theta_deg, double phi_deg) {
  double th = theta_deg * kPi / 180, ph = phi_deg * kPi / 180;
  return {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
}

TEST(WardModel, QuadraturesAgreeOnAWideLobe) {
  // Cross-checks the slope-space quadrature (used below for narrow lobes) against the plain one.
  for (double theta : {0.0, 45.0, 75.0}) {
    Vec3 l = incident(theta, 30.0);
    double a = albedo_slope_quadrature(0.5, 0.3, l, 300, 360);
    double b = albedo_hemisphere_quadrature(0.5, 0.3, l, 500, 1000);
    EXPECT_NEAR(a, b, 2e-3) << "theta " << theta;
  }
}

// Energy: the directional albedo of the GMD lobe stays at or below 1 over the roughness range
// [kMinRoughness, kMaxRoughness], anisotropic pairs included, for incidence up to 89 degrees.
// Tolerance 2e-3: the quadrature's own error (cut integrand at the horizon, midpoint rule). On
// this grid of cases the 200 x 240 rule used here differs from a 1600 x 1920 one by at most
// 7.8e-4 (measured once, offline; the finest rule's largest albedo was 0.999901), and the test
// above ties the rule to an independent one.
TEST(WardModel, GmdLobeAlbedoIsAtMostOne) {
  const double roughness[] = {kMinRoughness, 0.05, 0.2, 0.5, kMaxRoughness};
  double worst = 0.0;
  for (double at : roughness)
    for (double ab : roughness)
      for (double theta : {0.0, 30.0, 60.0, 80.0, 89.0})
        for (double phi : {0.0, 45.0, 90.0}) {
          double albedo = albedo_slope_quadrature(at, ab, incident(theta, phi), 200, 240);
          EXPECT_LE(albedo, 1.0 + 2e-3) << at << " " << ab << " " << theta << " " << phi;
          worst = std::max(worst, albedo);
        }
  RecordProperty("max_albedo", std::to_string(worst));
  std::printf("largest GMD lobe albedo over the grid: %.6f\n", worst);
}

// The normalisation is right (not merely bounded): narrow lobes reflect all but what falls below
// the horizon, so their albedo is close to 1 away from grazing.
TEST(WardModel, NarrowLobesReflectNearlyEverything) {
  for (double at : {kMinRoughness, 0.03})
    for (double ab : {kMinRoughness, 0.05})
      for (double theta : {0.0, 30.0, 60.0}) {
        double albedo = albedo_slope_quadrature(at, ab, incident(theta, 20.0), 200, 240);
        EXPECT_GT(albedo, 0.97) << at << " " << ab << " " << theta;
        EXPECT_LE(albedo, 1.0 + 2e-3);
      }
}

TEST(WardModel, PeakValueAtNormalIncidence) {
  // l = v = n: h = 2n, (h.h)/(h.n)^4 = 1/4, exponent 0: f = 1/(4 pi a_t a_b), Ward's value.
  for (double at : {0.01, 0.1, 0.7})
    for (double ab : {0.02, 0.3}) {
      BrdfParams p = lobe_only(at, ab, 0.3);
      EXPECT_NEAR(gmd_lobe(p, Vec3::UnitZ(), Vec3::UnitZ()) * 4 * kPi * at * ab, 1.0, 1e-12);
    }
}

TEST(WardModel, DiffuseOnlyIsLambertAndIgnoresTheView) {
  Random r(5);
  BrdfParams p;
  p.diffuse = Rgb(0.2, 0.5, 0.8);
  p.normal = Vec3(0.1, -0.2, 1.0).normalized();
  for (int i = 0; i < 1000; ++i) {
    Vec3 l = random_upper(r), v = random_upper(r);
    double cos_i = std::max(0.0, p.normal.dot(l));
    Rgb ci = radiance(p, l, v);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(ci[c], p.diffuse[c] * cos_i, 1e-15);
    Rgb f = brdf(p, l, v);
    if (cos_i > 0) {
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(f[c], p.diffuse[c] / kPi, 1e-15);
    }
  }
}

TEST(WardModel, LightBehindTheNormalGivesZero) {
  Random r(6);
  for (int i = 0; i < 1000; ++i) {
    BrdfParams p = random_params(r);
    Vec3 l = random_upper(r), v = random_upper(r);
    l = l - 2 * l.dot(p.normal) * p.normal;  // mirror below the lobe's normal
    if (l.dot(p.normal) >= 0) continue;
    EXPECT_EQ(radiance(p, l, v).abs().maxCoeff(), 0.0);
  }
}

TEST(WardModel, GrazingDirectionsStayFinite) {
  BrdfParams p = lobe_only(0.01, 0.01);
  p.diffuse = Rgb::Constant(0.1);
  for (double eps : {1e-3, 1e-6, 1e-9, 1e-12, 0.0}) {
    Vec3 l = Vec3(1.0, 0.0, eps).normalized(), v = Vec3(-1.0, 1e-9, eps).normalized();
    Rgb ci = radiance(p, l, v);
    EXPECT_TRUE(ci.allFinite()) << eps;
    EXPECT_GE(ci.minCoeff(), 0.0);
  }
}

TEST(WardModel, NarrowLobeConcentratesAtTheMirrorDirection) {
  // 5 degrees off the mirror direction the half vector is 2.5 degrees (0.0436 rad) off the
  // normal: with a = 0.01 the exponent is about (0.0436 / 0.01)^2 = 19, a factor e^-19.
  BrdfParams p = lobe_only(0.01, 0.01);
  Vec3 l = incident(40, 0), mirror = incident(40, 180);
  double peak = gmd_lobe(p, l, mirror);
  double off = gmd_lobe(p, l, incident(45, 180));
  EXPECT_GT(peak, 1e6 * off);
  EXPECT_LT(peak, 1e10 * off);
}

TEST(WardModel, IsotropicLobeIgnoresTheTangentAngle) {
  Random r(7);
  for (int i = 0; i < 500; ++i) {
    BrdfParams p = random_params(r);
    p.alpha_b = p.alpha_t;
    BrdfParams q = p;
    q.tangent_angle += 2 * kPi * r.uniform();
    Vec3 l = random_upper(r), v = random_upper(r);
    Rgb a = radiance(p, l, v), b = radiance(q, l, v);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(a[c], b[c], 1e-12 * std::max(1.0, a[c]));
  }
}

TEST(WardModel, CanonicalFormIsTheSameLobe) {
  Random r(8);
  for (int i = 0; i < 2000; ++i) {
    BrdfParams p = random_params(r);
    p.tangent_angle = 20 * (r.uniform() - 0.5);
    BrdfParams q = canonical(p);
    EXPECT_GT(q.tangent_angle, -kPi / 4 - 1e-15);
    EXPECT_LE(q.tangent_angle, kPi / 4 + 1e-15);
    Vec3 l = random_upper(r), v = random_upper(r);
    Rgb a = radiance(p, l, v), b = radiance(q, l, v);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(a[c], b[c], 1e-10 * std::max(1.0, a[c]));
  }
  // The tangent really matters: an anisotropic lobe turned by 90 degrees differs.
  BrdfParams p = lobe_only(0.05, 0.4);
  BrdfParams q = p;
  q.tangent_angle = kPi / 2;
  Vec3 l = incident(30, 0), v = incident(40, 180);
  EXPECT_GT(std::abs(gmd_lobe(p, l, v) - gmd_lobe(q, l, v)), 0.1 * gmd_lobe(p, l, v));
}

TEST(WardModel, AnisotropyStretchesAlongTheTangent) {
  // a_t > a_b: moving the half vector along t costs less than along b. v tilted by 0.3 rad
  // tilts the half vector by 0.15 rad: exponent (0.15/0.3)^2 = 0.25 along t, (0.15/0.05)^2 = 9
  // along b.
  BrdfParams p = lobe_only(0.3, 0.05);
  Vec3 l = Vec3::UnitZ();
  Vec3 along_t = Vec3(std::sin(0.3), 0, std::cos(0.3));  // v tilted towards +x (= t at psi 0)
  Vec3 along_b = Vec3(0, std::sin(0.3), std::cos(0.3));
  EXPECT_GT(gmd_lobe(p, l, along_t), 100 * gmd_lobe(p, l, along_b));
  p.tangent_angle = kPi / 2;  // t is now +y
  EXPECT_GT(gmd_lobe(p, l, along_b), 100 * gmd_lobe(p, l, along_t));
}

TEST(TexelFrame, OrthonormalRightHandedAndRoundTrips) {
  Random r(9);
  for (int i = 0; i < 200; ++i) {
    Vec3 n(r.uniform() - 0.5, r.uniform() - 0.5, r.uniform() - 0.5);
    Vec3 d(r.uniform() - 0.5, r.uniform() - 0.5, r.uniform() - 0.5);
    if (n.norm() < 0.1 || n.normalized().cross(d).norm() < 0.1) continue;
    TexelFrame f = TexelFrame::from_normal_tangent(3.0 * n, d);
    EXPECT_NEAR(f.normal().dot(n.normalized()), 1.0, 1e-12);
    EXPECT_NEAR(f.tangent().norm(), 1.0, 1e-12);
    EXPECT_NEAR(f.tangent().dot(f.normal()), 0.0, 1e-12);
    EXPECT_GT(f.tangent().dot(d), 0.0);  // points along increasing s
    EXPECT_NEAR((f.normal().cross(f.tangent()) - f.bitangent()).norm(), 0.0, 1e-12);
    Vec3 w(r.uniform(), r.uniform(), r.uniform());
    EXPECT_NEAR((f.to_world(f.to_local(w)) - w).norm(), 0.0, 1e-12);
  }
  EXPECT_THROW(TexelFrame::from_normal_tangent(Vec3::Zero(), Vec3::UnitX()), std::invalid_argument);
  EXPECT_THROW(TexelFrame::from_normal_tangent(Vec3::UnitZ(), Vec3(0, 0, 2)), std::invalid_argument);
}

TEST(TexelFrame, WorldRadianceMatchesLocal) {
  TexelFrame f = TexelFrame::from_normal_tangent(Vec3(0, 1, 0), Vec3(1, 0, 0.2));
  BrdfParams p = lobe_only(0.1, 0.3, 0.2, Vec3(0.1, 0.0, 1.0));
  Vec3 l_local = incident(30, 10), v_local = incident(35, 190);
  Rgb a = radiance(p, l_local, v_local);
  Rgb b = radiance_world(p, f, f.to_world(l_local), f.to_world(v_local));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-12 * a[c]);
  EXPECT_GT(a[0], 0.0);
}

}  // namespace
}  // namespace svbrdf
