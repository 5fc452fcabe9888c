#pragma once
// Writing one baked object's texture product (bake/io/README.md): value/lower/upper EXR,
// error EXR + heat-map PNG, sRGB preview PNG, statistics JSON (plus mean_lower/mean_upper EXR, the
// guaranteed bounds of each texel's box-filtered value). Every file is written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "io/image_io.hpp"
#include "io/json_io.hpp"
#include "sample/area_evaluator.hpp"
#include "sample/texture_bake.hpp"

namespace bake {

// What stats.json says about the bake besides the sampler's numbers.
struct TextureRunInfo {
  std::string object, material, shader, model;  // model: builtin surface name or glTF path
  sample::Arithmetic arith = sample::Arithmetic::Affine;
  int spp = 1;
  std::array<double, 4> tolerance{};
  int sub_levels = 0;
  int texel_budget = 0;
  int dilate = 0;
  std::vector<std::string> flags;        // names of the aa flags raised anywhere
  std::string inputs;                    // which inputs the shader reads
  std::vector<std::string> model_notes;  // how the glTF was read (bake/io/gltf_checks.hpp)
  // bake auto's decisions for the object, or null: then stats.json has them as "auto", and its
  // "skipped" list names the products and levels skipped.
  io::OrderedJson decisions;
};

// Fractions of baked texels whose bound width is below / within some thresholds.
struct WidthFractions {
  double below1over256 = 0, below3percent = 0, from5to10percent = 0, above10percent = 0;
};
WidthFractions width_fractions(const sample::TextureBuffers& buffers);

io::OrderedJson texture_stats_json(const TextureRunInfo& info, const sample::TextureSummary& summary,
                                   const sample::TextureBuffers& buffers);

// Writes <folder>/value.exr ... stats.json (the folder must exist).
void write_texture_outputs(const std::filesystem::path& folder, const TextureRunInfo& info,
                           const sample::TextureSummary& summary, const sample::TextureBuffers& buffers);

// Baked texels whose value bound misses the tolerance in red, certified ones black, the rest
// transparent (uncertified.png).
io::Image8 uncertified_map(const sample::TextureBuffers& buffers, const std::array<double, 4>& tolerance);

// Whether any baked or dilated texel has opacity below 1 (the glTF copy then blends).
bool has_transparency(const sample::TextureBuffers& buffers);

}  // namespace bake
