// The image comparison itself: PSNR values it must give, masks and IoU, failure images.
#include "image_compare.hpp"
#include "test_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

reftest::Rgba8 flat(int w, int h, std::uint8_t v, std::uint8_t a = 255) {
  reftest::Rgba8 img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4, v)};
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = a;
  return img;
}

TEST(ImageCompare, PsnrOfKnownDifferences) {
  const auto a = flat(8, 8, 100);
  EXPECT_TRUE(std::isinf(reftest::psnr_rgb(a, a)));
  EXPECT_NEAR(reftest::psnr_rgb(a, flat(8, 8, 101)), 20.0 * std::log10(255.0), 1e-9);
  EXPECT_NEAR(reftest::psnr_rgb(a, flat(8, 8, 110)), 20.0 * std::log10(255.0 / 10.0), 1e-9);
  // Alpha is not part of the RGB comparison.
  EXPECT_TRUE(std::isinf(reftest::psnr_rgb(a, flat(8, 8, 100, 0))));
  std::vector<std::uint8_t> none(64, 0);
  EXPECT_THROW(reftest::psnr_rgb(a, a, &none), std::invalid_argument);
}

TEST(ImageCompare, IouOfMasks) {
  std::vector<std::uint8_t> a{1, 1, 0, 0}, b{1, 0, 1, 0}, empty{0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(reftest::iou(a, a), 1.0);
  EXPECT_DOUBLE_EQ(reftest::iou(a, b), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(reftest::iou(empty, empty), 1.0);
  EXPECT_DOUBLE_EQ(reftest::iou(a, empty), 0.0);
  EXPECT_EQ(reftest::alpha_mask(flat(2, 2, 0, 128)), std::vector<std::uint8_t>(4, 1));
  EXPECT_EQ(reftest::alpha_mask(flat(2, 2, 0, 127)), std::vector<std::uint8_t>(4, 0));
}

TEST(ImageCompare, FailureImagesAreWritten) {
  const auto dir = reftest::write_failure_images("self-test", flat(4, 4, 10), flat(4, 4, 20));
  EXPECT_EQ(dir, test_support::test_case_folder());
  for (const char* suffix : {"-actual.png", "-reference.png", "-difference.png", "-flip.png"}) {
    const auto path = dir / (std::string("self-test") + suffix);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
  }
  const auto diff = reftest::read_png(dir / "self-test-difference.png");
  EXPECT_EQ(int(diff.pixels[0]), 40);
  // Flat grey 10 against 20: a small colour error, low on the heat map (dark purple).
  const auto heat = reftest::read_png(dir / "self-test-flip.png");
  EXPECT_GT(int(heat.pixels[2]), 4);
  EXPECT_LT(int(heat.pixels[0]), 87);
}

TEST(ImageCompare, FlipAssertionPassesAndFails) {
  const auto a = flat(16, 16, 100), b = flat(16, 16, 104);
  double m = -1.0;
  EXPECT_TRUE(reftest::flip_at_most("flip-pass", a, a, 0.0, &m));
  EXPECT_EQ(m, 0.0);
  const ::testing::AssertionResult failed = reftest::flip_at_most("flip-fail", a, b, 0.01, &m);
  EXPECT_FALSE(failed);
  EXPECT_GT(m, 0.01);
  // The images are in the test case's own folder, and the failure message says where.
  const auto dir = test_support::test_case_folder();
  EXPECT_TRUE(std::filesystem::exists(dir / "flip-fail-flip.png"));
  EXPECT_NE(std::string(failed.message()).find(dir.string()), std::string::npos) << failed.message();
}

}  // namespace
