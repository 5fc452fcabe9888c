// bake's glTF reader (bake texture --model X.gltf) reads only files inside the model's folder
// and checks what it reads: the shared cases of tests/io/gltf_confinement_cases.inc, on real files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "surface/gltf_io.hpp"
#include "test_folder.hpp"

namespace {

namespace fs = std::filesystem;

std::string load_error(const fs::path& gltf) {
  try {
    surface::load_gltf_mesh(gltf.string());
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

std::vector<fs::path> load_opened(const fs::path& gltf) {
  std::vector<fs::path> opened;
  surface::load_gltf_mesh(gltf.string(), &opened);
  return opened;
}

// What the loader says about how it read the file, and where the geometry ended up.
struct LoadedNotes {
  std::vector<std::string> notes;
  double max_x = 0;
};
LoadedNotes load_notes(const fs::path& gltf) {
  LoadedNotes r;
  const surface::TriangleMesh mesh = surface::load_gltf_mesh(gltf.string(), nullptr, &r.notes);
  r.max_x = -1e300;
  for (const auto& p : mesh.positions) r.max_x = std::max(r.max_x, p.x);
  return r;
}

#include "../io/gltf_confinement_cases.inc"
#include "../io/gltf_validity_cases.inc"

}  // namespace
