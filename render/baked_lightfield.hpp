// A light field as the viewer holds it: the validated container (bake/lightfield/container.hpp,
// header and raw blob, uploaded as it is) and its statistics for the panel. No Vulkan here.
#pragma once

#include "io/manifest.hpp"
#include "lightfield/container.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace render {

struct BakedLightField {
  std::filesystem::path container_path, stats_path, contact_sheet_path;
  lightfield::LightFieldFile file;
  // stats.json flattened for display: ("key", "value") pairs in file order.
  std::vector<std::pair<std::string, std::string>> stats;
};

// Reads a manifest object's light field (io::read_manifest's entry: container, and optionally
// stats and contact sheet, paths relative to `base`). Throws LoadError ("<manifest>: <where>:
// ...") on a path outside the folder, a missing file or a container that fails validation.
BakedLightField load_baked_lightfield(const io::ManifestLightField& entry, const std::filesystem::path& base,
                                      const std::string& where, const std::filesystem::path& manifest);

}  // namespace render
