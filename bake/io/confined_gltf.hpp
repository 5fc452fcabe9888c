#pragma once
// tinygltf's file-system callbacks over ConfinedFiles, so that every file a glTF names is read
// under the one rule of confined_path.hpp (bake's reader and the viewer's loader both use this).
// Header only and not part of bake_confined_path: only translation units that already use
// tinygltf include it, and the library stays std only.
// tinygltf 2.7 percent-decodes a URI itself and joins it as "<folder of the file>/<decoded uri>"
// before calling these; its default ExpandFilePath runs wordexp ($VAR, ~), which is not wanted.
#include <tiny_gltf.h>

#include "io/confined_path.hpp"

namespace io {

inline tinygltf::FsCallbacks confined_gltf_callbacks(ConfinedFiles& files) {
  tinygltf::FsCallbacks fs{};
  fs.FileExists = [](const std::string& path, void* user) { return static_cast<ConfinedFiles*>(user)->exists(path); };
  fs.ExpandFilePath = [](const std::string& path, void*) { return path; };
  fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    std::string error;
    const bool ok = static_cast<ConfinedFiles*>(user)->read(path, *out, error);
    if (!ok && err) *err += error;
    return ok;
  };
  // Loading never writes.
  fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed while loading";
    return false;
  };
  fs.user_data = &files;
  return fs;
}

}  // namespace io
