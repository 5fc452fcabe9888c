// The resolution cap of `bake auto` (auto_resolution.hpp) against the pixel-size formula worked
// out by hand for a sphere far from the camera.
#include <gtest/gtest.h>

#include <cmath>

#include "../bench/bake/bench_common.hpp"
#include "auto/auto_resolution.hpp"

namespace bake {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
  io::Camera camera;
  camera.target = {0, 0, 0};
  camera.fov_y_deg = 45;
  camera.distance = std::array<double, 2>{20, 40};
  camera.viewport = std::array<std::int64_t, 2>{1280, 720};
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

}  // namespace
}  // namespace bake
