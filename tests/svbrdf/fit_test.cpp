// The per-texel fit on data generated from the model itself: parameters come back, the error is
// reported and bounded, constraints hold.
#include "svbrdf/directions.hpp"
#include "svbrdf/fit.hpp"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace svbrdf {
namespace {

std::vector<BrdfSample> synthesize(const BrdfParams& p, int n, std::uint64_t seed, double relative_noise = 0.0,
                                   double absolute_noise = 0.0) {
  std::vector<DirectionPair> pairs = uniform_direction_pairs(n, 2 * n, n, 2 * n, seed);
  std::mt19937_64 engine(seed + 1);
  std::normal_distribution<double> gauss;
  std::vector<BrdfSample> out;
  out.reserve(pairs.size());
  for (const DirectionPair& d : pairs) {
    Rgb y = radiance(p, d.light, d.view);
    for (int c = 0; c < 3; ++c) y[c] = y[c] * (1 + relative_noise * gauss(engine)) + absolute_noise * gauss(engine);
    out.push_back({d.light, d.view, y, 1.0});
  }
  return out;
}

// Identifiable random parameters: a visible lobe (rho_s >= 0.1), a clearly anisotropic one
// (ratio >= 1.6) so the tangent angle is defined, a normal tilted by up to about 25 degrees.
BrdfParams random_truth(Random& r) {
  BrdfParams p;
  for (int c = 0; c < 3; ++c) {
    p.specular[c] = 0.1 + 0.3 * r.uniform();
    p.diffuse[c] = 0.05 + 0.5 * r.uniform();
  }
  double a = 0.04 + 0.2 * r.uniform();
  double ratio = 1.6 + 2.0 * r.uniform();
  p.alpha_t = a;
  p.alpha_b = std::min(a * ratio, 0.6);
  if (r.uniform() < 0.5) std::swap(p.alpha_t, p.alpha_b);
  p.tangent_angle = (r.uniform() - 0.5) * kPi / 2 * 0.95;
  double tilt = 0.45 * r.uniform(), az = 2 * kPi * r.uniform();
  p.normal = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
  return canonical(p);
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// "Within 5 % per parameter": albedos and roughnesses relative; the normal's direction and the
// tangent angle (which have no natural scale) within 0.05 rad.
void expect_recovered(const BrdfParams& truth, const BrdfParams& fit, double tolerance, const std::string& what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.diffuse[c], truth.diffuse[c], tolerance * truth.diffuse[c]) << what << " rho_d " << c;
    EXPECT_NEAR(fit.specular[c], truth.specular[c], tolerance * truth.specular[c]) << what << " rho_s " << c;
  }
  EXPECT_NEAR(fit.alpha_t, truth.alpha_t, tolerance * truth.alpha_t) << what << " alpha_t";
  EXPECT_NEAR(fit.alpha_b, truth.alpha_b, tolerance * truth.alpha_b) << what << " alpha_b";
  EXPECT_LE(angle_between(fit.normal, truth.normal), tolerance) << what << " normal";
  EXPECT_NEAR(fit.tangent_angle, truth.tangent_angle, tolerance) << what << " tangent angle";
}

double worst_relative(const BrdfParams& truth, const BrdfParams& fit) {
  double w = 0;
  for (int c = 0; c < 3; ++c) {
    w = std::max(w, std::abs(fit.diffuse[c] / truth.diffuse[c] - 1));
    w = std::max(w, std::abs(fit.specular[c] / truth.specular[c] - 1));
  }
  w = std::max(w, std::abs(fit.alpha_t / truth.alpha_t - 1));
  w = std::max(w, std::abs(fit.alpha_b / truth.alpha_b - 1));
  w = std::max(w, angle_between(fit.normal, truth.normal));
  w = std::max(w, std::abs(fit.tangent_angle - truth.tangent_angle));
  return w;
}

TEST(WardFit, RecoversRandomParametersWithoutNoise) {
  Random r(2024);
  double worst = 0, worst_error = 0;
  for (int i = 0; i < 8; ++i) {
    BrdfParams truth = random_truth(r);
    std::vector<BrdfSample> samples = synthesize(truth, 6, 100 + i);  // 72 lights x 72 views
    FitResult fit = fit_texel(samples);
    expect_recovered(truth, fit.params, 0.05, "set " + std::to_string(i));
    EXPECT_LT(fit.fit_error, 1e-6) << "set " << i;
    worst = std::max(worst, worst_relative(truth, fit.params));
    worst_error = std::max(worst_error, fit.fit_error);
  }
  std::printf("noise-free: worst parameter deviation %.3g, worst fit error %.3g\n", worst, worst_error);
}

TEST(WardFit, RecoversRandomParametersWithNoise) {
  // 2 % multiplicative and 0.002 additive Gaussian noise on every sample and channel.
  Random r(77);
  double worst = 0;
  for (int i = 0; i < 8; ++i) {
    BrdfParams truth = random_truth(r);
    std::vector<BrdfSample> samples = synthesize(truth, 6, 300 + i, 0.02, 0.002);
    FitResult fit = fit_texel(samples);
    expect_recovered(truth, fit.params, 0.05, "set " + std::to_string(i));
    // The noise alone has a relative RMS of about 2 %: the fit explains everything else.
    double noise_floor = relative_rms(truth, samples);
    EXPECT_LE(fit.fit_error, noise_floor * 1.0001) << "set " << i;
    EXPECT_GT(fit.fit_error, 0.5 * noise_floor) << "set " << i;
    worst = std::max(worst, worst_relative(truth, fit.params));
  }
  std::printf("noisy: worst parameter deviation %.3g\n", worst);
}

TEST(WardFit, RecoversAnIsotropicLobe) {
  BrdfParams truth;
  truth.diffuse = Rgb(0.3, 0.2, 0.1);
  truth.specular = Rgb(0.2, 0.25, 0.3);
  truth.alpha_t = truth.alpha_b = 0.15;
  truth.normal = Vec3(0.1, 0.05, 1.0).normalized();
  FitResult fit = fit_texel(synthesize(truth, 6, 5));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.params.diffuse[c], truth.diffuse[c], 0.05 * truth.diffuse[c]);
    EXPECT_NEAR(fit.params.specular[c], truth.specular[c], 0.05 * truth.specular[c]);
  }
  EXPECT_NEAR(fit.params.alpha_t, 0.15, 0.05 * 0.15);
  EXPECT_NEAR(fit.params.alpha_b, 0.15, 0.05 * 0.15);
  EXPECT_LT(angle_between(fit.params.normal, truth.normal), 0.05);
  EXPECT_LT(fit.fit_error, 1e-6);
}

TEST(WardFit, DiffuseOnlyDataGivesNoLobe) {
  BrdfParams truth;
  truth.diffuse = Rgb(0.6, 0.4, 0.2);
  truth.normal = Vec3(-0.2, 0.1, 1.0).normalized();
  FitResult fit = fit_texel(synthesize(truth, 5, 9));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.params.diffuse[c], truth.diffuse[c], 0.01 * truth.diffuse[c]);
    EXPECT_LT(fit.params.specular[c], 1e-4);
  }
  EXPECT_LT(angle_between(fit.params.normal, truth.normal), 0.01);
  EXPECT_LT(fit.fit_error, 1e-4);
}

TEST(WardFit, BlackTexelFitsToZero) {
  std::vector<BrdfSample> samples = synthesize(BrdfParams{}, 3, 1);
  FitResult fit = fit_texel(samples);
  EXPECT_EQ(fit.params.diffuse.maxCoeff(), 0.0);
  EXPECT_EQ(fit.params.specular.maxCoeff(), 0.0);
  EXPECT_EQ(fit.fit_error, 0.0);
}

TEST(WardFit, ConstraintsHoldOnDataOutsideTheModel) {
  // Brighter than any energy-conserving texel can be, a lobe sharper than the roughness range,
  // and a view- and light-independent glow: the fit stays inside its box in all three cases.
  BrdfParams sharp;
  sharp.diffuse = Rgb::Constant(0.3);
  sharp.specular = Rgb::Constant(0.5);
  sharp.alpha_t = sharp.alpha_b = 0.004;
  std::vector<std::vector<BrdfSample>> cases;
  cases.push_back(synthesize(sharp, 6, 3));
  std::vector<BrdfSample> bright = synthesize(BrdfParams{}, 5, 4), glow = bright;
  for (BrdfSample& b : bright) b.radiance = Rgb(1.6, 1.2, 0.9) * std::max(0.0, b.light.z());
  for (BrdfSample& g : glow) g.radiance = Rgb::Constant(0.7);
  cases.push_back(bright);
  cases.push_back(glow);
  for (size_t i = 0; i < cases.size(); ++i) {
    FitResult fit = fit_texel(cases[i]);
    const BrdfParams& p = fit.params;
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(p.diffuse[c], 0.0) << i;
      EXPECT_GE(p.specular[c], 0.0) << i;
      EXPECT_LE(p.diffuse[c] + p.specular[c], 1.0 + 1e-12) << i;
    }
    EXPECT_GE(std::min(p.alpha_t, p.alpha_b), kMinRoughness * (1 - 1e-12)) << i;
    EXPECT_LE(std::max(p.alpha_t, p.alpha_b), kMaxRoughness * (1 + 1e-12)) << i;
    EXPECT_GT(p.normal.z(), std::cos(std::atan(2.0 * std::sqrt(2.0))) - 1e-9) << i;
    EXPECT_NEAR(fit.fit_error, relative_rms(p, cases[i]), 1e-12) << i;
    EXPECT_TRUE(std::isfinite(fit.fit_error)) << i;
  }
  // The too-bright Lambertian ends on the energy bound, all of it diffuse.
  FitResult fit = fit_texel(cases[1]);
  EXPECT_NEAR(fit.params.diffuse[0] + fit.params.specular[0], 1.0, 1e-9);
}

TEST(WardFit, ZeroWeightSamplesAreIgnored) {
  Random r(31);
  BrdfParams truth = random_truth(r);
  std::vector<BrdfSample> samples = synthesize(truth, 5, 8);
  FitResult clean = fit_texel(samples);
  std::vector<BrdfSample> polluted = samples;
  for (int i = 0; i < 500; ++i) {
    BrdfSample junk = samples[static_cast<size_t>(i) * 7 % samples.size()];
    junk.radiance = Rgb(5.0, 0.0, 3.0);
    junk.weight = 0.0;
    polluted.push_back(junk);
  }
  FitResult fit = fit_texel(polluted);
  expect_recovered(clean.params, fit.params, 1e-6, "polluted");
}

// The RenderMan lobe model (renderman_lobe.hpp): random parameters come back from noise-free and
// from noisy samples of the model itself; the roughness range covers exponents 2 to 50.
BrdfParams random_renderman(Random& r) {
  BrdfParams p;
  p.lobe = LobeModel::RenderMan;
  for (int c = 0; c < 3; ++c) {
    p.specular[c] = 0.1 + 0.6 * r.uniform();
    p.diffuse[c] = 0.05 + 0.6 * r.uniform();
  }
  p.alpha_t = p.alpha_b = std::exp(std::log(0.02) + (std::log(0.5) - std::log(0.02)) * r.uniform());
  const double tilt = 0.45 * r.uniform(), az = 2 * kPi * r.uniform();
  p.normal = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
  return canonical(p);
}

TEST(RenderManFit, RecoversRandomParameters) {
  Random r(77);
  FitOptions options;
  options.lobe = LobeModel::RenderMan;
  double worst = 0, worst_noisy = 0;
  for (int i = 0; i < 8; ++i) {
    const BrdfParams truth = random_renderman(r);
    const FitResult fit = fit_texel(synthesize(truth, 6, 300 + i), options);
    EXPECT_EQ(fit.params.lobe, LobeModel::RenderMan);
    expect_recovered(truth, fit.params, 0.01, "set " + std::to_string(i));
    EXPECT_LT(fit.fit_error, 1e-6) << "set " << i;
    worst = std::max(worst, worst_relative(truth, fit.params));
    const FitResult noisy = fit_texel(synthesize(truth, 6, 400 + i, 0.02, 0.002), options);
    expect_recovered(truth, noisy.params, 0.05, "noisy set " + std::to_string(i));
    worst_noisy = std::max(worst_noisy, worst_relative(truth, noisy.params));
  }
  std::printf("RenderMan lobe: worst parameter deviation %.3g noise-free, %.3g with 2 %% noise\n", worst, worst_noisy);
}

// A warm start at the answer ends the fit after one run; a cold start scores its candidates.
TEST(RenderManFit, AWarmStartAtTheAnswerRunsOnce) {
  Random r(5);
  const BrdfParams truth = random_renderman(r);
  const std::vector<BrdfSample> samples = synthesize(truth, 5, 9);
  FitOptions options;
  options.lobe = LobeModel::RenderMan;
  const FitResult cold = fit_texel(samples, options);
  EXPECT_GT(cold.candidates, 0);
  options.warm_start = &cold.params;
  const FitResult warm = fit_texel(samples, options);
  EXPECT_EQ(warm.lm_runs, 1);
  EXPECT_EQ(warm.candidates, 0);
  EXPECT_LT(warm.fit_error, 1e-6);
}

TEST(WardFit, RejectsBadInput) {
  EXPECT_THROW(fit_texel({}), std::invalid_argument);
  std::vector<BrdfSample> samples = synthesize(BrdfParams{}, 2, 1);
  samples[3].radiance[1] = std::nan("");
  EXPECT_THROW(fit_texel(samples), std::invalid_argument);
  samples = synthesize(BrdfParams{}, 2, 1);
  samples[2].weight = -1.0;
  EXPECT_THROW(fit_texel(samples), std::invalid_argument);
}

TEST(WardFit, BestAlbedosSolveTheConstrainedLinearProblem) {
  // Against a brute-force search over the triangle on a 0.002 grid, for data inside and outside
  // the feasible set.
  Random r(12);
  for (int trial = 0; trial < 6; ++trial) {
    BrdfParams truth = random_truth(r);
    std::vector<BrdfSample> samples = synthesize(truth, 3, 40 + trial);
    double scale = trial < 3 ? 1.0 : 2.5;  // the last three are too bright for the constraint
    for (BrdfSample& s : samples) s.radiance *= scale;
    BrdfParams lobe = truth;
    lobe.alpha_t *= 1.3;  // a lobe that is not quite right, so the optimum is not exact
    BrdfParams best = best_albedos(lobe, samples);
    // The basis responses of the lobe, from the model itself: Ci = a * D + b * S per channel.
    BrdfParams unit_d = lobe, unit_s = lobe;
    unit_d.diffuse = Rgb::Ones();
    unit_d.specular = Rgb::Zero();
    unit_s.diffuse = Rgb::Zero();
    unit_s.specular = Rgb::Ones();
    std::vector<double> d, sp;
    for (const BrdfSample& x : samples) {
      d.push_back(radiance(unit_d, x.light, x.view)[0]);
      sp.push_back(radiance(unit_s, x.light, x.view)[0]);
    }
    for (int c = 0; c < 3; ++c) {
      double dd = 0, ds = 0, ss = 0, dy = 0, sy = 0;
      for (size_t k = 0; k < samples.size(); ++k) {
        double y = samples[k].radiance[c];
        dd += d[k] * d[k], ds += d[k] * sp[k], ss += sp[k] * sp[k], dy += d[k] * y, sy += sp[k] * y;
      }
      auto cost = [&](double a, double b) {  // without the constant sum y^2
        return a * a * dd + 2 * a * b * ds + b * b * ss - 2 * a * dy - 2 * b * sy;
      };
      double best_grid = INFINITY;
      for (int i = 0; i <= 500; ++i)
        for (int j = 0; i + j <= 500; ++j) best_grid = std::min(best_grid, cost(i / 500.0, j / 500.0));
      double ours = cost(best.diffuse[c], best.specular[c]);
      EXPECT_LE(ours, best_grid + 1e-12 * std::abs(best_grid)) << trial << " " << c;
      EXPECT_GE(best.diffuse[c], 0.0);
      EXPECT_GE(best.specular[c], 0.0);
      EXPECT_LE(best.diffuse[c] + best.specular[c], 1.0 + 1e-12);
    }
  }
}

// A target outside the model: RenderMan-style plastic written out here (Kd cos + Ks (n.h)^(1/r),
// SHADERS.md's specular() has no cosine, so its highlight does not fade with the light's
// elevation as any reciprocal, energy-bounded lobe must): the fit cannot be exact. The error is
// reported (it equals relative_rms of the returned parameters), beats every Lambertian fit, and
// is no worse than the best isotropic lobe on a roughness grid with optimal albedos.
TEST(WardFit, ReportsTheErrorOfAnInexactFit) {
  std::vector<BrdfSample> samples = synthesize(BrdfParams{}, 6, 21);
  for (BrdfSample& s : samples) {
    double cos_i = std::max(0.0, s.light.z());
    Vec3 h = (s.light + s.view).normalized();
    double spec = cos_i > 0 ? std::pow(std::max(0.0, h.z()), 1.0 / 0.1) : 0.0;
    s.radiance = Rgb(0.5, 0.3, 0.2) * cos_i + Rgb::Constant(0.5 * spec);
  }
  FitResult fit = fit_texel(samples);
  EXPECT_NEAR(fit.fit_error, relative_rms(fit.params, samples), 1e-12);
  EXPECT_GT(fit.fit_error, 1e-2);  // not exact: the error is real
  // Best Lambertian: rho_d per channel by linear least squares, rho_s = 0.
  BrdfParams lambert;
  for (int c = 0; c < 3; ++c) {
    double dy = 0, dd = 0;
    for (const BrdfSample& s : samples) {
      double d = std::max(0.0, s.light.z());
      dy += d * s.radiance[c], dd += d * d;
    }
    lambert.diffuse[c] = std::min(1.0, dy / dd);
  }
  double lambert_error = relative_rms(lambert, samples);
  EXPECT_LT(fit.fit_error, 0.8 * lambert_error);
  double grid_error = INFINITY;
  for (double a = 0.05; a <= 1.0; a += 0.05) {
    BrdfParams q;
    q.alpha_t = q.alpha_b = a;
    grid_error = std::min(grid_error, relative_rms(best_albedos(q, samples), samples));
  }
  EXPECT_LE(fit.fit_error, grid_error * (1 + 1e-9));
  std::printf("plastic-like target: fit error %.4f (best Lambertian %.4f, best grid lobe %.4f)\n", fit.fit_error,
              lambert_error, grid_error);
}

}  // namespace
}  // namespace svbrdf
