// The first view of a scene: camera (from --camera, the manifest, or framing the bounding box),
// display modes and background. Shared by headless and windowed runs so both show the same thing.
#pragma once

#include "viewer_options.hpp"

#include "render/renderer.hpp"
#include "render/view_scene.hpp"

namespace viewer {

// The camera the viewer starts with (and returns to on reset).
render::OrbitCamera initial_camera(const render::ViewScene& scene, const Options& options);

// Throws render::LoadError for an unknown --mode.
render::FrameView initial_view(const render::ViewScene& scene, const render::Renderer& renderer,
                               const Options& options);

// Per object, `mode` if the renderer can show the object that way, else its load-time mode.
std::vector<render::DisplayMode> modes_for(const render::Renderer& renderer, std::size_t objects,
                                           render::DisplayMode mode);

}  // namespace viewer
