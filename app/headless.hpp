// `viewer --headless`: render offscreen, write the PNG, report frame times.
#pragma once

#include "viewer_options.hpp"

#include "render/view_scene.hpp"

namespace viewer {

// Returns the process exit status.
int run_headless(const render::ViewScene& scene, const Options& options);

}  // namespace viewer
