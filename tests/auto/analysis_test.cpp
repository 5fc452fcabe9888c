// Which products each shader needs (auto_analysis.hpp): witnesses for dependence, proofs by
// provenance for independence, checked against brute-force point sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <span>

#include "../bench/bake/bench_common.hpp"
#include "auto/auto_analysis.hpp"
#include "shaders/evaluate.hpp"
#include "shaders/registry.hpp"

namespace bake {
namespace {

DirectionAnalysisSettings quick() {
  DirectionAnalysisSettings s;
  s.threads = 2;
  return s;
}

// What SHADERS.md's formulas say: only checker ignores the lights; checker and matte ignore the
// view (matte's faceforward only picks the side, fixed in front of the surface).
struct Expected {
  Verdict view, light;
};
const std::map<std::string, Expected>& expected_verdicts() {
  static const std::map<std::string, Expected> e = {
      {"checker", {Verdict::Independent, Verdict::Independent}}, {"matte", {Verdict::Independent, Verdict::Dependent}},
      {"plastic", {Verdict::Dependent, Verdict::Dependent}},     {"marble", {Verdict::Dependent, Verdict::Dependent}},
      {"wood", {Verdict::Dependent, Verdict::Dependent}},        {"screen", {Verdict::Dependent, Verdict::Dependent}},
      {"eroded", {Verdict::Dependent, Verdict::Dependent}},      {"bumpmap", {Verdict::Dependent, Verdict::Dependent}},
      {"brushed", {Verdict::Dependent, Verdict::Dependent}}};
  return e;
}

// Every registered shader: the verdicts its formula gives where they are written down above (a
// shader without an entry is checked against its declared inputs, witnesses and proofs only).
TEST(AutoAnalysis, EveryShaderOnThePlaneGetsTheProductsItsFormulaNeeds) {
  for (const auto& [name, want] : expected_verdicts()) EXPECT_NE(shaders::find_shader(name), nullptr) << name;
  for (const shaders::ShaderInfo& info : shaders::all_shaders()) {
    SCOPED_TRACE(info.name);
    const BakeObject o = bench::object("plane", info.name);
    const DirectionAnalysis v = analyse_direction_dependence(o, aa::Group::View, quick());
    const DirectionAnalysis l = analyse_direction_dependence(o, aa::Group::Light, quick());
    if (const auto want = expected_verdicts().find(info.name); want != expected_verdicts().end()) {
      EXPECT_EQ(v.verdict, want->second.view) << v.reason;
      EXPECT_EQ(l.verdict, want->second.light) << l.reason;
    } else {
      std::printf("%s: no expected verdicts written; checked by its declared inputs (view %s, light %s)\n",
                  info.name.c_str(), verdict_name(v.verdict), verdict_name(l.verdict));
    }
    // A dependence is shown by a witness; an independence by a proof with area samples.
    for (const DirectionAnalysis* a : {&v, &l}) {
      if (a->verdict == Verdict::Dependent) {
        EXPECT_FALSE(a->witness.empty());
      }
      if (a->verdict == Verdict::Independent) {
        EXPECT_GT(a->area_samples, 0u);
        EXPECT_EQ(a->unproven_leaves, 0u);
      }
    }
    // The shader's declared inputs agree: no witness of a dependence the shader does not declare.
    if (!(info.inputs & shaders::kView)) {
      EXPECT_NE(v.verdict, Verdict::Dependent);
    }
    if (!(info.inputs & shaders::kLights)) {
      EXPECT_NE(l.verdict, Verdict::Dependent);
    }
  }
}

TEST(AutoAnalysis, MatteOnTheSphereIsProvedViewIndependentDespiteItsCurvature) {
  const BakeObject o = bench::object("sphere", "matte");
  const DirectionAnalysis v = analyse_direction_dependence(o, aa::Group::View, quick());
  EXPECT_EQ(v.verdict, Verdict::Independent) << v.reason;
  EXPECT_GT(v.area_samples, 1000u);  // the tiles were refined until their normals turn little
  EXPECT_EQ(v.unproven_fraction, 0.0);
  // Plastic on the same sphere is view-dependent: its highlight moves.
  const DirectionAnalysis p =
      analyse_direction_dependence(bench::object("sphere", "plastic"), aa::Group::View, quick());
  EXPECT_EQ(p.verdict, Verdict::Dependent);
}

TEST(AutoAnalysis, AShaderWithoutSpecularLobeIsProvedViewIndependentWhateverItsDeclaredInputs) {
  // plastic declares the view; with Ks = 0 its formula no longer reads it (0 * specular is
  // exactly 0 for every view), and the proof finds that.
  const BakeObject o = bench::object("plane", "plastic", {{"Ks", 0.0}});
  const DirectionAnalysis v = analyse_direction_dependence(o, aa::Group::View, quick());
  EXPECT_EQ(v.verdict, Verdict::Independent) << v.reason;
}

TEST(AutoAnalysis, TooSmallABudgetLeavesTheVerdictUndecidedNotIndependent) {
  DirectionAnalysisSettings s = quick();
  s.max_area_samples = 64;  // 64 per starting tile at least, but the sphere needs thousands of tiles
  s.initial_grid = 1;
  s.max_tile_level = 1;  // too coarse for the sphere's normal to stay within half the elevation
  const DirectionAnalysis v = analyse_direction_dependence(bench::object("sphere", "matte"), aa::Group::View, s);
  EXPECT_EQ(v.verdict, Verdict::Undecided) << v.reason;
  EXPECT_GT(v.unproven_fraction, s.max_unproven_fraction);
}

// The analysis passes unnormalised directions (w = n + a t + b b) as I and as the light's
// direction; that is sound only if every shader normalises them or reads their sign alone.
TEST(AutoAnalysis, EveryShaderIgnoresTheLengthOfTheViewAndLightDirections) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.05, 0.95), d(-1.0, 1.0), scale(0.1, 12.0);
  for (const shaders::ShaderInfo& info : shaders::all_shaders()) {
    SCOPED_TRACE(info.name);
    const BakeObject o = bench::object("teapot", info.name);
    int compared = 0;
    for (int k = 0; k < 300; ++k) {
      const double s = u(rng), t = u(rng);
      const auto piece = o.surface->piece_at(s, t);
      if (!piece) continue;
      shading::Vec3<double> v(d(rng), d(rng), d(rng)), l(d(rng), d(rng), d(rng));
      v = v / std::sqrt(shading::dot(v, v));
      l = l / std::sqrt(shading::dot(l, l));
      auto shade = [&](const shading::Vec3<double>& view, const shading::Vec3<double>& light) {
        shading::Light<double> distant;
        distant.type = shading::LightType::Distant;
        distant.direction = -light;
        std::vector<shading::Light<double>> lights{distant};
        shaders::ShadeInput<double> in{s, t, 1.0 / 256, 1.0 / 256};
        in.view = &view;
        return shaders::evaluate<double>(*o.material, *o.surface, *piece,
                                         std::span<const shading::Light<double>>(lights), o.eye, in);
      };
      const double a = scale(rng), b = scale(rng);
      const auto unit = shade(v, l), stretched = shade(v * a, l * b);
      const double ref[4] = {unit.Ci.r, unit.Ci.g, unit.Ci.b, unit.Oi};
      const double got[4] = {stretched.Ci.r, stretched.Ci.g, stretched.Ci.b, stretched.Oi};
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], ref[c], 1e-9 * (1 + std::abs(ref[c]))) << "channel " << c;
      ++compared;
    }
    EXPECT_GT(compared, 100);
  }
}

// What the proof claims, checked by brute force: at random points, all views at least the
// minimum elevation above the surface give the same value.
TEST(AutoAnalysis, ProvedIndependenceHoldsAtRandomPointSamples) {
  const DirectionAnalysisSettings s = quick();
  for (const char* surface_name : {"sphere", "teapot"}) {
    SCOPED_TRACE(surface_name);
    const BakeObject o = bench::object(surface_name, "matte");
    if (std::string(surface_name) == "sphere") {
      ASSERT_EQ(analyse_direction_dependence(o, aa::Group::View, s).verdict, Verdict::Independent);
    }
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double A = 1.0 / std::tan(s.min_elevation_deg * 3.14159265358979323846 / 180.0);
    const auto lights = shading::make_lights<double>(o.lights);
    int points = 0;
    for (int k = 0; k < 2000 && points < 400; ++k) {
      const double ss = u(rng), tt = u(rng);
      const auto piece = o.surface->piece_at(ss, tt);
      if (!piece) continue;
      const auto g = o.surface->geometry(*piece, ss, tt);
      shading::Vec3<double> n = g.Ng;
      const double len = std::sqrt(shading::dot(n, n));
      if (!(len > 1e-9)) continue;
      n = n / len;
      shading::Vec3<double> t =
          shading::cross(n, std::abs(n.x) < 0.9 ? shading::Vec3<double>(1, 0, 0) : shading::Vec3<double>(0, 1, 0));
      t = t / std::sqrt(shading::dot(t, t));
      const shading::Vec3<double> b = shading::cross(n, t);
      double first[4] = {0, 0, 0, 0};
      for (int j = 0; j < 8; ++j) {
        const double r = A * std::sqrt(u(rng)), phi = 2 * 3.14159265358979323846 * u(rng);
        shading::Vec3<double> view = n + t * (r * std::cos(phi)) + b * (r * std::sin(phi));
        view = view / std::sqrt(shading::dot(view, view));
        shaders::ShadeInput<double> in{ss, tt, 1.0 / 256, 1.0 / 256};
        in.view = &view;
        const auto res = shaders::evaluate<double>(*o.material, *o.surface, *piece,
                                                   std::span<const shading::Light<double>>(lights), o.eye, in);
        const double now[4] = {res.Ci.r, res.Ci.g, res.Ci.b, res.Oi};
        for (int c = 0; c < 4; ++c) {
          if (j == 0)
            first[c] = now[c];
          else
            ASSERT_EQ(now[c], first[c]) << "(s, t) = (" << ss << ", " << tt << ") channel " << c;
        }
      }
      ++points;
    }
    EXPECT_EQ(points, 400);
  }
}

}  // namespace
}  // namespace bake
