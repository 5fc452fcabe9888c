// The Dear ImGui panel: frame time, device, display mode, error overlay, each object's bake
// statistics (stats.json).
#pragma once

#include "render/renderer.hpp"
#include "render/view_scene.hpp"

#include <string>

namespace viewer {

struct PanelState {
  const render::ViewScene& scene;
  const render::Renderer& renderer;
  render::FrameView& view;
  double frame_ms = 0.0;  // median over recent frames
  long presented = 0;
  bool screenshot_requested = false;
  std::string last_screenshot;
};

void draw_panel(PanelState& state);

}  // namespace viewer
