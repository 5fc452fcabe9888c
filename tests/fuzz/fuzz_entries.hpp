#pragma once
// The loaders' entry points as the fuzzers and the regression replay call them: bytes in, written
// to a file (the loaders read files, as bake and the viewer do), then loaded through the same
// function bake or the viewer calls. One entry per loader, so that each is fuzzed and measured on
// its own. A rejection with the loader's own error type is the expected way to fail and is
// returned; anything else (another exception, a crash, a sanitizer report) escapes and is what the
// fuzzers look for.
#include <cstddef>
#include <cstdint>
#include <string>

namespace shadebake::fuzz {

struct Outcome {
  bool loaded = false;  // the loader accepted the input
  std::string message;  // the rejection's message (one line expected)
};

// A glTF file (.glb when the bytes start with the GLB magic, .gltf otherwise) through bake's
// surface::load_gltf_mesh.
Outcome load_gltf_bake(const std::uint8_t* data, std::size_t size);
// The same file through the viewer's render::load_gltf.
Outcome load_gltf_viewer(const std::uint8_t* data, std::size_t size);

// A scene file through io::read_scene.
Outcome load_scene(const std::uint8_t* data, std::size_t size);

// A bake manifest (manifest.json) through io::read_manifest (what `bake` reads back).
Outcome load_manifest_bake(const std::uint8_t* data, std::size_t size);
// A bake manifest through the viewer's render::load_manifest, in a folder that also holds a small
// valid bake output for it to name (see viewer_fixture in fuzz_entries.cpp): sphere/model.gltf,
// sphere/texture/{value,error}.exr and stats.json, sphere/lightfield/{lightfield.lf,stats.json},
// sphere/svbrdf/{diffuse,specular,lobe,normal,ambient,error}.exr (4, 3, 3, 3, 4 and 1 channels, as the
// bake writes them) and stats.json.
Outcome load_manifest_viewer(const std::uint8_t* data, std::size_t size);

// A light-field container through lightfield::load_lightfield (lightfield_entry.cpp).
Outcome load_light_field(const std::uint8_t* data, std::size_t size);

// True when a rejection's message is a clean error: not empty, one line.
inline bool clean_message(const std::string& m) { return !m.empty() && m.find('\n') == std::string::npos; }

// The input written to `name` in this process's scratch folder (created once per process, so that
// relative paths in an input resolve inside it and parallel fuzzers or tests never share a file).
std::string write_scratch(const std::uint8_t* data, std::size_t size, const std::string& name);

}  // namespace shadebake::fuzz
