// The registry: finding shaders, building materials from JSON, clear errors.
#include <gtest/gtest.h>

#include "shaders/registry.hpp"

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, FindsEveryShaderByName) {
  for (const char* n : {"screen", "wood", "marble", "eroded", "bumpmap", "plastic", "matte", "checker", "brushed"}) {
    const shaders::ShaderInfo* s = shaders::find_shader(n);
    ASSERT_NE(s, nullptr) << n;
    EXPECT_EQ(s->name, n);
    EXPECT_FALSE(s->params.empty());
    EXPECT_NE(s->inputs, 0u);
  }
  EXPECT_EQ(shaders::find_shader("nope"), nullptr);
}

TEST(Registry, InputsSaySkippableThings) {
  using namespace shaders;
  EXPECT_EQ(find_shader("checker")->inputs, Inputs(kTexcoord));
  EXPECT_FALSE(find_shader("matte")->inputs & kView);
  EXPECT_TRUE(find_shader("matte")->inputs & kLights);
  EXPECT_TRUE(find_shader("marble")->inputs & kFootprint);
  EXPECT_FALSE(find_shader("wood")->inputs & kFootprint);
  EXPECT_EQ(inputs_to_string(kTexcoord | kView), "texcoord|view");
}

TEST(Registry, DefaultsAreSHADERSmd) {
  const auto* s = shaders::find_shader("screen");
  auto get = [&](const std::string& n) {
    for (const auto& p : s->params)
      if (p.name == n) return p.default_value.r;
    return -1.0;
  };
  EXPECT_EQ(get("density"), 0.25);
  EXPECT_EQ(get("frequency"), 20);
  EXPECT_EQ(get("Ks"), 0.5);
}

TEST(Registry, BuildsMaterialsFromJson) {
  auto m = shaders::make_material("wood", {{"ringscale", 4}, {"lightwood", {0.5, 0.4, 0.3}}, {"Cs", 0.5}, {"Os", 0.7}});
  EXPECT_EQ(m.shader_name(), "wood");
  EXPECT_EQ(m.Cs().g, 0.5);
  EXPECT_EQ(m.Os(), 0.7);
  EXPECT_TRUE(m.shader_from_world().is_identity());
  auto t = shaders::transform_from_json({2, 0, 0, 1, 0, 2, 0, 0, 0, 0, 2, 0});
  EXPECT_EQ(t.point(shading::Vec3<double>(1, 1, 1)).x, 3.0);
}

TEST(Registry, ClearErrors) {
  EXPECT_NE(error_of([] { shaders::make_material("woood"); }).find("unknown shader 'woood'"), std::string::npos);
  std::string e = error_of([] { shaders::make_material("wood", {{"ringscal", 3}}); });
  EXPECT_NE(e.find("unknown parameter 'ringscal'"), std::string::npos) << e;
  EXPECT_NE(e.find("ringscale"), std::string::npos) << e;  // lists the known ones
  e = error_of([] { shaders::make_material("wood", {{"ringscale", "ten"}}); });
  EXPECT_NE(e.find("must be a number"), std::string::npos) << e;
  e = error_of([] { shaders::make_material("wood", {{"lightwood", {1, 2}}}); });
  EXPECT_NE(e.find("[r, g, b]"), std::string::npos) << e;
  e = error_of([] { shaders::make_material("plastic", {{"roughness", 0}}); });
  EXPECT_NE(e.find("roughness must be > 0"), std::string::npos) << e;
  e = error_of([] { shaders::make_material("plastic", {{"Os", 2}}); });
  EXPECT_NE(e.find("Os"), std::string::npos) << e;
  e = error_of([] { shaders::make_material("plastic", nlohmann::json::array({1})); });
  EXPECT_NE(e.find("JSON object"), std::string::npos) << e;
  e = error_of([] { shaders::transform_from_json({1, 2, 3}); });
  EXPECT_FALSE(e.empty());
}

}  // namespace

#include "shaders/evaluate.hpp"
#include "surface/teapot.hpp"

namespace {

// Each shader's declared derivative level is enough: shading with the geometry it asks for gives
// exactly what shading with the full geometry gives.
TEST(Registry, DeclaredDerivativeLevelsSuffice) {
  auto teapot = surface::make_teapot(1.0 / 3.0);
  std::vector<shading::LightSpec> specs(3);
  specs[0].type = shading::LightType::Ambient;
  specs[1].type = shading::LightType::Distant;
  specs[1].direction = {-0.3, -1, -0.5};
  specs[2].type = shading::LightType::Point;
  specs[2].position = {2, 3, 4};
  specs[2].intensity = 20;
  auto lights = shading::make_lights<double>(specs);
  const shading::Vec3<double> eye(0.3, 1.2, 5);
  for (const auto& info : shaders::all_shaders()) {
    auto m = shaders::make_material(info.name);
    EXPECT_EQ(m.derivatives(), info.derivatives);
    for (int k = 0; k < 300; ++k) {
      surface::PieceId p = surface::PieceId(k % 32);
      const auto& c = teapot->charts()[p];
      double s = c.s0 + (c.s1 - c.s0) * (0.05 + 0.9 * ((k * 37) % 101) / 100.0);
      double t = c.t0 + (c.t1 - c.t0) * (0.05 + 0.9 * ((k * 53) % 97) / 96.0);
      shaders::ShadeInput<double> in{s, t, 1e-3, 1e-3};
      auto declared = shaders::evaluate<double>(m, *teapot, p, lights, eye, in);
      auto full_geo = teapot->geometry(p, s, t, surface::Derivatives::Normal);
      auto full = m.shade(shaders::make_globals<double>(m, full_geo, lights, eye, in));
      EXPECT_EQ(declared.Oi, full.Oi) << info.name;
      for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(declared.Ci[ch], full.Ci[ch]) << info.name;
    }
  }
}

}  // namespace
