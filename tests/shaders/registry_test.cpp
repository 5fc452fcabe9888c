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
    for (const auto& p : s->params) if (p.name == n) return p.default_value.r;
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
