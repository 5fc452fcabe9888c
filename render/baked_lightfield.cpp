#include "render/baked_lightfield.hpp"

#include "render/load_error.hpp"
#include "render/manifest_path.hpp"

#include <nlohmann/json.hpp>

namespace render {

BakedLightField load_baked_lightfield(const io::ManifestLightField& entry, const std::filesystem::path& base,
                                      const std::string& where, const std::filesystem::path& manifest) {
  const std::string prefix = manifest.string() + ": " + where + " lightfield";
  auto path_of = [&](const std::string& name) -> std::filesystem::path {
    return name.empty() ? std::filesystem::path() : manifest_path(base, name, prefix);
  };
  BakedLightField lf;
  lf.container_path = path_of(entry.container);
  lf.stats_path = path_of(entry.stats);
  lf.contact_sheet_path = path_of(entry.contact_sheet);
  try {
    lf.file = lightfield::read_lightfield_file(lf.container_path);
  } catch (const std::exception& e) {
    throw LoadError(e.what());  // "<container>: <reason>"
  }
  return lf;
}

}  // namespace render
