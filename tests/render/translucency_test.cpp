// Baked opacity: holes show the far side of the model and the background, soft edges blend. The
// renderer keeps up to --oit-layers translucent fragments per pixel and sorts them; the CPU
// reference composites every ray hit exactly, front to back.
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include <gtest/gtest.h>

namespace {

using namespace reftest;

struct Scene {
  std::filesystem::path dir;
  TestMesh mesh;
  RefTexture texture;
  render::OrbitCamera camera;
};

Scene holes_scene(const std::string& name) {  // a folder per test: ctest runs tests in parallel
  Scene s;
  s.dir = fresh_dir(name);
  s.mesh = uv_sphere(64, 32, 1.0f);
  BakeObject o;
  o.name = "screen";
  o.mesh = s.mesh;
  o.value = holes_pattern(256, 128);
  o.blend = true;
  write_bake_folder(s.dir, {o});
  s.texture.levels = render::build_mip_chain(o.value, render::ColorEncoding::Linear);
  s.camera.azimuth_deg = 20;
  s.camera.elevation_deg = 25;
  s.camera.distance = 3.2;
  return s;
}

Rgba8 reference(const Scene& s, int samples) {
  ReferenceOptions o;
  o.width = o.height = 256;
  o.camera = s.camera;
  o.samples = samples;
  o.translucent = true;
  o.background = {0.6, 0.7, 0.9, 1.0};
  // The inside of the far half faces away from the camera and must still be drawn.
  const RayCaster caster(triangles_of(s.mesh, true));
  return Rgba8{256, 256, encode_like_viewer(render_reference(caster, s.texture, o))};
}

std::vector<std::string> args(const Scene& s, int samples, int layers) {
  auto a = camera_args(s.camera);
  a.insert(a.end(), {"--width", "256", "--height", "256", "--samples", std::to_string(samples), "--oit-layers",
                     std::to_string(layers), "--background", "0.6,0.7,0.9,1"});
  return a;
}

class Translucency : public ::testing::TestWithParam<int> {};

TEST_P(Translucency, HolesAndSoftEdgesMatchTheExactComposite) {
  const int samples = GetParam();
  const Scene s = holes_scene("holes-msaa" + std::to_string(samples));
  const auto out = s.dir / "shot.png";
  const auto r = run_viewer([&] {
    std::vector<std::string> a{s.dir.string(), "--headless", "--validate", "--out", out.string()};
    for (auto& x : args(s, samples, 8)) a.push_back(x);
    return a;
  }());
  ASSERT_TRUE(clean_run(r));
  EXPECT_EQ(r.err.find("did not fit"), std::string::npos) << r.err;  // no fragment was dropped
  EXPECT_TRUE(psnr_at_least("holes-msaa" + std::to_string(samples), read_png(out), reference(s, samples), 35.0));
}

INSTANTIATE_TEST_SUITE_P(Samples, Translucency, ::testing::Values(1, 4));

// With one fragment slot per pixel the renderer must drop fragments where two translucent layers
// overlap, say so, and differ visibly from the exact composite: the test above can fail.
TEST(TranslucencyControl, TooFewLayersIsDetectedAndVisible) {
  const Scene s = holes_scene("holes-one-layer");
  const auto out = s.dir / "shot.png";
  std::vector<std::string> a{s.dir.string(), "--headless", "--validate", "--out", out.string()};
  for (auto& x : args(s, 1, 1)) a.push_back(x);
  const auto r = run_viewer(a);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.err.find("did not fit"), std::string::npos) << r.err;
  const double psnr = psnr_rgb(read_png(out), reference(s, 1));
  std::printf("holes with one layer: PSNR %.2f dB (must be below 35)\n", psnr);
  EXPECT_LT(psnr, 35.0);
}

}  // namespace
