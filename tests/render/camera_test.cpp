// The orbit camera convention of render/camera.hpp, and agreement between the GPU's matrices and the CPU
// references' ray/projection functions.
#include "render/camera.hpp"

#include <gtest/gtest.h>

namespace {

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

render::OrbitCamera camera(double az, double el, double dist) {
  render::OrbitCamera c;
  c.azimuth_deg = az;
  c.elevation_deg = el;
  c.distance = dist;
  c.target = glm::dvec3(1.0, 2.0, 3.0);
  return c;
}

TEST(Camera, EyeFollowsTheTeamConvention) {
  expect_near(camera(0, 0, 2).eye(), {1, 2, 5});
  expect_near(camera(90, 0, 2).eye(), {3, 2, 3});
  expect_near(camera(180, 0, 2).eye(), {1, 2, 1});
  expect_near(camera(0, 90, 2).eye(), {1, 4, 3});
  expect_near(camera(45, 30, 1).eye(),
              glm::dvec3(1, 2, 3) + glm::dvec3(std::cos(glm::radians(30.0)) * std::sin(glm::radians(45.0)),
                                               std::sin(glm::radians(30.0)),
                                               std::cos(glm::radians(30.0)) * std::cos(glm::radians(45.0))));
}

TEST(Camera, UpIsPlusYAndTargetIsAtTheCentre) {
  const render::OrbitCamera c = camera(30, 20, 4);
  EXPECT_GT(c.up().y, 0.0);
  const glm::dvec3 p = c.project(c.target, 200, 100);
  EXPECT_NEAR(p.x, 100.0, 1e-9);
  EXPECT_NEAR(p.y, 50.0, 1e-9);
  EXPECT_NEAR(p.z, 4.0, 1e-9);
  // A point above the target is above the centre of the image (smaller row).
  EXPECT_LT(c.project(c.target + glm::dvec3(0, 0.1, 0), 200, 100).y, 50.0);
}

TEST(Camera, RayAndProjectAreInverse) {
  const render::OrbitCamera c = camera(-70, 35, 3);
  for (double px : {0.5, 17.25, 99.5, 140.0})
    for (double py : {0.5, 44.0, 79.75}) {
      const render::Ray r = c.ray(px, py, 160, 80);
      const glm::dvec3 p = c.project(r.origin + 2.5 * r.direction, 160, 80);
      EXPECT_NEAR(p.x, px, 1e-9);
      EXPECT_NEAR(p.y, py, 1e-9);
    }
}

TEST(Camera, VulkanMatricesProjectLikeTheCpuReference) {
  const render::OrbitCamera c = camera(123, -15, 5);
  const int w = 320, h = 200;
  const glm::dmat4 clip = c.projection(double(w) / h, 0.5, 20.0) * c.view();
  double last_depth = -1.0;
  for (double t : {1.0, 3.0, 7.0, 15.0}) {
    const render::Ray r = c.ray(40.5, 150.5, w, h);
    const glm::dvec3 p = r.origin + t * r.direction;
    const glm::dvec4 q = clip * glm::dvec4(p, 1.0);
    const glm::dvec3 ndc = glm::dvec3(q) / q.w;
    // Vulkan: framebuffer x = (ndc.x + 1) w / 2, y = (ndc.y + 1) h / 2 (y down), depth in [0, 1].
    const glm::dvec3 cpu = c.project(p, w, h);
    EXPECT_NEAR((ndc.x + 1.0) * 0.5 * w, cpu.x, 1e-7);
    EXPECT_NEAR((ndc.y + 1.0) * 0.5 * h, cpu.y, 1e-7);
    EXPECT_GT(ndc.z, last_depth);
    EXPECT_GE(ndc.z, 0.0);
    EXPECT_LE(ndc.z, 1.0);
    last_depth = ndc.z;
  }
}

TEST(Camera, LookFromRecoversTheOrbit) {
  render::OrbitCamera c = camera(0, 0, 1);
  const render::OrbitCamera original = camera(-120, 40, 2.5);
  c.look_from(original.eye());
  EXPECT_NEAR(c.azimuth_deg, -120.0, 1e-9);
  EXPECT_NEAR(c.elevation_deg, 40.0, 1e-9);
  EXPECT_NEAR(c.distance, 2.5, 1e-12);
}

}  // namespace
