// The demo teapot with its baked marble texture (`bake texture`),
// rendered by the viewer headless at 256x256 on lavapipe, matches the CPU ray-cast reference of
// the same camera (the mesh of the bake's glTF copy, value.exr with the same mip chain, bilinear /
// trilinear) with PSNR >= 35 dB. On failure: actual, reference and difference PNGs.
//
// The default run bakes the demo scene's teapot at 128x128 with point sampling (`--arith ps`: under
// a second, where the scene's affine-arithmetic bake takes minutes on two cores; the viewer's
// comparison does not depend on how the texels were computed); the stress run bakes it exactly as
// the demo scene says (affine arithmetic, 256x256).
#include "reference_gltf.hpp"
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include "render/view_scene.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

const fs::path kDemo = fs::path(SHADEBAKE_SOURCE_DIR) / "assets" / "scenes" / "demo.json";

// Bakes the demo scene's teapot into `out` and returns the bake output folder.
fs::path bake_teapot(const std::string& name, const std::vector<std::string>& extra) {
  const fs::path out = fresh_dir(name);
  std::vector<std::string> argv{BAKE_EXECUTABLE, "texture", kDemo.string(), "--only",
                                "teapot",        "--out",   out.string(),   "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const ProcessResult r = run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  return out / "demo";
}

void compare_teapot(const fs::path& bake, const std::string& name) {
  ASSERT_TRUE(fs::exists(bake / "manifest.json")) << bake;
  // What the viewer decides for the object (see-through, translucent) the reference does too.
  const render::ViewScene scene = render::load_view_scene(bake);
  ASSERT_EQ(scene.objects.size(), 1u);
  const render::SceneObject& teapot = scene.objects[0];
  ASSERT_EQ(teapot.display, render::DisplayMode::Texture);
  ASSERT_TRUE(teapot.texture);
  const bool translucent = teapot.translucent(render::DisplayMode::Texture);
  bool double_sided = !teapot.texture->fully_opaque || translucent;
  for (const auto& m : teapot.model.materials) double_sided = double_sided || m.double_sided;

  auto tris = reference_triangles(bake / "teapot" / "model.gltf");
  for (auto& t : tris) t.double_sided = double_sided;
  const render::Bounds b = bounds_of(tris);
  render::OrbitCamera cam;
  cam.azimuth_deg = 35;
  cam.elevation_deg = 25;
  cam.target = b.centre();
  cam.distance = 0.85 * b.radius() / std::sin(glm::radians(cam.fov_y_deg) * 0.5);

  RefTexture tex;
  tex.levels = render::build_mip_chain(render::read_image(bake / "teapot" / "texture" / "value.exr", 4),
                                       render::ColorEncoding::Linear);
  for (const auto& m : teapot.model.materials)
    if (m.base_color_texture >= 0) {
      tex.wrap_s = teapot.model.textures[std::size_t(m.base_color_texture)].sampler.wrap_s;
      tex.wrap_t = teapot.model.textures[std::size_t(m.base_color_texture)].sampler.wrap_t;
    }

  auto args = camera_args(cam);
  // 4x multisampling (a GPU's default; lavapipe's is 1): the reference takes the same 4 samples.
  args.insert(args.end(), {"--width", "256", "--height", "256", "--samples", "4", "--background", "0.05,0.05,0.06,1"});
  const Rgba8 actual = headless(bake, bake / "teapot-256.png", args);
  ASSERT_EQ(actual.width, 256);

  const RayCaster caster(tris);
  auto reference = [&](const render::OrbitCamera& c) {
    ReferenceOptions o;
    o.width = o.height = 256;
    o.camera = c;
    o.samples = 4;  // --samples 4 above, the same sample positions
    o.translucent = translucent;
    o.background = {0.05, 0.05, 0.06, 1.0};
    return Rgba8{256, 256, encode_like_viewer(render_reference(caster, tex, o))};
  };
  EXPECT_TRUE(psnr_at_least(name, actual, reference(cam), 35.0));
  render::OrbitCamera turned = cam;
  turned.azimuth_deg += 3.0;
  EXPECT_LT(psnr_rgb(actual, reference(turned)), 35.0);  // the comparison can fail
}

#ifndef TEAPOT_STRESS
TEST(MarbleTeapot, MatchesTheCpuReference) {
  compare_teapot(bake_teapot("teapot-bake-128", {"--res", "128", "--arith", "ps", "--spp", "4"}),
                 "marble-teapot-ps128");
}
#else
TEST(MarbleTeapotStress, DemoResolutionMatchesTheCpuReference) {
  compare_teapot(bake_teapot("teapot-bake-demo", {}), "marble-teapot-demo");
}
#endif

}  // namespace
