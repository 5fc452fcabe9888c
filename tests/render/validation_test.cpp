// The validation layer is really on in tests and its messages are counted: a clean frame counts
// zero, a deliberate invalid call counts.
#include "test_scenes.hpp"

#include "render/renderer.hpp"
#include "renderer_hooks.hpp"
#include "render/view_scene.hpp"

#include <gtest/gtest.h>

// Sanitizer builds: see viewer_process.cpp (lavapipe and the validation layer are unloaded before
// exit, and their remaining allocations cannot be suppressed by name).
extern "C" const char* __lsan_default_options() { return "detect_leaks=0"; }

namespace {

using namespace reftest;

TEST(Validation, CleanFramesCountNothingAndInvalidCallsCount) {
  const auto dir = fresh_dir("validation");
  BakeObject o;
  o.mesh = uv_sphere(16, 8, 1.0f);
  o.value = holes_pattern(32, 16);
  o.blend = true;  // exercises the translucent pass too
  write_bake_folder(dir, {o});
  const render::ViewScene scene = render::load_view_scene(dir);

  render::RendererOptions options;
  options.validation = true;
  render::Renderer renderer(options);
  ASSERT_TRUE(renderer.validation_enabled());
  renderer.load(scene);
  render::FrameView view;
  view.camera.distance = 3.0;
  for (int samples_frame = 0; samples_frame < 2; ++samples_frame) {
    const render::RgbaImage img = renderer.render_offscreen(view, 64, 48);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.pixels.size(), 64u * 48u * 4u);
  }
  EXPECT_EQ(renderer.validation_messages(), 0u);
  render::RendererTestHooks::provoke_validation_message(renderer);
  EXPECT_GE(renderer.validation_messages(), 1u);
}

TEST(Validation, OffscreenFramesResizeAndSwitchModes) {
  const auto dir = fresh_dir("validation-modes");
  BakeObject o;
  o.mesh = uv_sphere(16, 8, 1.0f);
  o.value = test_pattern(32, 16);
  write_bake_folder(dir, {o});
  const render::ViewScene scene = render::load_view_scene(dir);
  render::RendererOptions options;
  options.validation = true;
  render::Renderer renderer(options);
  renderer.load(scene);
  ASSERT_EQ(renderer.object_modes(0), (std::vector{render::DisplayMode::Texture, render::DisplayMode::Gltf}));
  render::FrameView view;
  view.camera.distance = 3.0;
  for (auto mode : {render::DisplayMode::Texture, render::DisplayMode::Gltf}) {
    view.modes = {mode};
    EXPECT_EQ(renderer.shown_mode(0, view), mode);
    for (int size : {32, 57}) renderer.render_offscreen(view, size, size);
  }
  view.error_overlay = true;
  renderer.render_offscreen(view, 40, 30);
  EXPECT_EQ(renderer.validation_messages(), 0u);
}

}  // namespace
