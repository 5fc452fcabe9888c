// viewer <scene.json | bake output folder | model.gltf/.glb> [--headless ...]
// Exit status, as bake's: 0 success, 2 bad input or command line, 1 a failure while running
// (Vulkan, the window), 3 the result is not acceptable (validation messages with --validate).
#include "headless.hpp"
#include "viewer_options.hpp"
#include "window_app.hpp"

#include "render/load_error.hpp"
#include "render/view_scene.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = viewer::parse_options(argc, argv, exit_code);
  if (!options) return exit_code;
  try {
    const render::ViewScene scene = render::load_view_scene(options->input, options->bake_dir);
    return options->headless ? viewer::run_headless(scene, *options) : viewer::run_window(scene, *options);
  } catch (const render::LoadError& e) {
    std::fprintf(stderr, "viewer: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viewer: error: %s\n", render::LoadError::one_line(e.what()).c_str());
    return 1;
  }
}
