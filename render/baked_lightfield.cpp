#include "render/baked_lightfield.hpp"

#include "render/load_error.hpp"
#include "render/manifest_path.hpp"

#include <nlohmann/json.hpp>

namespace render {

BakedLightField load_baked_lightfield(const nlohmann::json& entry, const std::filesystem::path& base,
                                      const std::string& where, const std::filesystem::path& manifest) {
  const std::string prefix = manifest.string() + ": " + where + " lightfield";
  if (!entry.is_object()) throw LoadError(prefix + " must be an object");
  auto path_of = [&](const char* key, bool required) -> std::filesystem::path {
    if (!entry.contains(key)) {
      if (required) throw LoadError(prefix + " has no \"" + key + "\"");
      return {};
    }
    if (!entry[key].is_string()) throw LoadError(prefix + " \"" + key + "\" must be a string");
    return manifest_path(base, entry[key].get<std::string>(), prefix);
  };
  BakedLightField lf;
  lf.container_path = path_of("container", true);
  lf.stats_path = path_of("stats", false);
  lf.contact_sheet_path = path_of("contact_sheet", false);
  try {
    lf.file = lightfield::read_lightfield_file(lf.container_path);
  } catch (const std::exception& e) {
    throw LoadError(e.what());  // "<container>: <reason>"
  }
  return lf;
}

}  // namespace render
