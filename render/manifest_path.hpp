// A path a bake manifest names ("relative to the manifest"), read under the rule of
// bake/io/confined_path.hpp: it must stay inside the manifest's folder, like the URIs a
// glTF names. Only for render_scene's own sources (it links bake_confined_path privately).
#pragma once

#include "render/load_error.hpp"

#include "io/confined_path.hpp"

#include <filesystem>
#include <string>

namespace render {

// `name` resolved inside `folder` (canonical); a LoadError starting with `where` otherwise.
inline std::filesystem::path manifest_path(const std::filesystem::path& folder, const std::string& name,
                                           const std::string& where) {
  try {
    return io::resolve_inside(folder, name, name);
  } catch (const io::ConfinementError& e) {
    throw LoadError(where + ": refused path " + e.what());
  }
}

}  // namespace render
