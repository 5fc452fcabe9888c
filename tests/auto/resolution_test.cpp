// The resolution cap of `bake auto` (auto_resolution.hpp) against the pixel-size formula worked
// out by hand for a sphere far from the camera, and the light field's resolutions
// (lightfield_resolution.hpp): one image-plane sample per pixel, within the memory budget.
#include <gtest/gtest.h>

#include <cmath>

#include "../bench/bake/bench_common.hpp"
#include "auto/auto_resolution.hpp"
#include "auto/lightfield_resolution.hpp"

namespace bake {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A camera that stays 20..40 from the origin, 1280 x 720, 45 degrees.
io::Camera far_camera() {
  io::Camera camera;
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 45;
  camera.distance = std::array<double, 2>{20, 40};
  camera.viewport = std::array<std::int64_t, 2>{1280, 720};
  return camera;
}

TEST(AutoResolution, NextPowerOfTwo) {
  EXPECT_EQ(next_power_of_two(1.0), 1);
  EXPECT_EQ(next_power_of_two(1.5), 2);
  EXPECT_EQ(next_power_of_two(256.0), 256);
  EXPECT_EQ(next_power_of_two(257.0), 512);
}

TEST(AutoResolution, AFarSphereNeedsOnlyTheTexelsItsClosestViewResolves) {
  // The unit sphere (radius 1, s around the equator, t pole to pole) at the target; the eye
  // stays 20..40 away: the closest surface point is 19 away.
  const BakeObject o = bench::object("sphere", "matte");
  const io::Camera camera = far_camera();
  const ResolutionCap cap = resolution_cap(o, camera);
  ASSERT_TRUE(cap.applies) << cap.reason;
  // Closest distance: 20 - 1, less the tessellation's longest edge (a small margin).
  EXPECT_LT(cap.closest_distance, 19.0);
  EXPECT_GT(cap.closest_distance, 18.5);
  const double pixel = 2 * cap.closest_distance * std::tan(22.5 * kPi / 180) / 720;
  EXPECT_NEAR(cap.pixel_size, pixel, 1e-12);
  // |dP/ds| = 2 pi r on the equator, |dP/dt| = pi r (chords of 32 segments per chart: within 1 %).
  EXPECT_NEAR(cap.world_per_s, 2 * kPi, 0.01 * 2 * kPi);
  EXPECT_NEAR(cap.world_per_t, kPi, 0.01 * kPi);
  // pixel = 2 * 18.97 * tan(22.5 deg) / 720 = 0.0218: 2 pi / pixel = 288 texels around -> 512;
  // pi / pixel = 144 from pole to pole -> 256.
  EXPECT_EQ(cap.width, next_power_of_two(cap.world_per_s / pixel));
  EXPECT_EQ(cap.width, 512);
  EXPECT_EQ(cap.height, 256);
}

TEST(AutoResolution, NoCapWhereTheCameraCanReachTheObjectOrTheSceneSaysNothing) {
  const BakeObject o = bench::object("plane", "matte");
  io::Camera camera;
  EXPECT_FALSE(resolution_cap(o, camera).applies);  // no distance range, no viewport
  camera.distance = std::array<double, 2>{0.5, 10};
  camera.viewport = std::array<std::int64_t, 2>{1280, 720};
  const ResolutionCap cap = resolution_cap(o, camera);
  EXPECT_FALSE(cap.applies);
  EXPECT_NE(cap.reason.find("no cap"), std::string::npos) << cap.reason;
}

// The far unit sphere again: its padded box is 2 (1 + 2e-3 sqrt(3)) wide; a slab's image window
// spans the box's width plus its depth, about 4.014. One sample per pixel of 0.0218: 185 nodes.
TEST(LightFieldResolution, OneImageSamplePerPixelOfTheClosestCamera) {
  const BakeObject o = bench::object("sphere", "matte");
  const io::Camera camera = far_camera();
  const ResolutionCap cap = resolution_cap(o, camera);
  LightFieldResolutionSettings s;
  s.budget_bytes = 1ull << 40;  // no budget
  const LightFieldResolution r = light_field_resolution(o, cap, s);
  const double window = 4.0 * (1.0 + 2e-3 * std::sqrt(3.0));  // 2 (half width + half depth) of the padded box
  EXPECT_NEAR(double(r.resolvable), std::ceil(window / cap.pixel_size) + 1, 2.0) << r.reason;
  EXPECT_EQ(r.image[0], r.resolvable);
  EXPECT_EQ(r.image[1], r.resolvable);
  EXPECT_EQ(r.camera, s.camera);
  EXPECT_FALSE(r.budget_binds);
  EXPECT_EQ(r.gpu_bytes, 6ull * 16 * 16 * r.image[0] * r.image[1] * (8 + 2));
  // The size asked for wins over the camera's.
  s.image = {64, 48};
  EXPECT_EQ(light_field_resolution(o, cap, s).image, (std::array<int, 2>{64, 48}));
  // A scene without a viewport: the default image plane.
  EXPECT_EQ(light_field_resolution(o, resolution_cap(o, io::Camera{}), LightFieldResolutionSettings{}).image,
            (std::array<int, 2>{64, 64}));
}

// The budget thins the camera plane to 8 first, then the image plane, and the result fits it.
TEST(LightFieldResolution, TheBudgetThinsTheCameraPlaneFirstThenTheImagePlane) {
  const BakeObject o = bench::object("sphere", "matte");
  const io::Camera camera = far_camera();
  const ResolutionCap cap = resolution_cap(o, camera);
  LightFieldResolutionSettings s;
  s.budget_bytes = 1ull << 40;
  const int resolvable = light_field_resolution(o, cap, s).image[0];
  // Room for 8 x 8 camera samples at the full image plane, not for 16 x 16.
  s.budget_bytes = 6ull * 8 * 8 * resolvable * resolvable * 10 + 1000;
  LightFieldResolution r = light_field_resolution(o, cap, s);
  EXPECT_TRUE(r.budget_binds);
  EXPECT_EQ(r.camera, (std::array<int, 2>{8, 8}));
  EXPECT_EQ(r.image[0], resolvable);
  EXPECT_LE(r.gpu_bytes, s.budget_bytes);
  EXPECT_NE(r.reason.find("thinned to the budget"), std::string::npos) << r.reason;
  // A quarter of that: the camera plane stays at 8, the image plane halves (about).
  s.budget_bytes /= 4;
  r = light_field_resolution(o, cap, s);
  EXPECT_EQ(r.camera, (std::array<int, 2>{8, 8}));
  EXPECT_LE(r.gpu_bytes, s.budget_bytes);
  EXPECT_NEAR(r.image[0], resolvable / 2, 2);
}

}  // namespace
}  // namespace bake
