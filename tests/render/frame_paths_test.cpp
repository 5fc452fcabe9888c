// The two ways a frame reaches its output give the same image: copied out of the opaque pass's
// 8-bit sRGB image (nothing translucent, opaque background) or through the composite pass. And
// the default multisampling: none on a CPU device, 4x on a GPU. (Leak checks: validation_test.cpp.)
#include "test_scenes.hpp"

#include "render/renderer.hpp"
#include "render/view_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace {

using namespace reftest;

struct Diff {
  int max_rgb = 0;
  int max_alpha = 0;
  double psnr = 0.0;
};

Diff compare(const render::RgbaImage& a, const render::RgbaImage& b) {
  Diff d;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int e = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
    if (i % 4 == 3) {
      d.max_alpha = std::max(d.max_alpha, e);
    } else {
      d.max_rgb = std::max(d.max_rgb, e);
      sum += double(e) * e;
    }
  }
  const double mse = sum / double(a.pixels.size() / 4 * 3);
  d.psnr = mse == 0.0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
  return d;
}

class FramePaths : public ::testing::TestWithParam<int> {};

TEST_P(FramePaths, CopiedAndCompositedFramesAgree) {
  const auto dir = fresh_dir("frame-paths");
  BakeObject o;
  o.mesh = uv_sphere(32, 16, 1.0f);
  o.value = test_pattern(128, 64);
  o.error = error_pattern(128, 64);
  write_bake_folder(dir, {o});
  const render::ViewScene scene = render::load_view_scene(dir);

  render::RendererOptions options;
  options.validation = true;
  options.samples = GetParam();
  render::Renderer renderer(options);
  renderer.load(scene);
  render::FrameView view;
  view.camera.azimuth_deg = 30.0;
  view.camera.distance = 3.0;
  for (bool overlay : {false, true}) {
    view.error_overlay = overlay;
    view.background = {0.2f, 0.3f, 0.5f, 1.0f};
    const render::RgbaImage copied = renderer.render_offscreen(view, 96, 80);
    EXPECT_FALSE(renderer.last_frame_composited());
    // Alpha just below 1 takes the composite pass; it still rounds to 255.
    view.background.a = 1.0f - 0.25f / 255.0f;
    const render::RgbaImage composited = renderer.render_offscreen(view, 96, 80);
    EXPECT_TRUE(renderer.last_frame_composited());
    const Diff d = compare(copied, composited);
    std::printf("samples %d overlay %d: copied vs composited PSNR %.2f dB, max RGB difference %d\n", GetParam(),
                int(overlay), d.psnr, d.max_rgb);
    // The composite decodes the 8-bit sRGB image and encodes it again (exactly, with pow); the copy
    // keeps the bytes the hardware's own sRGB encoding wrote, which may round differently.
    EXPECT_LE(d.max_rgb, 1);
    EXPECT_EQ(d.max_alpha, 0);
    EXPECT_GT(d.psnr, 50.0);
  }
  EXPECT_EQ(renderer.validation_messages(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Samples, FramePaths, ::testing::Values(1, 4));

TEST(FramePaths, DefaultMultisamplingIsNoneOnACpuDevice) {
  render::RendererOptions options;
  render::Renderer renderer(options);
  if (renderer.device_type() == "CPU")
    EXPECT_EQ(renderer.samples(), 1);
  else
    EXPECT_EQ(renderer.samples(), 4);
  options.samples = 4;
  render::Renderer asked(options);
  EXPECT_EQ(asked.samples(), 4);  // lavapipe and every GPU support 4x
}

}  // namespace
