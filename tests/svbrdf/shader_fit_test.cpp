// Texels fitted from point samples of the brushed shader (itself a Ward/GMD
// lobe with known parameters) recover its parameters within 5 % each; for plastic, whose
// RenderMan highlight no reciprocal lobe reproduces, the fit error stays below a stated bound.
//
// The samples come from the real shaders (bake/shaders) on real surfaces (bake/surface) through
// MaterialTexel, under one distant light of intensity 1 over a uniform stratified light x view
// set (72 x 72 directions).
#include "svbrdf/fit.hpp"
#include "svbrdf/material_texel.hpp"

#include "shaders/registry.hpp"
#include "surface/parametric_surface.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace svbrdf {
namespace {

using nlohmann::json;

surface::Rect texel_rect(int i, int j, int res) {
  return {double(i) / res, double(j) / res, double(i + 1) / res, double(j + 1) / res};
}

FitResult fit_shader_texel(const shaders::Material& m, const surface::TextureSurface& surf, const surface::Rect& texel,
                           bool jitter, std::vector<BrdfSample>* samples_out = nullptr, FitOptions fit_options = {}) {
  MaterialTexel shader(m, surf, texel);
  UniformAcquisitionOptions options;
  options.jitter_in_texel = jitter;
  UniformAcquisition uniform(options);
  AcquisitionCounters counters;
  std::vector<BrdfSample> samples = uniform.acquire(shader, counters);
  FitResult fit = fit_texel(samples, fit_options);
  if (samples_out) *samples_out = std::move(samples);
  return fit;
}

// What brushed's formula (bake/shaders/brushed.hpp) means in our model: brushed's Ci per light
// is Cl cos_l (Kd Cs / pi + Ks specularcolor ward) (times Os); ours is cos (rho_d + pi rho_s
// ward). So rho_d = Os Kd Cs / pi, rho_s = Os Ks specularcolor / pi, a_t = alpha_along (the
// tangent follows s, psi = 0), a_b = alpha_across, n = the surface normal.
struct BrushedTruth {
  double Ka = 0.05, Kd = 0.1, Ks = 0.8, along = 0.08, across = 0.3, Os = 1.0;
  Rgb Cs = Rgb::Ones(), specularcolor = Rgb(0.95, 0.93, 0.88);
  json params() const {
    return {{"Ka", Ka},
            {"Kd", Kd},
            {"Ks", Ks},
            {"alpha_along", along},
            {"alpha_across", across},
            {"specularcolor", {specularcolor[0], specularcolor[1], specularcolor[2]}},
            {"Cs", {Cs[0], Cs[1], Cs[2]}},
            {"Os", Os}};
  }
  BrdfParams expected() const {
    BrdfParams p;
    p.diffuse = Os * Kd * Cs / kPi;
    p.specular = Os * Ks * specularcolor / kPi;
    p.alpha_t = along;
    p.alpha_b = across;
    return canonical(p);
  }
};

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// Within 5 %: albedos and roughnesses relative, the normal and the tangent angle within 0.05 rad.
void expect_within_5_percent(const BrdfParams& want, const BrdfParams& got, const std::string& what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got.diffuse[c], want.diffuse[c], 0.05 * want.diffuse[c]) << what << " rho_d " << c;
    EXPECT_NEAR(got.specular[c], want.specular[c], 0.05 * want.specular[c]) << what << " rho_s " << c;
  }
  EXPECT_NEAR(got.alpha_t, want.alpha_t, 0.05 * want.alpha_t) << what << " alpha_t";
  EXPECT_NEAR(got.alpha_b, want.alpha_b, 0.05 * want.alpha_b) << what << " alpha_b";
  EXPECT_LT(angle_between(got.normal, want.normal), 0.05) << what << " normal";
  EXPECT_NEAR(got.tangent_angle, want.tangent_angle, 0.05) << what << " tangent angle";
}

double worst_deviation(const BrdfParams& want, const BrdfParams& got) {
  double w = 0;
  for (int c = 0; c < 3; ++c)
    w = std::max({w, std::abs(got.diffuse[c] / want.diffuse[c] - 1), std::abs(got.specular[c] / want.specular[c] - 1)});
  return std::max({w, std::abs(got.alpha_t / want.alpha_t - 1), std::abs(got.alpha_b / want.alpha_b - 1),
                   angle_between(got.normal, want.normal), std::abs(got.tangent_angle - want.tangent_angle)});
}

TEST(ShaderFit, BrushedDefaultsOnAPlane) {
  auto plane = surface::make_plane_surface();
  BrushedTruth truth;
  shaders::Material m = shaders::make_material("brushed", truth.params());
  double worst = 0;
  for (auto [i, j] : {std::pair{32, 32}, std::pair{3, 60}, std::pair{50, 10}}) {
    // Jittered inside the texel: brushed does not vary over a plane, so the texel is one BRDF.
    FitResult fit = fit_shader_texel(m, *plane, texel_rect(i, j, 64), true);
    std::string what = "plane texel " + std::to_string(i) + "," + std::to_string(j);
    expect_within_5_percent(truth.expected(), fit.params, what);
    EXPECT_LT(fit.fit_error, 1e-6) << what;
    worst = std::max(worst, worst_deviation(truth.expected(), fit.params));
  }
  std::printf("brushed defaults on a plane: worst parameter deviation %.3g\n", worst);
}

TEST(ShaderFit, BrushedParameterSetsOnASphere) {
  // Curved: the reference frame differs per texel in world space. Point samples at the texel
  // centre (the sphere's normal turns by about 0.1 rad across a texel of a 64^2 map).
  auto sphere = surface::make_sphere_surface(1.0);
  std::vector<BrushedTruth> sets(3);
  sets[1].Kd = 0.3, sets[1].Ks = 0.5, sets[1].along = 0.05, sets[1].across = 0.2;
  sets[1].specularcolor = Rgb(0.9, 0.6, 0.3), sets[1].Cs = Rgb(0.8, 0.7, 0.6);
  sets[2].Kd = 0.6, sets[2].Ks = 1.2, sets[2].along = 0.25, sets[2].across = 0.06, sets[2].Os = 0.7;
  double worst = 0, worst_error = 0;
  for (size_t k = 0; k < sets.size(); ++k) {
    shaders::Material m = shaders::make_material("brushed", sets[k].params());
    for (auto [i, j] : {std::pair{16, 32}, std::pair{40, 20}}) {
      FitResult fit = fit_shader_texel(m, *sphere, texel_rect(i, j, 64), false);
      std::string what = "set " + std::to_string(k) + " texel " + std::to_string(i) + "," + std::to_string(j);
      expect_within_5_percent(sets[k].expected(), fit.params, what);
      EXPECT_LT(fit.fit_error, 1e-6) << what;
      worst = std::max(worst, worst_deviation(sets[k].expected(), fit.params));
      worst_error = std::max(worst_error, fit.fit_error);
    }
  }
  std::printf("brushed on a sphere: worst parameter deviation %.3g, worst fit error %.3g\n", worst, worst_error);
}

// Plastic at its defaults (Kd 0.5, Ks 0.5, roughness 0.1: a (n.h)^10 highlight without the light's
// cosine, which no reciprocal, energy-bounded lobe reproduces). Stated bound: fit error (relative
// RMS over the 72 x 72 uniform samples) at most 0.25, and at most 0.8 times the error of the best
// Lambertian fit of the same samples. Measured when the bound was set: 0.2005 against 0.2964 for
// the Lambertian (ratio 0.68), so a fit that lost the lobe fails the second. With Ks = 0 plastic
// is Lambertian and must fit exactly.
TEST(ShaderFit, PlasticStaysBelowTheStatedBound) {
  auto plane = surface::make_plane_surface();
  shaders::Material plastic = shaders::make_material("plastic");
  std::vector<BrdfSample> samples;
  FitResult fit = fit_shader_texel(plastic, *plane, texel_rect(20, 30, 64), true, &samples);
  BrdfParams lambert;
  for (int c = 0; c < 3; ++c) {
    double dy = 0, dd = 0;
    for (const BrdfSample& x : samples) {
      double d = std::max(0.0, x.light.z());
      dy += d * x.radiance[c], dd += d * d;
    }
    lambert.diffuse[c] = std::min(1.0, dy / dd);
  }
  double lambert_error = relative_rms(lambert, samples);
  EXPECT_LE(fit.fit_error, 0.25);
  EXPECT_LE(fit.fit_error, 0.8 * lambert_error);
  EXPECT_GT(fit.fit_error, 0.01);  // a real mismatch, not an exact fit
  EXPECT_GT(fit.params.specular.minCoeff(), 0.0);
  std::printf("plastic defaults: fit error %.4f, best Lambertian %.4f (rho_d %.3f, rho_s %.3f, a %.3f/%.3f)\n",
              fit.fit_error, lambert_error, fit.params.diffuse[0], fit.params.specular[0], fit.params.alpha_t,
              fit.params.alpha_b);

  shaders::Material matte_plastic = shaders::make_material("plastic", {{"Ks", 0.0}});
  FitResult exact = fit_shader_texel(matte_plastic, *plane, texel_rect(20, 30, 64), true);
  EXPECT_LT(exact.fit_error, 1e-6);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(exact.params.diffuse[c], 0.5, 0.5e-6);
}

// The RenderMan lobe model is plastic's own formula: the fit is exact (to rounding) and gives back
// the shader's parameters: rho_d = Os Cs Kd, rho_s = Os Ks specularcolor, its roughness, the
// surface normal. With a bump (bumpmap on a plane, one texel), the fitted normal is the bumped one.
TEST(ShaderFit, PlasticWithTheRenderManLobeIsExact) {
  auto plane = surface::make_plane_surface();
  FitOptions options;
  options.lobe = LobeModel::RenderMan;
  const shaders::Material plastic =
      shaders::make_material("plastic", {{"Cs", {0.9, 0.5, 0.2}}, {"Ks", 0.35}, {"roughness", 0.07}});
  const FitResult fit = fit_shader_texel(plastic, *plane, texel_rect(20, 30, 64), false, nullptr, options);
  EXPECT_LT(fit.fit_error, 1e-6);
  EXPECT_EQ(fit.params.lobe, LobeModel::RenderMan);
  const Rgb cs(0.9, 0.5, 0.2);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fit.params.diffuse[c], 0.5 * cs[c], 1e-6) << c;
    EXPECT_NEAR(fit.params.specular[c], 0.35, 1e-6) << c;
  }
  EXPECT_NEAR(fit.params.alpha_t, 0.07, 1e-6);
  EXPECT_NEAR(fit.params.normal.z(), 1.0, 1e-9);
  // The Ward model cannot be exact here (its lobe has a light cosine).
  const FitResult ward = fit_shader_texel(plastic, *plane, texel_rect(20, 30, 64), false);
  EXPECT_GT(ward.fit_error, 0.05);
  std::printf("plastic, one texel centre: fit error RenderMan %.3g, Ward %.4f\n", fit.fit_error, ward.fit_error);

  const shaders::Material bumpmap = shaders::make_material("bumpmap");
  const FitResult bumped = fit_shader_texel(bumpmap, *plane, texel_rect(3, 5, 64), false, nullptr, options);
  EXPECT_LT(bumped.fit_error, 1e-6);
  EXPECT_GT(std::acos(bumped.params.normal.z()), 0.05);  // tilted by the bump
  std::printf("bumpmap, one texel centre: fit error %.3g, normal tilt %.3f rad\n", bumped.fit_error,
              std::acos(bumped.params.normal.z()));
}

TEST(ShaderFit, AmbientResponseAndOpacity) {
  auto plane = surface::make_plane_surface();
  shaders::Material plastic = shaders::make_material("plastic", {{"Ka", 0.7}, {"Os", 0.5}, {"Cs", {1.0, 0.5, 0.25}}});
  MaterialTexel texel(plastic, *plane, texel_rect(5, 5, 16));
  Rgb a = texel.ambient_response();
  // Ci = Os Cs Ka ambient(): premultiplied like the shader's Ci.
  EXPECT_NEAR(a[0], 0.5 * 1.0 * 0.7, 1e-15);
  EXPECT_NEAR(a[1], 0.5 * 0.5 * 0.7, 1e-15);
  EXPECT_NEAR(a[2], 0.5 * 0.25 * 0.7, 1e-15);
  EXPECT_EQ(texel.opacity(), 0.5);
  // The frame: T0 along dP/ds, orthonormal.
  const TexelFrame& f = texel.frame();
  EXPECT_NEAR(f.tangent().dot(f.normal()), 0.0, 1e-12);
  EXPECT_THROW(MaterialTexel(plastic, *surface::make_sphere_surface(), surface::Rect{2, 2, 3, 3}),
               std::invalid_argument);
}

}  // namespace
}  // namespace svbrdf
