// Mouse input to orbit camera: drag rotates, scroll zooms, Shift/Ctrl+drag (or the middle or
// right button) pans the target in the view plane.
#pragma once

#include "render/camera.hpp"

namespace viewer {

class OrbitControls {
 public:
  void press(bool pan, double x, double y) {
    dragging_ = true;
    panning_ = pan;
    last_x_ = x;
    last_y_ = y;
  }
  void release() { dragging_ = false; }
  bool dragging() const { return dragging_; }

  // Cursor moved to (x, y) pixels in a window `height` pixels tall.
  void move(render::OrbitCamera& cam, double x, double y, int height) const;
  // Scroll by `steps` (positive: closer).
  static void zoom(render::OrbitCamera& cam, double steps);

  void track(double x, double y) {
    last_x_ = x;
    last_y_ = y;
  }

 private:
  bool dragging_ = false;
  bool panning_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace viewer
