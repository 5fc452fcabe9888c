#include "fuzz_entries.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/json_io.hpp"
#include "io/scene.hpp"
#include "render/gltf_model.hpp"
#include "render/load_error.hpp"
#include "surface/gltf_io.hpp"

// LeakSanitizer: OpenImageIO 2.4 leaks a message string when libpng reports a corrupt PNG (libpng
// unwinds with longjmp over OIIO's frames; found by fuzz_gltf on a data-URI image, kept in
// regressions/gltf/). Not ours to fix: ignore leaks allocated inside OIIO, in the fuzzers and in the
// sanitised replay alike. (A weak hook: unused without LeakSanitizer.)
extern "C" const char* __lsan_default_suppressions() { return "leak:libOpenImageIO\n"; }

namespace shadebake::fuzz {

namespace {

// One scratch file per process and extension, in a folder of its own, so that relative URIs in a
// fuzzed glTF resolve inside it (and parallel fuzzers or tests never share a file).
std::filesystem::path scratchFile(const char* extension) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("shadebake-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir / (std::string("input") + extension);
}

std::filesystem::path writeInput(const std::uint8_t* data, std::size_t size, const char* extension) {
  const std::filesystem::path p = scratchFile(extension);
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                              static_cast<std::streamsize>(size));
  return p;
}

}  // namespace

Outcome loadGltf(const std::uint8_t* data, std::size_t size) {
  const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  const std::filesystem::path p = writeInput(data, size, glb ? ".glb" : ".gltf");
  Outcome o;
  o.loaded = true;
  // Keeps the first rejection, unless a later one is not clean (then that one, to be reported).
  auto rejected = [&o](const std::string& message) {
    if (o.loaded || (cleanMessage(o.message) && !cleanMessage(message))) o.message = message;
    o.loaded = false;
  };
  try {
    (void)surface::load_gltf_mesh(p.string());
  } catch (const std::runtime_error& e) {  // the documented error of the bake loader
    rejected(e.what());
  }
  try {
    (void)render::load_gltf(p);
  } catch (const render::LoadError& e) {  // the documented error of the viewer's loader
    rejected(e.what());
  }
  return o;
}

Outcome loadScene(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = writeInput(data, size, ".json");
  Outcome o;
  try {
    (void)bake::io::readScene(p);
    o.loaded = true;
  } catch (const bake::io::InputError& e) {  // the documented error of the scene reader
    o.message = e.what();
  }
  return o;
}

}  // namespace shadebake::fuzz
