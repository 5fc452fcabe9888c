// Direction sampling, the uniform acquisition through a shader interface, and its counters.
#include "svbrdf/acquisition.hpp"
#include "svbrdf/fit.hpp"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>

namespace svbrdf {
namespace {

TEST(Directions, OneUnitDirectionPerStratum) {
  Random r(3);
  const int nz = 7, nphi = 13;
  std::vector<Vec3> d = stratified_hemisphere(nz, nphi, r);
  ASSERT_EQ(d.size(), static_cast<size_t>(nz * nphi));
  std::vector<int> hits(nz * nphi, 0);
  for (const Vec3& v : d) {
    ASSERT_NEAR(v.norm(), 1.0, 1e-12);
    ASSERT_GE(v.z(), 0.0);
    double phi = std::atan2(v.y(), v.x());
    if (phi < 0) phi += 2 * kPi;
    int i = std::min(nz - 1, static_cast<int>(v.z() * nz));
    int j = std::min(nphi - 1, static_cast<int>(phi / (2 * kPi) * nphi));
    ++hits[i * nphi + j];
  }
  for (int h : hits) EXPECT_EQ(h, 1);
}

TEST(Directions, ReproducibleForASeed) {
  Random a(99), b(99), c(100);
  std::vector<Vec3> x = stratified_hemisphere(4, 8, a), y = stratified_hemisphere(4, 8, b),
                    z = stratified_hemisphere(4, 8, c);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i], y[i]);
  EXPECT_NE(x[0], z[0]);
  // Cell centres without jitter.
  Random unused(1);
  std::vector<Vec3> centres = stratified_hemisphere(2, 4, unused, false);
  EXPECT_NEAR(centres[0].z(), 0.25, 1e-15);
  EXPECT_NEAR(std::atan2(centres[0].y(), centres[0].x()), 2 * kPi / 8, 1e-12);
}

TEST(Directions, UniformInSolidAngle) {
  // Stratified estimates of hemisphere integrals: int cos = pi, int cos^2 = 2 pi / 3,
  // int x^2 = 2 pi / 3. With one jittered sample per cell of height 1/32 in z the estimate of
  // int cos has a standard deviation of 2 pi sqrt(2048 (1/32)^2 / 12) / 2048 = 1.3e-3: tolerance
  // 5e-3 (a cosine-weighted set instead would give 4 pi / 3 for the first, far outside).
  Random r(17);
  std::vector<Vec3> d = stratified_hemisphere(32, 64, r);
  double c1 = 0, c2 = 0, x2 = 0;
  for (const Vec3& v : d) c1 += v.z(), c2 += v.z() * v.z(), x2 += v.x() * v.x();
  double w = 2 * kPi / static_cast<double>(d.size());
  EXPECT_NEAR(c1 * w, kPi, 5e-3);
  EXPECT_NEAR(c2 * w, 2 * kPi / 3, 5e-3);
  EXPECT_NEAR(x2 * w, 2 * kPi / 3, 5e-3);
}

TEST(Directions, PairsAreTheProductOfTwoSets) {
  std::vector<DirectionPair> p = uniform_direction_pairs(2, 3, 4, 5, 7);
  ASSERT_EQ(p.size(), static_cast<size_t>(6 * 20));
  for (int l = 0; l < 6; ++l)
    for (int v = 0; v < 20; ++v) {
      EXPECT_EQ(p[l * 20 + v].light, p[l * 20].light);
      EXPECT_EQ(p[l * 20 + v].view, p[v].view);
    }
  EXPECT_THROW(uniform_direction_pairs(0, 3, 4, 5, 7), std::invalid_argument);
}

// A shader that is a Ward texel (directions in the frame of the point sampled), with a known
// variation across the texel (rho_d grows with the s offset).
class WardShader : public TexelShader {
 public:
  explicit WardShader(const BrdfParams& p) : p_(p) {}
  Rgb point(const Eigen::Vector2d& offset, const Vec3& l, const Vec3& v) const override {
    ++calls;
    BrdfParams q = p_;
    q.diffuse *= 0.9 + 0.2 * offset.x();  // mean over the texel: p_.diffuse
    return radiance(q, l, v);
  }
  mutable int calls = 0;

 private:
  BrdfParams p_;
};

TEST(UniformAcquisition, SamplesTheTexelAndRecoversIt) {
  BrdfParams truth;
  truth.diffuse = Rgb(0.4, 0.3, 0.2);
  truth.specular = Rgb(0.3, 0.3, 0.35);
  truth.alpha_t = 0.08;
  truth.alpha_b = 0.25;
  truth.tangent_angle = 0.2;
  truth.normal = Vec3(0.1, -0.15, 1.0).normalized();
  WardShader shader(truth);
  UniformAcquisitionOptions options;
  options.jitter_in_texel = false;  // at the centre the shader is exactly `truth`
  UniformAcquisition uniform(options);
  AcquisitionCounters counters;
  std::vector<BrdfSample> samples = uniform.acquire(shader, counters);
  ASSERT_EQ(samples.size(), uniform.samples_per_texel());
  EXPECT_EQ(samples.size(), static_cast<size_t>(72 * 72));
  EXPECT_EQ(counters.samples, samples.size());
  EXPECT_EQ(counters.point_evaluations, samples.size());
  EXPECT_EQ(shader.calls, static_cast<int>(samples.size()));
  EXPECT_GE(counters.seconds, 0.0);
  for (size_t k = 0; k < samples.size(); k += 97) {
    Rgb local = radiance(truth, samples[k].light, samples[k].view);
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(samples[k].radiance[c], local[c], 1e-12 * (1 + local[c]));
  }
  FitResult fit = fit_texel(samples);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.params.diffuse[c], truth.diffuse[c], 1e-6);
    EXPECT_NEAR(fit.params.specular[c], truth.specular[c], 1e-6);
  }
  EXPECT_NEAR(fit.params.alpha_t, truth.alpha_t, 1e-6);
  EXPECT_NEAR(fit.params.tangent_angle, truth.tangent_angle, 1e-6);

  // Jittered inside the texel (8 x 8 points, each sample their mean), the fit sees the texel's
  // mean diffuse albedo.
  UniformAcquisitionOptions jopts;
  jopts.texel_grid = 8;
  UniformAcquisition jittered(jopts);
  std::vector<BrdfSample> js = jittered.acquire(shader, counters);
  FitResult jfit = fit_texel(js);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(jfit.params.diffuse[c], truth.diffuse[c], 0.01 * truth.diffuse[c]);
  EXPECT_EQ(counters.samples, 2 * samples.size());
  EXPECT_EQ(counters.point_evaluations, samples.size() + 64 * js.size());
  EXPECT_EQ(jittered.setting(), "6x12 lights x 6x12 views");
}

// A texel whose response depends only on where in the texel it is sampled.
class PositionShader : public TexelShader {
 public:
  Rgb point(const Eigen::Vector2d& offset, const Vec3&, const Vec3&) const override {
    return Rgb(offset.x(), offset.y(), 0.0);
  }
};

// Every direction pair sees the same texel points: the texel's variation must not turn into noise
// between directions (which a lobe would fit: a diffuse texel then got a spurious highlight).
TEST(UniformAcquisition, SameTexelPointsForEveryDirection) {
  for (int grid : {1, 2, 3}) {
    UniformAcquisitionOptions o;
    o.light_z = o.view_z = 2;
    o.light_phi = o.view_phi = 4;
    o.texel_grid = grid;
    AcquisitionCounters counters;
    const std::vector<BrdfSample> s = UniformAcquisition(o).acquire(PositionShader(), counters);
    ASSERT_EQ(s.size(), 64u);
    EXPECT_EQ(counters.point_evaluations, 64u * grid * grid);
    for (const BrdfSample& x : s)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(x.radiance[c], s.front().radiance[c]) << "grid " << grid;
    // One point in each cell of the grid: the mean lies within half a cell of the texel's centre.
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(s.front().radiance[c], 0.5, 0.5 / grid) << "grid " << grid;
  }
  UniformAcquisitionOptions centre;
  centre.light_z = centre.view_z = 1;
  centre.light_phi = centre.view_phi = 2;
  centre.jitter_in_texel = false;
  centre.texel_grid = 4;  // ignored without jitter: the centre only
  AcquisitionCounters counters;
  const std::vector<BrdfSample> s = UniformAcquisition(centre).acquire(PositionShader(), counters);
  EXPECT_EQ(counters.point_evaluations, s.size());
  EXPECT_EQ(s.front().radiance[0], 0.5);
  // Independent points (validation sets): the samples differ.
  UniformAcquisitionOptions independent;
  independent.shared_texel_points = false;
  independent.light_z = independent.view_z = 2;
  independent.light_phi = independent.view_phi = 4;
  const std::vector<BrdfSample> v = UniformAcquisition(independent).acquire(PositionShader(), counters);
  EXPECT_NE(v[0].radiance[0], v[1].radiance[0]);
}

TEST(AcquisitionCounters, Accumulate) {
  AcquisitionCounters a{10, 20, 1.5}, b{1, 2, 0.5};
  a += b;
  EXPECT_EQ(a.samples, 11u);
  EXPECT_EQ(a.point_evaluations, 22u);
  EXPECT_DOUBLE_EQ(a.seconds, 2.0);
}

}  // namespace
}  // namespace svbrdf
