// The windowed viewer: GLFW window, orbit camera, keys, the ImGui panel, screenshots.
#pragma once

#include "viewer_options.hpp"

#include "render/view_scene.hpp"

namespace viewer {

// Returns the process exit status.
int run_window(const render::ViewScene& scene, const Options& options);

}  // namespace viewer
