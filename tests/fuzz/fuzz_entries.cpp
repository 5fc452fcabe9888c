#include "fuzz_entries.hpp"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "io/json_io.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "lightfield/container.hpp"
#include "render/gltf_model.hpp"
#include "render/load_error.hpp"
#include "render/view_scene.hpp"
#include "surface/gltf_io.hpp"

// LeakSanitizer: OpenImageIO 2.4 leaks a message string when libpng reports a corrupt PNG (libpng
// unwinds with longjmp over OIIO's frames; found by fuzz_gltf on a data-URI image, kept in
// regressions/gltf/). Not ours to fix: ignore leaks allocated inside OIIO, in the fuzzers and in the
// sanitised replay alike. (A weak hook: unused without LeakSanitizer.)
extern "C" const char* __lsan_default_suppressions() { return "leak:libOpenImageIO\n"; }

namespace shadebake::fuzz {

namespace fs = std::filesystem;

namespace {

// Where the scratch folders go: $SHADEBAKE_FUZZ_TMP, else /dev/shm (tmpfs) where it is a writable
// folder, else the temporary folder. Not the disk when avoidable: each input is written once, and on
// ext4 (mounted with discard, and with auto_da_alloc) truncating the previous input makes open()
// wait for a discard and close() for a write-back; the scene fuzzer spent most of its time waiting
// there (245 inputs/s), which is the harness's work, not the loader's.
fs::path scratch_root() {
  if (const char* t = std::getenv("SHADEBAKE_FUZZ_TMP"); t && *t) return t;
  if (::access("/dev/shm", W_OK | X_OK) == 0 && fs::is_directory("/dev/shm")) return "/dev/shm";
  return fs::temp_directory_path();
}

// Created on first use, removed when the process exits normally (a crash leaves it, with the input).
struct ScratchDir {
  fs::path path = scratch_root() / ("shadebake-fuzz-" + std::to_string(::getpid()));
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

const fs::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path;
}

void write_bytes(const fs::path& p, const void* data, std::size_t size) {
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// A 2x2 float EXR with `channels` channels (1 or 4), as bake writes its maps.
void write_exr(const fs::path& p, int channels) {
  const std::vector<float> pixels(static_cast<std::size_t>(2 * 2 * channels), 0.5f);
  auto out = OIIO::ImageOutput::create(p.string());
  if (!out || !out->open(p.string(), OIIO::ImageSpec(2, 2, channels, OIIO::TypeDesc::FLOAT)) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
    throw std::runtime_error("fuzz fixture: cannot write " + p.string());
}

// A triangle with its buffer in a data URI.
constexpr char kModel[] =
    R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
    R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,)"
    R"("uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";

// The bake output a fuzzed viewer manifest may name (fuzz_entries.hpp), written once per process.
const fs::path& viewer_fixture() {
  static const fs::path dir = [] {
    const fs::path d = scratch_dir() / "bake", o = d / "sphere";
    for (const char* sub : {"texture", "lightfield", "svbrdf"}) fs::create_directories(o / sub);
    write_bytes(o / "model.gltf", kModel, sizeof kModel - 1);
    constexpr char kStats[] = R"({"texels": {"covered": 4, "levels": [{"accepted": 4}]}, "largest_bound": null})";
    for (const char* sub : {"texture", "lightfield", "svbrdf"})
      write_bytes(o / sub / "stats.json", kStats, sizeof kStats - 1);
    write_exr(o / "texture/value.exr", 4);
    write_exr(o / "texture/error.exr", 1);
    // The channel counts the bake writes and its one reader checks (io::read_svbrdf_images).
    for (const char* map : {"diffuse", "lobe", "ambient"}) write_exr(o / "svbrdf" / (std::string(map) + ".exr"), 4);
    for (const char* map : {"specular", "normal"}) write_exr(o / "svbrdf" / (std::string(map) + ".exr"), 3);
    write_exr(o / "svbrdf/error.exr", 1);
    using namespace lightfield;
    LightField f;
    f.bounds = Box3{{-1, -1, -1}, {1, 1, 1}};
    f.camera_distance = 4.0;
    f.grid = SlabGrid{2, 2, 2, 2};
    SlabSamples s;
    s.geometry = default_slabs(f.bounds, f.camera_distance)[0];
    for (std::size_t i = 0; i < f.grid.samples(); ++i) {
      for (int c = 0; c < 4; ++c) s.value.push_back(quantize_value(0.25f * static_cast<float>(c), f.value_format));
      s.error.push_back(0.01f);
      s.error.push_back(0.02f);
      s.depth.push_back(i % 3 == 0 ? kMissDepth : 0.5f);
    }
    f.slabs.push_back(std::move(s));
    const std::vector<std::byte> lf = encode_lightfield(f);
    write_bytes(o / "lightfield/lightfield.lf", lf.data(), lf.size());
    return d;
  }();
  return dir;
}

}  // namespace

std::string write_scratch(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const fs::path p = scratch_dir() / name;
  write_bytes(p, data, size);
  return p.string();
}

namespace {
// The input as input.glb (GLB magic) or input.gltf, the other one removed: a .gltf may name files
// in its folder, and must not find the previous input there (each input stands alone, so that a
// finding replays from its own bytes).
std::string write_gltf(const std::uint8_t* data, std::size_t size) {
  const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  std::error_code ec;
  fs::remove(scratch_dir() / (glb ? "input.gltf" : "input.glb"), ec);
  return write_scratch(data, size, glb ? "input.glb" : "input.gltf");
}
}  // namespace

Outcome load_gltf_bake(const std::uint8_t* data, std::size_t size) {
  const std::string p = write_gltf(data, size);
  Outcome o;
  try {
    (void)surface::load_gltf_mesh(p);
    o.loaded = true;
  } catch (const std::runtime_error& e) {  // the documented error of the bake loader
    o.message = e.what();
  }
  return o;
}

Outcome load_gltf_viewer(const std::uint8_t* data, std::size_t size) {
  const std::string p = write_gltf(data, size);
  Outcome o;
  try {
    (void)render::load_gltf(p);
    o.loaded = true;
  } catch (const render::LoadError& e) {  // the documented error of the viewer's loader
    o.message = e.what();
  }
  return o;
}

Outcome load_scene(const std::uint8_t* data, std::size_t size) {
  const std::string p = write_scratch(data, size, "input.json");
  Outcome o;
  try {
    (void)io::read_scene(p);
    o.loaded = true;
  } catch (const io::InputError& e) {  // the documented error of the scene reader
    o.message = e.what();
  }
  return o;
}

Outcome load_manifest_bake(const std::uint8_t* data, std::size_t size) {
  const std::string p = write_scratch(data, size, "manifest.json");
  Outcome o;
  try {
    (void)io::read_manifest(p);
    o.loaded = true;
  } catch (const io::InputError& e) {  // the documented error of the manifest reader
    o.message = e.what();
  }
  return o;
}

Outcome load_manifest_viewer(const std::uint8_t* data, std::size_t size) {
  const fs::path p = viewer_fixture() / "manifest.json";
  write_bytes(p, data, size);
  Outcome o;
  try {
    (void)render::load_manifest(p);
    o.loaded = true;
  } catch (const render::LoadError& e) {  // the documented error of the viewer's loaders
    o.message = e.what();
  }
  return o;
}

}  // namespace shadebake::fuzz
