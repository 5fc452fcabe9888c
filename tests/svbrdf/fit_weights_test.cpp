// The fit's weighting (fit_weights.hpp) and what the map's fit error means (map_fit.hpp,
// maps.hpp): the cut drops samples beyond the angle, relative residuals divide the weights by
// (radiance + floor)^2, and whatever the fit emphasised, fit_error.exr holds the relative RMS over
// all acquired samples (view-cosine weighted), not over the fit's weighted set.
#include "svbrdf/acquisition.hpp"
#include "svbrdf/fit_weights.hpp"
#include "svbrdf/map_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

using namespace svbrdf;

// A RenderMan-like texel: Kd (n.l) + Ks (n.h)^10 with no light cosine on the highlight, which no
// Ward lobe matches exactly (so the fit error is real and depends on the weighting).
class RenderManLikeTexel final : public TexelProbe {
 public:
  Rgb point(const Eigen::Vector2d&, const Vec3& l, const Vec3& v) const override {
    const double nl = std::max(0.0, l.z());
    const Vec3 h = (l + v).normalized();
    return Rgb(0.5, 0.4, 0.3) * nl + Rgb::Constant(0.4 * std::pow(std::max(0.0, h.z()), 10.0));
  }
  Rgb ambient_response() const override { return Rgb::Zero(); }
  double opacity() const override { return 1.0; }
};

BrdfSample sample(double light_z, double view_z, double radiance) {
  BrdfSample s;
  s.light = Vec3(std::sqrt(1 - light_z * light_z), 0, light_z);
  s.view = Vec3(0, std::sqrt(1 - view_z * view_z), view_z);
  s.radiance = Rgb::Constant(radiance);
  s.weight = 2.0;
  return s;
}

TEST(FitWeighting, CutDropsGrazingLightOrViewAndRelativeDividesByRadiance) {
  std::vector<BrdfSample> s{sample(0.9, 0.8, 0.5), sample(0.4, 0.8, 0.5), sample(0.9, 0.4, 0.5), sample(0.7, 0.6, 0.1)};
  FitWeighting w;
  w.view_cosine = true;
  w.max_angle_deg = 60.0;  // keeps z >= 0.5
  w.relative_floor = 0.05;
  apply_fit_weighting(s, w);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].weight, 2.0 * 0.8 / (0.55 * 0.55), 1e-12);
  EXPECT_NEAR(s[1].weight, 2.0 * 0.6 / (0.15 * 0.15), 1e-12);
  EXPECT_EQ(to_string(w), "view-cosine weights, cut at 60 deg, relative (floor 0.05)");
  const FitWeighting e = error_weighting(w);
  EXPECT_TRUE(e.view_cosine);
  EXPECT_EQ(e.max_angle_deg, 90.0);
  EXPECT_EQ(e.relative_floor, 0.0);
}

TEST(MapFit, FitErrorMapIsOverAllAcquiredSamplesWhateverTheFitWeighting) {
  UniformAcquisitionOptions uo;
  uo.light_z = uo.view_z = 3;
  uo.light_phi = uo.view_phi = 6;
  uo.jitter_in_texel = false;
  const UniformAcquisition acquisition(uo);
  const TexelFactory texels = [](int, int) { return std::make_unique<RenderManLikeTexel>(); };
  MapFitOptions mo;
  mo.threads = 1;
  mo.weighting.max_angle_deg = 60.0;
  mo.weighting.relative_floor = 0.05;
  MapFitStats stats;
  const SvbrdfMaps maps = fit_map(2, 1, {1, 1}, texels, acquisition, mo, stats);
  ASSERT_EQ(stats.texels_fitted, 2);

  AcquisitionCounters c;
  const std::vector<BrdfSample> acquired = acquisition.acquire(RenderManLikeTexel(), c);
  std::vector<BrdfSample> all = acquired, fitted = acquired;
  apply_fit_weighting(all, error_weighting(mo.weighting));
  apply_fit_weighting(fitted, mo.weighting);
  ASSERT_LT(fitted.size(), all.size());
  const double over_all = relative_rms(maps.params[0], all);
  const double over_fitted = relative_rms(maps.params[0], fitted);
  EXPECT_NEAR(maps.fit_error[0], over_all, 1e-6 * over_all);
  // The two meanings differ here by far more than the comparison's precision, so the check above
  // would notice the map holding the fit's own weighted error.
  EXPECT_GT(std::abs(over_all - over_fitted), 0.1 * over_all) << over_all << " vs " << over_fitted;
}

}  // namespace
