// The pieces the image tests rely on: the mip chain shared with the GPU, the reference sampler,
// the ray caster and the coverage rasteriser (checked against each other).
#include "cpu_raster.hpp"
#include "cpu_reference.hpp"
#include "image_compare.hpp"
#include "test_scenes.hpp"

#include "render/image.hpp"

#include <gtest/gtest.h>

namespace {

using reftest::RefTexture;

render::Image ramp(int w, int h) {
  render::Image img{w, h, 4, std::vector<float>(std::size_t(w) * h * 4)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) img.at(x, y, c) = float(x + 10 * y + 100 * c) / 1000.0f;
  return img;
}

TEST(MipChain, LevelsAreTwoByTwoAveragesDownToOneTexel) {
  const auto levels = render::build_mip_chain(ramp(4, 4), render::ColorEncoding::Linear);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[1].width, 2);
  EXPECT_NEAR(levels[1].at(1, 0, 0), (2 + 3 + 12 + 13) / 4000.0f, 1e-6f);
  EXPECT_NEAR(levels[2].at(0, 0, 2), (0 + 3 + 30 + 33) / 4000.0f + 0.2f, 1e-6f);
  const auto odd = render::build_mip_chain(ramp(5, 3), render::ColorEncoding::Linear);
  ASSERT_EQ(odd.size(), 3u);
  EXPECT_EQ(odd[1].width, 2);
  EXPECT_EQ(odd[1].height, 1);
  EXPECT_EQ(odd[2].width, 1);
}

TEST(MipChain, SrgbLevelsAverageLight) {
  render::Image img{2, 1, 4, {0, 0, 0, 1, 1, 1, 1, 1}};  // black and white, sRGB-encoded
  const auto levels = render::build_mip_chain(img, render::ColorEncoding::Srgb);
  // Half the light, encoded: not 0.5.
  EXPECT_NEAR(levels[1].at(0, 0, 0), render::linear_to_srgb(0.5f), 1e-5f);
  EXPECT_NEAR(levels[1].at(0, 0, 3), 1.0f, 1e-6f);
}

TEST(RefTexture, BilinearHitsTexelCentresAndWraps) {
  RefTexture t;
  t.levels = {ramp(4, 2)};
  const glm::dvec4 centre = t.bilinear(0, {(1 + 0.5) / 4, (1 + 0.5) / 2});
  EXPECT_NEAR(centre.r, (1 + 10) / 1000.0, 1e-6);
  const glm::dvec4 between = t.bilinear(0, {2.0 / 4, 0.5 / 2});  // halfway between texels 1 and 2 of row 0
  EXPECT_NEAR(between.r, 1.5 / 1000.0, 1e-6);
  const glm::dvec4 seam = t.bilinear(0, {0.0, 0.5 / 2});  // repeat: halfway between texel 3 and texel 0
  EXPECT_NEAR(seam.r, 1.5 / 1000.0, 1e-6);
  t.wrap_s = render::Wrap::ClampToEdge;
  EXPECT_NEAR(t.bilinear(0, {0.0, 0.5 / 2}).r, 0.0, 1e-6);
}

TEST(RayCaster, FindsBothSidesOfASphereAndCullsBackFaces) {
  const auto mesh = reftest::uv_sphere(48, 24, 1.0f);
  const render::Ray ray{{0.01, 0.02, 5.0}, {0.0, 0.0, -1.0}};
  const reftest::RayCaster both(reftest::triangles_of(mesh, true));
  const auto hits = both.hits(ray);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, 4.0, 0.01);
  EXPECT_NEAR(hits[1].t, 6.0, 0.01);
  EXPECT_TRUE(hits[0].front);
  EXPECT_FALSE(hits[1].front);
  const reftest::RayCaster front(reftest::triangles_of(mesh, false));
  EXPECT_EQ(front.hits(ray).size(), 1u);
}

// Two independent ways of finding what covers each pixel centre must agree.
TEST(CoverageRaster, AgreesWithTheRayCaster) {
  const auto tris = reftest::triangles_of(reftest::uv_sphere(32, 16, 1.0f), false, {0.3, -0.2, 0.1});
  render::OrbitCamera cam;
  cam.azimuth_deg = 40;
  cam.elevation_deg = 25;
  cam.distance = 3.5;
  const int w = 96, h = 64;
  const auto raster = reftest::rasterize_coverage(tris, cam, w, h);
  const reftest::RayCaster caster(tris);
  std::vector<std::uint8_t> cast(raster.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      cast[std::size_t(y) * w + x] = caster.hits(cam.ray(x + 0.5, y + 0.5, w, h)).empty() ? 0 : 1;
  EXPECT_GT(reftest::count(raster), 500u);
  EXPECT_GE(reftest::iou(raster, cast), 0.995);
}

TEST(Reference, FlatTextureGivesItsColourAndBackgroundAround) {
  auto mesh = reftest::uv_sphere(24, 12, 0.5f);
  RefTexture tex;
  tex.levels =
      render::build_mip_chain(render::Image{1, 1, 4, {0.25f, 0.5f, 0.125f, 1.0f}}, render::ColorEncoding::Linear);
  reftest::ReferenceOptions o;
  o.width = o.height = 32;
  o.camera.distance = 3.0;
  o.background = {1.0, 0.0, 0.0, 1.0};
  const reftest::RayCaster caster(reftest::triangles_of(mesh, false));
  const render::Image img = reftest::render_reference(caster, tex, o);
  EXPECT_NEAR(img.at(16, 16, 1), 0.5f, 1e-6f);
  EXPECT_NEAR(img.at(0, 0, 0), 1.0f, 1e-6f);
  const auto bytes = reftest::encode_like_viewer(img);
  EXPECT_EQ(int(bytes[(16 * 32 + 16) * 4 + 1]), int(std::lround(render::linear_to_srgb(0.5f) * 255)));
}

}  // namespace
