#pragma once
// The files of `bake lightfield` for one object: the container, a contact sheet of one slab for
// people, and the statistics JSON (what the summary prints, machine-readable).
#include <filesystem>
#include <string>

#include "io/image_io.hpp"
#include "io/json_io.hpp"
#include "lightfield/lightfield_bake.hpp"

namespace bake {

// What the statistics name besides the bake's own numbers.
struct LightFieldRunInfo {
  std::string object, material, shader, model, inputs;
  int mesh_resolution = 0;
  std::size_t triangles = 0;
  double footprint = 0;  // the shader's (ds = dt): what it filters over
  double seconds = 0;    // wall time of the whole object
};

// One slab's layers side by side: Ns columns by Nt rows of Nu x Nv images (layer (i, j) at column
// i, row j), sRGB 8-bit with straight alpha (io::preview_from_premultiplied), 1 transparent pixel
// between images.
io::Image8 contact_sheet(const lightfield::LightField& field, int slab);

io::OrderedJson light_field_stats_json(const LightFieldRunInfo& info, const lightfield::LightFieldBakeOptions& options,
                                       const lightfield::LightFieldBake& bake);

// Writes lightfield.sblf, stats.json and contact_sheet.png (of slab `sheet_slab`) into `folder`,
// each atomically.
void write_light_field_outputs(const std::filesystem::path& folder, const LightFieldRunInfo& info,
                               const lightfield::LightFieldBakeOptions& options, const lightfield::LightFieldBake& bake,
                               int sheet_slab);

}  // namespace bake
