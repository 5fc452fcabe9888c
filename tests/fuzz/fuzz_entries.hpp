#pragma once
// The loaders' entry points as the fuzzers and the regression replay call them (issue 7): bytes in,
// written to a file (the loaders read files, as bake and the viewer do), then loaded through the
// same functions bake and the viewer call. A rejection with the loader's own error type is the
// expected way to fail and is returned; anything else (another exception, a crash, a sanitizer
// report) escapes and is what the fuzzers look for.
#include <cstddef>
#include <cstdint>
#include <string>

namespace shadebake::fuzz {

struct Outcome {
  bool loaded = false;   // every loader accepted the input
  std::string message;   // the first rejection's message (one line expected)
};

// A glTF file (.glb when the bytes start with the GLB magic, .gltf otherwise) through bake's
// surface::load_gltf_mesh and the viewer's render::load_gltf.
Outcome loadGltf(const std::uint8_t* data, std::size_t size);

// A scene file through bake::io::readScene.
Outcome loadScene(const std::uint8_t* data, std::size_t size);

// A light-field container through lightfield::load_lightfield (defined in lightfield_entry.cpp,
// built only where bake/lightfield exists).
Outcome loadLightField(const std::uint8_t* data, std::size_t size);

// True when a rejection's message is a clean error: not empty, one line.
inline bool cleanMessage(const std::string& m) { return !m.empty() && m.find('\n') == std::string::npos; }

}  // namespace shadebake::fuzz
