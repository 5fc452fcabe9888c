#include "jobs/texture_outputs.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <exception>
#include <functional>

#include "io/colour.hpp"
#include "io/image_io.hpp"

namespace bake {

namespace {

io::Image plane(const sample::TextureBuffers& b, const std::vector<float>& data) {
  io::Image img(static_cast<int>(b.width), static_cast<int>(b.height), 4);
  img.pixels = data;
  return img;
}

}  // namespace

io::Image8 uncertified_map(const sample::TextureBuffers& b, const std::array<double, 4>& tolerance) {
  io::Image8 img(static_cast<int>(b.width), static_cast<int>(b.height), 4);
  for (std::int64_t j = 0; j < b.height; ++j)
    for (std::int64_t i = 0; i < b.width; ++i) {
      const std::size_t k = b.index(i, j);
      if (b.state[k] != sample::TexelState::Baked) continue;  // transparent outside the charts
      const bool ok = b.certified(i, j, tolerance);
      img.pixels[4 * k] = ok ? 0 : 255;
      img.pixels[4 * k + 1] = ok ? 0 : 48;
      img.pixels[4 * k + 2] = ok ? 0 : 48;
      img.pixels[4 * k + 3] = 255;
    }
  return img;
}

WidthFractions width_fractions(const sample::TextureBuffers& b) {
  WidthFractions f;
  std::int64_t n = 0;
  for (std::int64_t j = 0; j < b.height; ++j)
    for (std::int64_t i = 0; i < b.width; ++i) {
      if (b.state[b.index(i, j)] != sample::TexelState::Baked) continue;
      const double w = b.bound_width(i, j);
      ++n;
      f.below1over256 += w < 1.0 / 256;
      f.below3percent += w < 0.03;
      f.from5to10percent += w >= 0.05 && w <= 0.10;
      f.above10percent += w > 0.10;
    }
  if (n > 0) {
    const auto d = static_cast<double>(n);
    f.below1over256 /= d, f.below3percent /= d, f.from5to10percent /= d, f.above10percent /= d;
  }
  return f;
}

bool has_transparency(const sample::TextureBuffers& b) {
  for (std::size_t k = 0; k < b.state.size(); ++k)
    if (b.state[k] != sample::TexelState::Empty && b.value[4 * k + 3] < 1.0f) return true;
  return false;
}

io::OrderedJson texture_stats_json(const TextureRunInfo& info, const sample::TextureSummary& s,
                                   const sample::TextureBuffers& b) {
  io::OrderedJson j;
  j["format"] = "shadebake-texture-stats";
  j["version"] = 1;
  j["object"] = info.object;
  j["material"] = info.material;
  j["shader"] = info.shader;
  j["model"] = info.model;
  if (!info.model_notes.empty()) j["model_notes"] = info.model_notes;
  j["shader_inputs"] = info.inputs;
  j["resolution"] = {b.width, b.height};
  j["arith"] = sample::arithmetic_name(info.arith);
  if (info.arith == sample::Arithmetic::Point) j["spp"] = info.spp;
  j["bounds_guaranteed"] = info.arith != sample::Arithmetic::Point;
  j["tolerance"] = {info.tolerance[0], info.tolerance[1], info.tolerance[2], info.tolerance[3]};
  j["sub_levels"] = info.sub_levels;
  j["texel_budget"] = info.texel_budget;
  j["max_level"] = s.max_depth;
  j["dilate"] = info.dilate;
  j["threads"] = s.sampler.threads;
  j["time_s"] = s.sampler.seconds;
  j["area_samples"] = s.sampler.area_samples;
  j["shader_evaluations"] = s.sampler.shader_evaluations;
  io::OrderedJson levels = io::OrderedJson::array();
  std::uint64_t unresolved = 0, skipped = 0;
  for (std::size_t k = 0; k < s.sampler.levels.size(); ++k) {
    const auto& l = s.sampler.levels[k];
    levels.push_back({{"level", k},
                      {"area_samples", l.evaluated - l.deferred},
                      {"accepted", l.accepted},
                      {"unresolved", l.unresolved},
                      {"skipped", l.skipped},
                      {"split_first", l.deferred}});
    unresolved += l.unresolved;
    skipped += l.skipped;
  }
  j["levels"] = levels;
  j["texels"] = {{"total", b.width * b.height},
                 {"in_charts", s.chart_texels},
                 {"baked", s.covered_texels},
                 {"dilated", s.dilated_texels},
                 {"empty", b.width * b.height - s.covered_texels - s.dilated_texels},
                 {"non_finite", s.non_finite_texels},
                 {"certified", s.certified_texels},
                 {"uncertified", s.uncertified_texels}};
  // The guarantee on each texel's value: [mean_lower, mean_upper] holds the box-filtered shader;
  // certified texels have it within the tolerance (uncertified.png maps the others).
  j["certified_fraction"] =
      s.covered_texels > 0 ? static_cast<double>(s.certified_texels) / static_cast<double>(s.covered_texels) : 1.0;
  j["cells_refined"] = s.sampler.cells_refined;
  j["cells_over_budget"] = s.sampler.cells_over_budget;
  j["unresolved_regions"] = unresolved;
  // JSON has no infinity: an unbounded texel makes these null (texels.non_finite counts them).
  j["largest_bound"] = s.largest_bound;
  j["mean_bound"] = s.mean_bound;
  j["largest_mean_bound"] = s.largest_mean_bound;
  const WidthFractions f = width_fractions(b);
  j["bound_fractions"] = {{"below_1/256", f.below1over256},
                          {"below_3%", f.below3percent},
                          {"5%_to_10%", f.from5to10percent},
                          {"above_10%", f.above10percent}};
  j["flags"] = info.flags;
  j["skipped"] = io::OrderedJson::array(
      {{{"what", "regions outside the UV charts"}, {"count", skipped}},
       {{"what", "texels outside the UV charts"}, {"count", b.width * b.height - s.chart_texels}}});
  j["error_png"] = {{"scale", "log2"},
                    {"darkest", std::ldexp(1.0, static_cast<int>(io::kHeatLowLog2))},
                    {"brightest", 1.0},
                    {"transparent", "outside the charts"}};
  if (!info.decisions.is_null()) {
    io::OrderedJson decisions = info.decisions;
    for (const auto& skipped : decisions["skipped"]) j["skipped"].push_back(skipped);
    decisions["skipped"].push_back({{"what", "texels outside the UV charts"},
                                    {"count", b.width * b.height - s.chart_texels},
                                    {"why", "no surface there: the sampler's chart mask never evaluates them"}});
    j["auto"] = decisions;
  }
  return j;
}

void write_texture_outputs(const std::filesystem::path& folder, const TextureRunInfo& info,
                           const sample::TextureSummary& summary, const sample::TextureBuffers& b) {
  io::Image error(static_cast<int>(b.width), static_cast<int>(b.height), 1);
  // The error of each texel's value: the width of its guaranteed bound on the box-filtered mean.
  error.pixels = b.mean_width_plane();
  std::vector<std::uint8_t> inside(b.state.size());
  for (std::size_t k = 0; k < b.state.size(); ++k) inside[k] = b.state[k] == sample::TexelState::Baked;
  // The files are independent: compress and write them concurrently (EXR compression dominates).
  std::vector<std::function<void()>> writes = {
      [&] { io::write_exr(folder / "value.exr", plane(b, b.value)); },
      [&] { io::write_exr(folder / "lower.exr", plane(b, b.lower)); },
      [&] { io::write_exr(folder / "upper.exr", plane(b, b.upper)); },
      [&] { io::write_exr(folder / "mean_lower.exr", plane(b, b.mean_lower)); },
      [&] { io::write_exr(folder / "mean_upper.exr", plane(b, b.mean_upper)); },
      [&] { io::write_exr(folder / "error.exr", error); },
      [&] { io::write_png(folder / "error.png", io::heat_map(error, inside)); },
      [&] { io::write_png(folder / "uncertified.png", uncertified_map(b, info.tolerance)); },
      [&] { io::write_png(folder / "preview.png", io::preview_from_premultiplied(plane(b, b.value))); },
      [&] { io::write_json_atomically(folder / "stats.json", texture_stats_json(info, summary, b)); }};
  std::vector<std::exception_ptr> failures(writes.size());
  tbb::parallel_for(std::size_t{0}, writes.size(), [&](std::size_t k) {
    try {
      writes[k]();
    } catch (...) {
      failures[k] = std::current_exception();
    }
  });
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
}

}  // namespace bake
