// The viewer's glTF loader reads only files inside the model's folder: the shared cases
// of tests/io/gltf_confinement_cases.inc, on real files (the same ones bake's reader faces).
#include "render/gltf_model.hpp"
#include "render/load_error.hpp"
#include "test_folder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string load_error(const fs::path& gltf) {
  try {
    render::load_gltf(gltf);
    return "";
  } catch (const render::LoadError& e) {
    return e.what();
  }
}

std::vector<fs::path> load_opened(const fs::path& gltf) {
  std::vector<fs::path> opened;
  render::load_gltf(gltf, &opened);
  return opened;
}

// What the loader says about how it read the file, and where the geometry ended up.
struct LoadedNotes {
  std::vector<std::string> notes;
  double max_x = 0;
};
LoadedNotes load_notes(const fs::path& gltf) {
  const render::Model m = render::load_gltf(gltf);
  return {m.warnings, m.bounds.max.x};
}

#include "../io/gltf_confinement_cases.inc"
#include "../io/gltf_validity_cases.inc"

}  // namespace
