// viewer <scene.json | bake output folder | model.gltf/.glb> [--headless ...]
// Exit status: 0 success, 1 bad input or command line, 2 Vulkan or window failure,
// 3 validation messages (with --validate), 4 a requested screenshot was not saved.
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
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viewer: error: %s\n", render::LoadError::one_line(e.what()).c_str());
    return 2;
  }
}
