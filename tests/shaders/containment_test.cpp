// Quick containment check (the sampler's test owns the full guarantee): for every shader, AA and
// IA evaluation over small random regions of several surfaces contains dense point samples of the
// same region; a subset of the samples is evaluated with MPFR floats (no slack at all).
#include <gtest/gtest.h>

#include <random>

#include "../shading/mpfr.hpp"
#include "shaders/all_shaders.hpp"
#include "shaders/evaluate.hpp"
#include "shaders/registry.hpp"
#include "shading/noise_impl.hpp"
#include "shading/spline.hpp"
#include "surface/gltf_io.hpp"
#include "surface/mesh_surface.hpp"
#include "surface/parametric_surface.hpp"
#include "surface/teapot.hpp"

namespace {

using shadebake_test::Mp;
using shading::Vec3;
using namespace surface;

std::vector<shading::LightSpec> test_lights() {
  std::vector<shading::LightSpec> specs(3);
  specs[0].type = shading::LightType::Ambient;
  specs[0].intensity = 0.2;
  specs[1].type = shading::LightType::Distant;
  specs[1].direction = {-0.3, -1.0, -0.5};
  specs[2].type = shading::LightType::Point;
  specs[2].position = {2.0, 3.0, 4.0};
  specs[2].intensity = 25.0;
  return specs;
}
const Vec3<double> kEye(0.5, 1.5, 6.0);

// MPFR evaluation: the concrete shader and patch types, templated code instantiated for Mp.
template <class Sh>
bool try_shade(const shaders::Material& m, const shading::ShadingGlobals<Mp>& g, shading::Shaded<Mp>& out) {
  auto* inst = dynamic_cast<const shaders::ShaderInstanceOf<Sh>*>(&m.instance());
  if (!inst) return false;
  out = inst->shader().template shade<Mp>(g);
  return true;
}
template <class... Sh>
bool try_shade_any(shaders::ShaderList<Sh...>, const shaders::Material& m, const shading::ShadingGlobals<Mp>& g,
                   shading::Shaded<Mp>& out) {
  return (try_shade<Sh>(m, g, out) || ...);
}
shading::Shaded<Mp> shade_mp(const shaders::Material& m, const shading::ShadingGlobals<Mp>& g) {
  shading::Shaded<Mp> r;
  if (try_shade_any(shaders::AllShaders{}, m, g, r)) return r;
  throw std::runtime_error("shade_mp: unknown shader");
}
template <class Shape>
bool try_patch(const Patch& p, const Mp& u, const Mp& v, PatchPoint<Mp>& out) {
  auto* sp = dynamic_cast<const ShapePatch<Shape>*>(&p);
  if (!sp) return false;
  out = sp->template evaluate<Mp>(u, v);
  return true;
}
Geometry<Mp> geometry_mp(const TextureSurface& any, PieceId piece, const Mp& s, const Mp& t) {
  if (auto* mesh = dynamic_cast<const MeshSurface*>(&any)) return mesh->geometry_any<Mp>(piece, s, t);
  const auto& surf = dynamic_cast<const ParametricSurface&>(any);
  return surf.geometry_with(piece, s, t, [&](const Mp& u, const Mp& v) {
    PatchPoint<Mp> r;
    const Patch& p = surf.patch(piece);
    if (try_patch<SphereShape>(p, u, v, r) || try_patch<BezierShape>(p, u, v, r) || try_patch<PlaneShape>(p, u, v, r) ||
        try_patch<TorusShape>(p, u, v, r) || try_patch<CylinderShape>(p, u, v, r))
      return r;
    throw std::runtime_error("geometry_mp: unknown patch");
  });
}

struct Counts {
  long samples = 0, mpfr_samples = 0, escapes = 0;
  double width_sum = 0;
  std::vector<double> widths;
  int regions = 0;
};

template <class S>
S make_input(aa::AffineContext& ctx, double lo, double hi) {
  if constexpr (std::is_same_v<S, aa::Affine>)
    return ctx.input(aa::Interval(lo, hi), aa::Group::Surface);
  else
    return S(lo, hi);
}

template <class S>
void check(const std::string& shader, Counts& counts, int regions_per_surface) {
  std::mt19937_64 rng(std::hash<std::string>{}(shader) + (std::is_same_v<S, aa::Affine> ? 1 : 2));
  std::uniform_real_distribution<double> u01(0, 1);
  auto material = shaders::make_material(shader);
  auto specs = test_lights();
  auto lights_s = shading::make_lights<S>(specs);
  auto lights_d = shading::make_lights<double>(specs);
  auto lights_m = shading::make_lights<Mp>(specs);
  std::vector<std::shared_ptr<TextureSurface>> surfaces = {
      make_sphere_surface(1.0), make_teapot(1.0 / 3.0), make_plane_surface(3.0, 3.0),
      std::make_shared<MeshSurface>(
          load_gltf_mesh(std::string(SHADEBAKE_SHARED_DIR) + "/gltf-samples/Cube/Cube.gltf"))};
  for (const auto& surf : surfaces)
    for (int r = 0; r < regions_per_surface; ++r) {
      PieceId piece = PieceId(rng() % surf->piece_count());
      const Rect c = surf->piece_bounds(piece);  // a chart, or a triangle's bounds (its formula extends)
      // region size from 1/4096 to 1/64 of texture space, inside the chart
      double size = std::pow(2.0, -6.0 - 6.0 * u01(rng));
      double w = std::min(size, c.s1 - c.s0), h = std::min(size, c.t1 - c.t0);
      double s0 = c.s0 + (c.s1 - c.s0 - w) * u01(rng), t0 = c.t0 + (c.t1 - c.t0 - h) * u01(rng);
      aa::AffineContext ctx;
      shaders::ShadeInput<S> in{make_input<S>(ctx, s0, s0 + w), make_input<S>(ctx, t0, t0 + h), S(w), S(h)};
      shading::Shaded<S> area = shaders::evaluate<S>(material, *surf, piece, lights_s, kEye, in);
      double lo[4], hi[4];
      for (int ch = 0; ch < 3; ++ch) {
        lo[ch] = aa::lower(area.Ci[ch]);
        hi[ch] = aa::upper(area.Ci[ch]);
      }
      lo[3] = aa::lower(area.Oi);
      hi[3] = aa::upper(area.Oi);
      double wmax = 0;
      for (int ch = 0; ch < 4; ++ch) wmax = std::max(wmax, hi[ch] - lo[ch]);
      counts.widths.push_back(wmax);
      for (int ch = 0; ch < 4; ++ch) counts.width_sum += std::min(hi[ch] - lo[ch], 1e3);
      ++counts.regions;
      const int n = 9;  // 9 x 9 stratified jittered samples, plus the corners
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          double fs = i == n ? 1.0 : (i + u01(rng)) / n, ft = j == n ? 1.0 : (j + u01(rng)) / n;
          if (i == 0 && j == 0) fs = ft = 0.0;
          double s = s0 + w * fs, t = t0 + h * ft;
          s = std::min(s, s0 + w);
          t = std::min(t, t0 + h);
          shaders::ShadeInput<double> pin{s, t, w, h};
          shading::Shaded<double> p = shaders::evaluate<double>(material, *surf, piece, lights_d, kEye, pin);
          double val[4] = {p.Ci.r, p.Ci.g, p.Ci.b, p.Oi};
          ++counts.samples;
          for (int ch = 0; ch < 4; ++ch) {
            // The double sample's own rounding (the reference test shows |double - reference| < 1e-13).
            double slack = 1e-12 * (1.0 + std::abs(val[ch]));
            bool inside = val[ch] >= lo[ch] - slack && val[ch] <= hi[ch] + slack;
            counts.escapes += !inside;
            EXPECT_TRUE(inside) << shader << " region " << r << " channel " << ch << ": " << val[ch] << " not in ["
                                << lo[ch] << ", " << hi[ch] << "]";
          }
          if ((i + j) % 7 == 0) {  // MPFR subset, no slack
            Mp ms(s), mt(t);
            Geometry<Mp> g = geometry_mp(*surf, piece, ms, mt);
            shaders::ShadeInput<Mp> min{ms, mt, Mp(w), Mp(h)};
            shading::Shaded<Mp> q = shade_mp(material, shaders::make_globals<Mp>(material, g, lights_m, kEye, min));
            Mp mval[4] = {q.Ci.r, q.Ci.g, q.Ci.b, q.Oi};
            ++counts.mpfr_samples;
            for (int ch = 0; ch < 4; ++ch) {
              bool inside = mval[ch] >= Mp(lo[ch]) && mval[ch] <= Mp(hi[ch]);
              counts.escapes += !inside;
              EXPECT_TRUE(inside) << shader << " (mpfr) region " << r << " channel " << ch << ": "
                                  << mval[ch].convert_to<double>() << " not in [" << lo[ch] << ", " << hi[ch] << "]";
            }
          }
        }
    }
}

void check_both(const std::string& shader) {
  Counts aa_counts, ia_counts;
  check<aa::Affine>(shader, aa_counts, 12);
  check<aa::Interval>(shader, ia_counts, 12);
  EXPECT_EQ(aa_counts.escapes, 0);
  EXPECT_EQ(ia_counts.escapes, 0);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("%-8s AA: %ld samples (%ld mpfr), median region width %.4g | IA: %ld samples, median width %.4g\n",
              shader.c_str(), aa_counts.samples, aa_counts.mpfr_samples, median(aa_counts.widths), ia_counts.samples,
              median(ia_counts.widths));
}

// One test per registered shader: a shader added to the list (bake/shaders/CMakeLists.txt) is
// containment-tested without touching this file.
class EveryShader : public ::testing::TestWithParam<std::string> {};
TEST_P(EveryShader, ContainsPointSamplesAndMpfr) { check_both(GetParam()); }
std::vector<std::string> shader_names() {
  std::vector<std::string> names;
  for (const auto& s : shaders::all_shaders()) names.push_back(s.name);
  return names;
}
INSTANTIATE_TEST_SUITE_P(ShaderContainment, EveryShader, ::testing::ValuesIn(shader_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace

namespace {

// The light-field and SVBRDF bakes pass the view direction and a light's direction as range
// inputs: the result must contain every sample of those directions over the region too.
TEST(ShaderContainment, ViewAndLightDirectionsAsAffineInputs) {
  auto sphere = make_sphere_surface(1.0);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u01(0, 1);
  long samples = 0, escapes = 0;
  bool depends_on_view = false, depends_on_light = false;
  for (const char* name : {"plastic", "brushed", "wood", "matte"}) {
    auto m = shaders::make_material(name);
    for (int r = 0; r < 20; ++r) {
      const Rect& c = sphere->charts()[0];
      double w = 1.0 / 512, s0 = c.s0 + (c.s1 - c.s0 - w) * u01(rng), t0 = c.t0 + 0.2 + 0.5 * u01(rng) * (c.t1 - c.t0);
      // view direction around vc, light direction around lc, each component +- 0.02
      Vec3<double> vc(u01(rng) - 0.5, 0.5 + u01(rng), 1.0), lc(u01(rng) - 0.5, -1.0, -0.5 - u01(rng));
      vc = shading::normalize(vc);
      lc = shading::normalize(lc);
      const double dr = 0.02;
      aa::AffineContext ctx;
      aa::Affine s = ctx.input(aa::Interval(s0, s0 + w), aa::Group::Surface);
      aa::Affine t = ctx.input(aa::Interval(t0, t0 + w), aa::Group::Surface);
      Vec3<aa::Affine> view(ctx.input(vc.x, dr, aa::Group::View), ctx.input(vc.y, dr, aa::Group::View),
                            ctx.input(vc.z, dr, aa::Group::View));
      std::vector<shading::Light<aa::Affine>> lights(2);
      lights[0].type = shading::LightType::Ambient;
      lights[0].intensity = 0.1;
      lights[1].type = shading::LightType::Distant;
      lights[1].direction =
          Vec3<aa::Affine>(ctx.input(lc.x, dr, aa::Group::Light), ctx.input(lc.y, dr, aa::Group::Light),
                           ctx.input(lc.z, dr, aa::Group::Light));
      shaders::ShadeInput<aa::Affine> in{s, t, aa::Affine(w), aa::Affine(w), &view};
      auto area = shaders::evaluate<aa::Affine>(m, *sphere, 0, lights, Vec3<double>(0, 0, 0), in);
      depends_on_view = depends_on_view || (area.Ci.r.mask() & aa::mask_of(aa::Group::View));
      depends_on_light = depends_on_light || (area.Ci.r.mask() & aa::mask_of(aa::Group::Light));
      Geometry<double> centre = sphere->geometry(0, s0 + w / 2, t0 + w / 2);
      double facing = shading::dot(vc, shading::normalize(centre.Ng));
      if (std::string(name) == "matte" && std::abs(facing) > 0.1) {
        // away from the silhouette the view only picks the (certain) side: no dependence
        EXPECT_FALSE(area.Ci.r.mask() & aa::mask_of(aa::Group::View))
            << "matte reads no view; facing " << facing << " flags " << unsigned(area.Ci.r.flags().bits());
      }
      for (int k = 0; k < 60; ++k) {
        auto pick = [&](double c0, double d) { return c0 + d * (2 * u01(rng) - 1); };
        Vec3<double> v(pick(vc.x, dr), pick(vc.y, dr), pick(vc.z, dr)),
            l(pick(lc.x, dr), pick(lc.y, dr), pick(lc.z, dr));
        std::vector<shading::Light<double>> pl(2);
        pl[0].type = shading::LightType::Ambient;
        pl[0].intensity = 0.1;
        pl[1].type = shading::LightType::Distant;
        pl[1].direction = l;
        shaders::ShadeInput<double> pin{s0 + w * u01(rng), t0 + w * u01(rng), w, w, &v};
        auto p = shaders::evaluate<double>(m, *sphere, 0, pl, Vec3<double>(0, 0, 0), pin);
        double val[4] = {p.Ci.r, p.Ci.g, p.Ci.b, p.Oi};
        const aa::Affine* bound[4] = {&area.Ci.r, &area.Ci.g, &area.Ci.b, &area.Oi};
        for (int ch = 0; ch < 4; ++ch) {
          double slack = 1e-12 * (1.0 + std::abs(val[ch]));
          bool inside = val[ch] >= aa::lower(*bound[ch]) - slack && val[ch] <= aa::upper(*bound[ch]) + slack;
          escapes += !inside;
          EXPECT_TRUE(inside) << name << " channel " << ch << ": " << val[ch] << " not in [" << aa::lower(*bound[ch])
                              << ", " << aa::upper(*bound[ch]) << "]";
        }
        ++samples;
      }
    }
  }
  EXPECT_EQ(escapes, 0);
  EXPECT_TRUE(depends_on_view);
  EXPECT_TRUE(depends_on_light);
  std::printf("view/light inputs: %ld samples, %ld escapes\n", samples, escapes);
}

}  // namespace

namespace {

// Regions touching the teapot's apexes (lid tip, base centre) give finite bounds: the apex
// normal is defined there, and an unbounded footprint (pixelsize reaching 0) only widens the
// turbulence weights to their certified [0, 1].
TEST(ShaderContainment, TeapotApexRegionsAreBounded) {
  auto teapot = make_teapot(1.0 / 3.0);
  auto specs = test_lights();
  auto lights = shading::make_lights<aa::Affine>(specs);
  // (brushed is left out: its tangent follows dPdu, which vanishes at an apex, so it is undefined there)
  for (const char* name : {"plastic", "marble", "wood", "matte", "screen"}) {
    auto m = shaders::make_material(name);
    for (PieceId p : {20u, 22u, 28u, 31u}) {
      const Rect& c = teapot->charts()[p];
      double w = 1.0 / 1024;
      aa::AffineContext ctx;
      shaders::ShadeInput<aa::Affine> in{
          ctx.input(aa::Interval(c.s0 + 0.3 * (c.s1 - c.s0), c.s0 + 0.3 * (c.s1 - c.s0) + w), aa::Group::Surface),
          ctx.input(aa::Interval(c.t0, c.t0 + w), aa::Group::Surface), aa::Affine(w), aa::Affine(w)};
      auto r = shaders::evaluate<aa::Affine>(m, *teapot, p, lights, kEye, in);
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_TRUE(std::isfinite(aa::lower(r.Ci[ch])) && std::isfinite(aa::upper(r.Ci[ch]))) << name << " patch " << p;
      }
    }
  }
  aa::AffineContext ctx;
  aa::Affine x = ctx.input(0.0, 1.0, aa::Group::Surface);
  aa::Affine unbounded = 1.0 / (x * x);
  aa::Affine c = shading::clamp_range(unbounded, 0.0, 1.0);
  EXPECT_GE(aa::lower(c), 0.0);
  EXPECT_LE(aa::upper(c), 1.0);
}

}  // namespace
