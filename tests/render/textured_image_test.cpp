// A baked texture on a mesh, rendered by the viewer headless on
// lavapipe, matches the CPU ray-cast reference of the same camera. Until `bake texture` exists the
// model is a UV sphere written here with a procedural value.exr in a bake output folder.
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

constexpr double kMinPsnr = 35.0;  // the threshold

struct SphereScene {
  fs::path dir;
  TestMesh mesh;
  RefTexture texture;
  render::OrbitCamera camera;
};

SphereScene sphere_scene(const std::string& name, Indices indices = Indices::U16, int segments = 64, int rings = 32) {
  SphereScene s;
  s.dir = fresh_dir(name);
  s.mesh = uv_sphere(segments, rings, 1.0f);
  BakeObject o;
  o.name = "ball";
  o.mesh = s.mesh;
  o.value = test_pattern(256, 128);
  o.error = error_pattern(256, 128);
  o.gltf.indices = indices;
  write_bake_folder(s.dir, {o});
  s.texture.levels = render::build_mip_chain(o.value, render::ColorEncoding::Linear);
  s.camera.azimuth_deg = 30;
  s.camera.elevation_deg = 20;
  s.camera.distance = 3.2;
  return s;
}

Rgba8 reference(const SphereScene& s, const render::OrbitCamera& camera, int samples, int size = 256) {
  ReferenceOptions o;
  o.width = o.height = size;
  o.camera = camera;
  o.samples = samples;
  o.background = {0.05, 0.05, 0.06, 1.0};
  const RayCaster caster(triangles_of(s.mesh, false));
  return Rgba8{size, size, encode_like_viewer(render_reference(caster, s.texture, o))};
}

std::vector<std::string> args(const SphereScene& s, int samples) {
  auto a = camera_args(s.camera);
  a.insert(a.end(), {"--width", "256", "--height", "256", "--samples", std::to_string(samples), "--background",
                     "0.05,0.05,0.06,1"});
  return a;
}

class TexturedSphere : public ::testing::TestWithParam<int> {};

TEST_P(TexturedSphere, MatchesTheCpuReference) {
  const int samples = GetParam();
  const SphereScene s = sphere_scene("textured-sphere-" + std::to_string(samples));
  const Rgba8 actual = headless(s.dir, s.dir / "shot.png", args(s, samples));
  ASSERT_EQ(actual.width, 256);
  const Rgba8 ref = reference(s, s.camera, samples);
  EXPECT_TRUE(psnr_at_least("textured-sphere-msaa" + std::to_string(samples), actual, ref, kMinPsnr));

  // The comparison can fail: the same reference three degrees off is far below the threshold.
  render::OrbitCamera turned = s.camera;
  turned.azimuth_deg += 3.0;
  EXPECT_LT(psnr_rgb(actual, reference(s, turned, samples)), kMinPsnr);
}

INSTANTIATE_TEST_SUITE_P(Samples, TexturedSphere, ::testing::Values(1, 4));

TEST(TexturedImage, EveryIndexTypeRendersTheSameImage) {
  std::vector<Rgba8> images;
  for (auto [type, name] : {std::pair{Indices::U8, "u8"}, std::pair{Indices::U16, "u16"},
                            std::pair{Indices::U32, "u32"}, std::pair{Indices::None, "none"}}) {
    const SphereScene s = sphere_scene(std::string("index-") + name, type, 12, 8);
    images.push_back(headless(s.dir, s.dir / "shot.png", args(s, 1)));
    ASSERT_EQ(images.back().width, 256) << name;
    EXPECT_TRUE(psnr_at_least(std::string("index-") + name, images.back(), reference(s, s.camera, 1), kMinPsnr));
  }
  for (std::size_t i = 1; i < images.size(); ++i) EXPECT_GT(psnr_rgb(images[0], images[i]), 50.0);
}

TEST(TexturedImage, GltfModeShowsThePreviewThroughTheModelsMaterial) {
  const SphereScene s = sphere_scene("gltf-mode");
  auto a = args(s, 1);
  a.insert(a.end(), {"--mode", "gltf"});
  const Rgba8 actual = headless(s.dir, s.dir / "shot.png", a);
  // The reference samples preview.png as the GPU does: 8-bit sRGB levels, decoded before filtering.
  const render::Image preview = render::read_image(s.dir / "ball" / "texture" / "preview.png", 4);
  SphereScene srgb = s;
  srgb.texture.levels.clear();
  for (render::Image level : render::build_mip_chain(preview, render::ColorEncoding::Srgb)) {
    for (std::size_t i = 0; i < level.pixels.size(); ++i) {
      const float q = std::round(level.pixels[i] * 255.0f) / 255.0f;
      level.pixels[i] = i % 4 == 3 ? q : render::srgb_to_linear(q);
    }
    srgb.texture.levels.push_back(level);
  }
  EXPECT_TRUE(psnr_at_least("gltf-mode", actual, reference(srgb, s.camera, 1), kMinPsnr));
}

TEST(TexturedImage, ErrorOverlayShowsTheErrorMapAsAHeatMap) {
  SphereScene s = sphere_scene("overlay");
  s.camera.elevation_deg = -30.0;  // from below: the large errors are on the lower half
  auto a = args(s, 1);
  a.push_back("--overlay");
  const Rgba8 img = headless(s.dir, s.dir / "shot.png", a);
  ASSERT_EQ(img.width, 256);
  // Classify pixels by the texture coordinate the reference ray hits: error 0 (t < 0.5) is black;
  // t above 0.88 has errors above 2^-2.9, the top quarter of the default log scale: orange to
  // pale yellow.
  const RayCaster caster(triangles_of(s.mesh, false));
  int dark = 0, bright = 0, checked_dark = 0, checked_bright = 0;
  for (int y = 0; y < 256; y += 3)
    for (int x = 0; x < 256; x += 3) {
      const render::Ray ray = s.camera.ray(x + 0.5, y + 0.5, 256, 256);
      const auto hits = caster.hits(ray);
      if (hits.empty()) continue;
      const glm::dvec3 p = ray.origin + hits[0].t * ray.direction;
      // t from the position on the unit sphere (uv_sphere: t = polar angle / pi).
      const double t = std::acos(std::clamp(p.y / glm::length(p), -1.0, 1.0)) / M_PI;
      const std::uint8_t* px = &img.pixels[(std::size_t(y) * 256 + x) * 4];
      if (t > 0.1 && t < 0.45) {
        ++checked_dark;
        dark += (px[0] < 20 && px[1] < 20 && px[2] < 20) ? 1 : 0;
      } else if (t > 0.88 && t < 0.98) {
        ++checked_bright;
        bright += (px[0] > 200 && px[1] > 130 && px[2] < 200) ? 1 : 0;
      }
    }
  ASSERT_GT(checked_dark, 50);
  ASSERT_GT(checked_bright, 10);
  EXPECT_GE(dark, checked_dark * 95 / 100);
  EXPECT_GE(bright, checked_bright * 90 / 100);
}

}  // namespace
