// LDR-FLIP (flip.hpp): known cases, the paper's observer, monotonicity, and agreement with
// NVIDIA's implementation (flip-evaluator 1.7) on synthetic pairs that flip_reference_values.py
// builds from the same integer formulas.
#include "flip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace {

using reftest::Rgba8;

constexpr int kW = 64, kH = 48;  // not square, so a transposed filter would show

Rgba8 image(int w, int h, const std::function<void(int, int, std::uint8_t*)>& f) {
  Rgba8 img{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 4, 255)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) f(x, y, &img.pixels[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 4]);
  return img;
}

Rgba8 uniform(std::uint8_t r, std::uint8_t g, std::uint8_t b, int w = 32, int h = 32) {
  return image(w, h, [&](int, int, std::uint8_t* p) { p[0] = r, p[1] = g, p[2] = b; });
}

// The synthetic images of flip_reference_values.py, formula for formula.
std::uint32_t hash32(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = (x * 73856093u) ^ (y * 19349663u) ^ (seed * 83492791u);
  h ^= h >> 13;
  h *= 0x5BD1E995u;
  h ^= h >> 15;
  return h;
}

Rgba8 pattern() {
  return image(kW, kH, [](int x, int y, std::uint8_t* p) {
    p[0] = std::uint8_t(x * 255 / (kW - 1));
    p[1] = std::uint8_t(y * 255 / (kH - 1));
    p[2] = std::uint8_t((x + 2 * y) * 8 % 256);
  });
}

Rgba8 noisy(Rgba8 img, int amplitude, std::uint32_t seed) {
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) {
        std::uint8_t& v = img.pixels[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4 + std::size_t(c)];
        const int n = int(hash32(std::uint32_t(x), std::uint32_t(y), seed * 3 + std::uint32_t(c)) %
                          std::uint32_t(2 * amplitude + 1)) -
                      amplitude;
        v = std::uint8_t(std::clamp(int(v) + n, 0, 255));
      }
  return img;
}

Rgba8 bar(int x0, int x1) {
  return image(kW, kH, [&](int x, int, std::uint8_t* p) { p[0] = p[1] = p[2] = (x >= x0 && x < x1) ? 255 : 40; });
}

Rgba8 dot(int x0, int y0) {
  return image(kW, kH, [&](int x, int y, std::uint8_t* p) {
    p[0] = p[1] = p[2] = (x >= x0 && x < x0 + 2 && y >= y0 && y < y0 + 2) ? 255 : 0;
  });
}

Rgba8 swapped(Rgba8 img) {
  for (std::size_t p = 0; p < img.pixels.size(); p += 4) std::swap(img.pixels[p], img.pixels[p + 1]);
  return img;
}

TEST(Flip, ThePapersObserverSeesAbout67PixelsPerDegree) {
  // 0.7 m from a 0.7 m wide, 3840-pixel monitor: 3840 * pi / 180.
  EXPECT_NEAR(reftest::default_pixels_per_degree(), 67.0206, 1e-4);
  EXPECT_NEAR(reftest::pixels_per_degree(0.5, 1920, 0.6), 0.5 * 3200 * M_PI / 180.0, 1e-12);
}

TEST(Flip, IdenticalImagesGiveZero) {
  const Rgba8 a = noisy(pattern(), 30, 7);
  const reftest::FlipResult r = reftest::flip(a, a);
  EXPECT_EQ(r.mean, 0.0);
  EXPECT_EQ(*std::max_element(r.flip.values.begin(), r.flip.values.end()), 0.0f);
}

TEST(Flip, UniformColoursGiveTheColourErrorAlone) {
  // No edges or points anywhere: the feature error is 0 and FLIP is the colour error.
  const reftest::FlipResult bw = reftest::flip(uniform(0, 0, 0), uniform(255, 255, 255));
  for (std::size_t i = 0; i < bw.flip.values.size(); ++i) {
    EXPECT_LT(bw.feature.values[i], 1e-3f);
    EXPECT_NEAR(bw.flip.values[i], bw.color.values[i], 1e-4f);
  }
  // Black against white is not the largest colour error: HyAB^0.7 = 100^0.7 = 25.1 lies above
  // pc * cmax = 16.5 (cmax = 41.3, the distance between green and blue), so it maps to
  // 0.95 + 0.05 (25.1 - 16.5) / (41.3 - 16.5) = 0.9674, the value NVIDIA's tool gives.
  EXPECT_NEAR(bw.mean, 0.967395, 2e-5);
  // Green against blue is the normalising maximum: exactly 1.
  EXPECT_NEAR(reftest::mean_flip(uniform(0, 255, 0), uniform(0, 0, 255)), 1.0, 1e-6);
  // A small grey step stays on the lower, steeper part of the remapping.
  const double small = reftest::mean_flip(uniform(128, 128, 128), uniform(131, 131, 131));
  EXPECT_GT(small, 0.0);
  EXPECT_LT(small, 0.95);
}

TEST(Flip, ShiftingAnEdgeGivesFeatureError) {
  // A bright bar moved two pixels: feature error at its edges, nothing beyond the filters' reach
  // (feature detector radius 9 pixels at 67 ppd, colour filter radius 10).
  const reftest::FlipResult r = reftest::flip(bar(20, 28), bar(22, 30));
  const int y = kH / 2;
  float edge_feature = 0.0f;
  for (int x = 18; x <= 32; ++x) edge_feature = std::max(edge_feature, r.feature.at(x, y));
  EXPECT_GT(edge_feature, 0.5f);
  for (int x : {0, 5, 8, 42, 50, 63}) {
    EXPECT_LT(r.feature.at(x, y), 1e-3f) << x;
    EXPECT_EQ(r.color.at(x, y), 0.0f) << x;
    EXPECT_LT(r.flip.at(x, y), 1e-3f) << x;
  }
  // Features raise the error above the colour error alone where they differ.
  for (std::size_t i = 0; i < r.flip.values.size(); ++i) EXPECT_GE(r.flip.values[i] + 1e-6f, r.color.values[i]);
  EXPECT_GT(r.flip.at(21, y), r.color.at(21, y) + 0.05f);
  // The same edge not moved: nothing.
  EXPECT_EQ(reftest::mean_flip(bar(20, 28), bar(20, 28)), 0.0);
}

TEST(Flip, GrowsWithNoise) {
  const Rgba8 ref = pattern();
  double previous = 0.0;
  for (int amplitude : {2, 4, 8, 16, 32, 64}) {
    const double m = reftest::mean_flip(ref, noisy(ref, amplitude, 3));
    std::printf("noise amplitude %2d: mean FLIP %.4f\n", amplitude, m);
    EXPECT_GT(m, previous) << amplitude;
    previous = m;
  }
  EXPECT_LT(previous, 1.0);
}

TEST(Flip, IsSymmetricAndRejectsMismatchedSizes) {
  const Rgba8 a = pattern(), b = noisy(pattern(), 20, 9);
  EXPECT_DOUBLE_EQ(reftest::mean_flip(a, b), reftest::mean_flip(b, a));
  EXPECT_THROW(reftest::flip(a, uniform(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(reftest::flip(a, b, 0.0), std::invalid_argument);
}

TEST(Flip, MeanOverAMask) {
  const reftest::FlipResult r = reftest::flip(bar(20, 28), bar(22, 30));
  std::vector<std::uint8_t> left(r.flip.values.size(), 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < 8; ++x) left[std::size_t(y * kW + x)] = 1;
  EXPECT_LT(r.flip.mean(&left), 1e-3);
  EXPECT_GT(r.flip.mean(), 0.1);
  std::vector<std::uint8_t> none(r.flip.values.size(), 0);
  EXPECT_THROW(r.flip.mean(&none), std::invalid_argument);
}

// Values of NVIDIA's implementation, from flip_reference_values.py (flip-evaluator 1.7, which
// computes in 32-bit floats; this implementation filters in doubles): means agree to 1e-5 and
// pixels to 3e-4 (the largest difference seen, on dot-moved, was 1.1e-4).
struct ReferenceCase {
  const char* name;
  double ppd;  // 0: the default observer
  double mean;
  double values[8];
};
constexpr int kPixels[8][2] = {{0, 0}, {20, 10}, {31, 24}, {63, 47}, {21, 24}, {24, 20}, {40, 30}, {10, 40}};
constexpr ReferenceCase kReference[] = {
    {"noise-8", 0.0, 0.053165, {0.029334, 0.052420, 0.115777, 0.137856, 0.047871, 0.052748, 0.048802, 0.054715}},
    {"noise-40", 0.0, 0.179259, {0.174106, 0.127069, 0.239352, 0.467354, 0.130936, 0.125685, 0.110979, 0.258907}},
    {"bar-shift", 0.0, 0.159521, {0.000000, 0.944412, 0.694308, 0.000000, 0.825400, 0.136456, 0.000000, 0.000000}},
    {"dot-moved", 0.0, 0.013898, {0.000000, 0.000000, 0.362272, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000}},
    {"red-green-swap", 0.0, 0.737187, {0.009948, 0.385435, 0.185633, 0.059796, 0.687529, 0.242042, 0.085119, 0.978668}},
    {"noise-40-20ppd",
     20.0,
     0.403593,
     {0.032662, 0.231668, 0.486218, 0.637367, 0.565801, 0.463616, 0.523104, 0.319107}},
};

std::pair<Rgba8, Rgba8> synthetic_pair(const std::string& name) {
  if (name == "noise-8") return {pattern(), noisy(pattern(), 8, 1)};
  if (name == "noise-40" || name == "noise-40-20ppd") return {pattern(), noisy(pattern(), 40, 2)};
  if (name == "bar-shift") return {bar(20, 28), bar(22, 30)};
  if (name == "dot-moved") return {dot(30, 20), dot(33, 22)};
  if (name == "red-green-swap") return {pattern(), swapped(pattern())};
  throw std::invalid_argument(name);
}

TEST(Flip, MatchesNvidiasImplementation) {
  for (const ReferenceCase& c : kReference) {
    const auto [ref, test] = synthetic_pair(c.name);
    const reftest::FlipResult r = reftest::flip(ref, test, c.ppd > 0.0 ? c.ppd : reftest::default_pixels_per_degree());
    EXPECT_NEAR(r.mean, c.mean, 1e-5) << c.name;
    for (int i = 0; i < 8; ++i)
      EXPECT_NEAR(r.flip.at(kPixels[i][0], kPixels[i][1]), c.values[i], 3e-4)
          << c.name << " at (" << kPixels[i][0] << ", " << kPixels[i][1] << ")";
  }
}

TEST(Flip, HeatMapRunsFromBlackToPaleYellow) {
  reftest::FlipMap m{3, 1, {0.0f, 0.5f, 1.0f}};
  const Rgba8 h = reftest::flip_heat_map(m);
  ASSERT_EQ(h.pixels.size(), 12u);
  EXPECT_EQ(std::vector<int>(h.pixels.begin(), h.pixels.begin() + 4), (std::vector<int>{0, 0, 4, 255}));
  EXPECT_EQ(std::vector<int>(h.pixels.begin() + 4, h.pixels.begin() + 8), (std::vector<int>{188, 55, 84, 255}));
  EXPECT_EQ(std::vector<int>(h.pixels.begin() + 8, h.pixels.end()), (std::vector<int>{252, 255, 164, 255}));
}

}  // namespace
