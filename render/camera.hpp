// The viewer's orbit camera, GLM only so that the
// Vulkan renderer and the CPU references in tests use exactly the same view and projection.
//
//   eye = target + distance * (cos(el) sin(az), sin(el), cos(el) cos(az)),  up = +Y
//
// Projection: right-handed view space, Vulkan clip space (x right, y down, depth in [0, 1]). Pixel
// (x, y) has its centre at (x + 0.5, y + 0.5) with y = 0 the top row of the image.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace render {

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit length
};

struct OrbitCamera {
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  double distance = 1.0;
  glm::dvec3 target{0.0};
  double fov_y_deg = 45.0;

  // Elevations of +-90 degrees make the +Y up vector parallel to the view direction; interactive
  // rotation stops just short of them.
  static constexpr double kMaxElevationDeg = 89.9;

  glm::dvec3 eye() const {
    const double az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
    return target + distance * glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  }

  // Orthonormal camera frame: forward points from the eye to the target.
  glm::dvec3 forward() const { return glm::normalize(target - eye()); }
  glm::dvec3 right() const { return glm::normalize(glm::cross(forward(), glm::dvec3(0, 1, 0))); }
  glm::dvec3 up() const { return glm::cross(right(), forward()); }

  glm::dmat4 view() const { return glm::lookAtRH(eye(), target, glm::dvec3(0, 1, 0)); }

  // Perspective into Vulkan clip space: depth 0 at the near plane, 1 at the far plane, and the
  // y axis flipped so that world +Y points to the top row of the image.
  glm::dmat4 projection(double aspect, double near_plane, double far_plane) const {
    glm::dmat4 p = glm::perspectiveRH_ZO(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
    p[1][1] = -p[1][1];
    return p;
  }

  // Near and far planes that enclose a bounding sphere (centre, radius) with some slack, keeping
  // the near plane in front of the eye.
  void clip_planes(const glm::dvec3& centre, double radius, double& near_plane, double& far_plane) const {
    const double d = glm::length(centre - eye());
    radius = std::max(radius, 1e-6);
    far_plane = d + 1.5 * radius;
    near_plane = std::max(d - 1.5 * radius, far_plane * 1e-4);
  }

  // The ray through a point of the image plane given in continuous pixel coordinates (pixel
  // centres at half-integers), for an image of width x height pixels.
  Ray ray(double px, double py, int width, int height) const {
    const double tan_half = std::tan(glm::radians(fov_y_deg) * 0.5);
    const double aspect = double(width) / double(height);
    const double ndc_x = 2.0 * px / width - 1.0;
    const double ndc_y = 2.0 * py / height - 1.0;  // +1 at the bottom row
    const glm::dvec3 d = forward() + (ndc_x * tan_half * aspect) * right() - (ndc_y * tan_half) * up();
    return {eye(), glm::normalize(d)};
  }

  // Projects a world point to continuous pixel coordinates (x, y) and view-space depth along the
  // forward axis (z; positive in front of the camera).
  glm::dvec3 project(const glm::dvec3& p, int width, int height) const {
    const double tan_half = std::tan(glm::radians(fov_y_deg) * 0.5);
    const double aspect = double(width) / double(height);
    const glm::dvec3 rel = p - eye();
    const double z = glm::dot(rel, forward());
    const double ndc_x = glm::dot(rel, right()) / (z * tan_half * aspect);
    const double ndc_y = -glm::dot(rel, up()) / (z * tan_half);
    return {(ndc_x + 1.0) * 0.5 * width, (ndc_y + 1.0) * 0.5 * height, z};
  }

  // Sets azimuth, elevation and distance so that the camera sits at `eye_position`.
  void look_from(const glm::dvec3& eye_position) {
    const glm::dvec3 rel = eye_position - target;
    distance = std::max(glm::length(rel), 1e-9);
    elevation_deg = glm::degrees(std::asin(std::clamp(rel.y / distance, -1.0, 1.0)));
    azimuth_deg = glm::degrees(std::atan2(rel.x, rel.z));
  }
};

}  // namespace render
