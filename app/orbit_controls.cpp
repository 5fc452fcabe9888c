#include "orbit_controls.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

void OrbitControls::move(render::OrbitCamera& cam, double x, double y, int height) const {
  if (!dragging_) return;
  const double dx = x - last_x_, dy = y - last_y_;
  if (panning_) {
    // One pixel moves the target by the world size of a pixel at the target's distance, so the
    // point under the cursor stays under it.
    const double pixel = 2.0 * cam.distance * std::tan(glm::radians(cam.fov_y_deg) * 0.5) / std::max(height, 1);
    cam.target += (-dx * pixel) * cam.right() + (dy * pixel) * cam.up();
  } else {
    constexpr double kDegreesPerPixel = 0.4;
    cam.azimuth_deg -= dx * kDegreesPerPixel;
    cam.elevation_deg = std::clamp(cam.elevation_deg + dy * kDegreesPerPixel, -render::OrbitCamera::kMaxElevationDeg,
                                   render::OrbitCamera::kMaxElevationDeg);
  }
}

void OrbitControls::zoom(render::OrbitCamera& cam, double steps) {
  cam.distance = std::max(cam.distance * std::pow(0.9, steps), 1e-4);
}

}  // namespace viewer
