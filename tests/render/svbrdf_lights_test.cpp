// The svbrdf mode shows glsl::kSvbrdfMaxLights distant and point lights (the size its GLSL is
// compiled with); a frame with more says how many it leaves out, once, instead of dropping them
// silently.
#include "test_scenes.hpp"

#include "glsl/shared_constants.hpp"
#include "render/renderer.hpp"
#include "render/view_scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace {

using namespace reftest;

render::Image flat(int channels, float value) {
  return render::Image{8, 8, channels, std::vector<float>(std::size_t(8 * 8 * channels), value)};
}

// A ball with uniform BRDF maps (nothing but the mode's lights matters here).
render::ViewScene lit_ball(const std::filesystem::path& dir) {
  BakeObject o;
  o.mesh = uv_sphere(16, 8, 1.0f);
  o.value = test_pattern(32, 16);
  write_bake_folder(dir, {o});
  render::ViewScene scene = render::load_view_scene(dir);
  render::BakedSvbrdf s;
  s.diffuse = s.specular = s.lobe = s.normal = s.ambient = flat(4, 0.5f);
  s.error = flat(1, 0.0f);
  scene.objects.at(0).svbrdf = s;
  return scene;
}

// A view of the ball in the BRDF mode.
render::FrameView svbrdf_view() {
  render::FrameView view;
  view.camera.distance = 3.0;
  view.modes = {render::DisplayMode::Svbrdf};
  return view;
}

render::RendererOptions validated() {
  render::RendererOptions options;
  options.validation = true;
  return options;
}

std::vector<render::SceneLight> distant_lights(int n) {
  std::vector<render::SceneLight> lights(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) lights[std::size_t(i)].direction = {0.1 * i, -1.0, -1.0};
  return lights;
}

TEST(SvbrdfLights, LightsBeyondTheShadersLimitAreAWarningOnce) {
  const render::ViewScene scene = lit_ball(fresh_dir("svbrdf-lights"));
  render::Renderer renderer(validated());
  renderer.load(scene);
  render::FrameView view = svbrdf_view();
  ASSERT_EQ(renderer.shown_mode(0, view), render::DisplayMode::Svbrdf);

  view.lights = distant_lights(glsl::kSvbrdfMaxLights);  // all shown
  renderer.render_offscreen(view, 32, 32);
  EXPECT_TRUE(renderer.warnings().empty());

  const int lights = glsl::kSvbrdfMaxLights + 2;
  view.lights = distant_lights(lights);
  for (int frame = 0; frame < 3; ++frame) renderer.render_offscreen(view, 32, 32);
  const std::vector<std::string> warnings = renderer.warnings();
  ASSERT_EQ(warnings.size(), 1u);  // once, not per frame
  EXPECT_NE(warnings[0].find("2 of the frame's " + std::to_string(lights) + " are not shown"), std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find("at most " + std::to_string(glsl::kSvbrdfMaxLights)), std::string::npos) << warnings[0];
  EXPECT_EQ(renderer.validation_messages(), 0u);
}

// A scene whose manifest has too many lights, drawn with them: one warning in all (not one from
// loading and another from drawing).
TEST(SvbrdfLights, TooManySceneLightsAreOneWarning) {
  const std::filesystem::path dir = fresh_dir("svbrdf-scene-lights");
  render::ViewScene scene = lit_ball(dir);
  const std::filesystem::path manifest = dir / "manifest.json";
  nlohmann::json m = nlohmann::json::parse(std::ifstream(manifest));
  m["lights"] = nlohmann::json::array();
  for (int i = 0; i < glsl::kSvbrdfMaxLights + 1; ++i)
    m["lights"].push_back({{"type", "distant"}, {"direction", {0.1 * i, -1.0, -1.0}}});
  write_text(manifest, m.dump());
  const render::ViewScene reloaded = render::load_view_scene(dir);
  scene.lights = reloaded.lights;
  ASSERT_EQ(scene.lights.size(), std::size_t(glsl::kSvbrdfMaxLights + 1));
  render::Renderer renderer(validated());
  renderer.load(scene);
  render::FrameView view = svbrdf_view();
  view.lights = scene.lights;  // what the viewer starts with
  renderer.render_offscreen(view, 32, 32);
  EXPECT_EQ(reloaded.warnings.size() + renderer.warnings().size(), 1u);
  EXPECT_EQ(renderer.validation_messages(), 0u);
}

}  // namespace
