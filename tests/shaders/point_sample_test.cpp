// Each shader's point sample equals an independent double-precision evaluation written
// from SHADERS.md (tests/shaders/reference_shaders.hpp), on 10^4 random inputs per shader: random
// geometry with derivatives, texture coordinates, footprints, eye, shader-space transforms, lights,
// and ten parameter sets per shader (the defaults and nine random ones).
#include <gtest/gtest.h>

#include <algorithm>

#include <random>

#include "reference_shaders.hpp"
#include "shaders/registry.hpp"

namespace {

using shading::Color;
using shading::Dual;
using shading::Vec3;

struct Case {
  ref::Inputs in;
  std::vector<shading::LightSpec> lights;
};

ref::V3 rv(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  return {d(rng), d(rng), d(rng)};
}

Case random_case(std::mt19937_64& rng, bool transform) {
  std::uniform_real_distribution<double> u01(0, 1), sym(-1, 1);
  Case c;
  auto& in = c.in;
  in.P = rv(rng, -2, 2);
  in.dPdu = rv(rng, -2, 2);
  in.dPdv = rv(rng, -2, 2);
  in.orientation = u01(rng) < 0.5 ? 1.0 : -1.0;
  in.Ng = ref::cross(in.dPdu, in.dPdv) * in.orientation;
  in.N = in.Ng + rv(rng, -0.3, 0.3);
  in.dNdu = rv(rng, -1, 1);
  in.dNdv = rv(rng, -1, 1);
  in.E = rv(rng, -6, 6);
  in.s = u01(rng);
  in.t = u01(rng);
  in.dsdu = sym(rng);
  in.dsdv = sym(rng);
  in.dtdu = sym(rng);
  in.dtdv = sym(rng);
  // footprints spanning 0 (all 16 octaves) to coarse
  double e = -7 * u01(rng);
  in.du = u01(rng) < 0.05 ? 0.0 : std::pow(10.0, e);
  in.dv = in.du * (0.5 + u01(rng));
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k) in.M[r][k] = (r == k ? 1.0 : 0.0) + (transform ? 0.4 * sym(rng) : 0.0);
  in.Cs = {0.2 + 0.8 * u01(rng), 0.2 + 0.8 * u01(rng), 0.2 + 0.8 * u01(rng)};
  in.Os = u01(rng) < 0.5 ? 1.0 : u01(rng);
  // lights: ambient, distant, point
  shading::LightSpec a, d, p;
  a.type = shading::LightType::Ambient;
  a.intensity = 0.3 * u01(rng);
  d.type = shading::LightType::Distant;
  d.color = {u01(rng), u01(rng), u01(rng)};
  ref::V3 dir = ref::unit(rv(rng, -1, 1));
  d.direction = {dir.x, dir.y, dir.z};
  d.intensity = 2 * u01(rng);
  p.type = shading::LightType::Point;
  ref::V3 pos = rv(rng, -5, 5);
  p.position = {pos.x, pos.y, pos.z};
  p.intensity = 20 * u01(rng);
  c.lights = {a, d, p};
  for (const auto& l : c.lights) {
    ref::Light rl;
    rl.type = l.type == shading::LightType::Ambient ? 0 : (l.type == shading::LightType::Distant ? 1 : 2);
    rl.color = {l.color.r, l.color.g, l.color.b};
    rl.intensity = l.intensity;
    rl.dir = {l.direction.x, l.direction.y, l.direction.z};
    rl.pos = {l.position.x, l.position.y, l.position.z};
    in.lights.push_back(rl);
  }
  return c;
}

Vec3<double> v(const ref::V3& a) { return {a.x, a.y, a.z}; }

shading::ShadingGlobals<double> globals(const ref::Inputs& in, const shaders::Material& m,
                                        const std::vector<shading::Light<double>>& lights) {
  shading::ShadingGlobals<double> g;
  g.P = shading::make_dual(v(in.P), v(in.dPdu), v(in.dPdv));
  g.N = shading::make_dual(v(in.N), v(in.dNdu), v(in.dNdv));
  g.Ng = v(in.Ng);
  g.s = Dual<double>(in.s, in.dsdu, in.dsdv);
  g.t = Dual<double>(in.t, in.dtdu, in.dtdv);
  g.u = 0.3;
  g.v = 0.7;
  g.du = in.du;
  g.dv = in.dv;
  g.E = v(in.E);
  g.I = v(in.P) - v(in.E);
  g.orientation = in.orientation;
  g.lights = lights;
  m.apply(g);
  return g;
}

nlohmann::json random_params(const std::string& shader, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0, 1);
  nlohmann::json p = nlohmann::json::object();
  const shaders::ShaderInfo* info = shaders::find_shader(shader);
  for (const auto& pi : info->params) {
    double d = pi.default_value.r;
    if (pi.is_color) {
      p[pi.name] = {u01(rng), u01(rng), u01(rng)};
    } else if (pi.name == "roughness") {
      p[pi.name] = 0.05 + 0.5 * u01(rng);  // non-integer exponents too
    } else if (pi.name.rfind("alpha", 0) == 0) {
      p[pi.name] = 0.03 + 0.5 * u01(rng);
    } else {
      p[pi.name] = d * (0.5 + u01(rng));
    }
  }
  return p;
}

void check_shader(const std::string& name) {
  std::mt19937_64 rng(std::hash<std::string>{}(name));
  int compared = 0, opaque_differs = 0;
  double worst = 0;
  for (int set = 0; set < 10; ++set) {
    nlohmann::json params = set == 0 ? nlohmann::json::object() : random_params(name, rng);
    for (int i = 0; i < 1000; ++i) {
      Case c = random_case(rng, set % 2 == 1);
      nlohmann::json full = params;
      full["Cs"] = {c.in.Cs[0], c.in.Cs[1], c.in.Cs[2]};
      full["Os"] = c.in.Os;
      shading::Transform xf;
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 4; ++k) xf.m[r][k] = c.in.M[r][k];
      shaders::Material m = shaders::make_material(name, full, xf);
      auto lights = shading::make_lights<double>(c.lights);
      shading::Shaded<double> got = m.shade(globals(c.in, m, lights));
      ref::Out want = ref::shade(name, params, c.in);
      auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b)); };
      ASSERT_TRUE(std::isfinite(got.Oi)) << name << " case " << i;
      EXPECT_TRUE(close(got.Oi, want.Oi))
          << name << " set " << set << " case " << i << ": Oi " << got.Oi << " vs " << want.Oi;
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_TRUE(close(got.Ci[ch], want.Ci[ch])) << name << " set " << set << " case " << i << " channel " << ch
                                                    << ": " << got.Ci[ch] << " vs " << want.Ci[ch];
        worst = std::max(worst, std::abs(got.Ci[ch] - want.Ci[ch]));
      }
      opaque_differs += got.Oi != want.Oi;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 10000);
  ::testing::Test::RecordProperty("max_abs_difference", std::to_string(worst));
  std::printf("%s: %d samples, max |Ci - reference| = %.3g\n", name.c_str(), compared, worst);
}

TEST(PointSample, Screen) { check_shader("screen"); }
TEST(PointSample, Wood) { check_shader("wood"); }
TEST(PointSample, Marble) { check_shader("marble"); }
TEST(PointSample, Eroded) { check_shader("eroded"); }
TEST(PointSample, Bumpmap) { check_shader("bumpmap"); }
TEST(PointSample, Plastic) { check_shader("plastic"); }
TEST(PointSample, Matte) { check_shader("matte"); }
TEST(PointSample, Checker) { check_shader("checker"); }
TEST(PointSample, Brushed) { check_shader("brushed"); }

// The nine shaders of SHADERS.md have an independent reference (reference_shaders.hpp) and a test
// above; a shader added later is covered by the tests that run over every registered shader
// (containment, bakes, extreme parameters) and is named here if it has no reference.
TEST(PointSample, TheShadersOfShadersMdHaveAReference) {
  const char* documented[] = {"screen",  "wood",  "marble",  "eroded", "bumpmap",
                              "plastic", "matte", "checker", "brushed"};
  std::mt19937_64 rng(1);
  const Case c = random_case(rng, false);
  for (const char* name : documented) {
    EXPECT_NE(shaders::find_shader(name), nullptr) << name;
    EXPECT_NO_THROW(ref::shade(name, nlohmann::json::object(), c.in)) << name;
  }
  for (const auto& info : shaders::all_shaders())
    if (std::find(std::begin(documented), std::end(documented), info.name) == std::end(documented))
      std::printf("%s: no independent point-sample reference\n", info.name.c_str());
}

}  // namespace
