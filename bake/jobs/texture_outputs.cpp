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

io::Image8 uncertifiedMap(const sample::TextureBuffers& b, const std::array<double, 4>& tolerance) {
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

WidthFractions widthFractions(const sample::TextureBuffers& b) {
  WidthFractions f;
  std::int64_t n = 0;
  for (std::int64_t j = 0; j < b.height; ++j)
    for (std::int64_t i = 0; i < b.width; ++i) {
      if (b.state[b.index(i, j)] != sample::TexelState::Baked) continue;
      const double w = b.boundWidth(i, j);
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

bool hasTransparency(const sample::TextureBuffers& b) {
  for (std::size_t k = 0; k < b.state.size(); ++k)
    if (b.state[k] != sample::TexelState::Empty && b.value[4 * k + 3] < 1.0f) return true;
  return false;
}

io::OrderedJson textureStatsJson(const TextureRunInfo& info, const sample::TextureSummary& s,
                                 const sample::TextureBuffers& b) {
  io::OrderedJson j;
  j["format"] = "shadebake-texture-stats";
  j["version"] = 1;
  j["object"] = info.object;
  j["material"] = info.material;
  j["shader"] = info.shader;
  j["model"] = info.model;
  if (!info.modelNotes.empty()) j["model_notes"] = info.modelNotes;
  j["shader_inputs"] = info.inputs;
  j["resolution"] = {b.width, b.height};
  j["arith"] = sample::arithmeticName(info.arith);
  if (info.arith == sample::Arithmetic::Point) j["spp"] = info.spp;
  j["bounds_guaranteed"] = info.arith != sample::Arithmetic::Point;
  j["tolerance"] = {info.tolerance[0], info.tolerance[1], info.tolerance[2], info.tolerance[3]};
  j["sub_levels"] = info.subLevels;
  j["texel_budget"] = info.texelBudget;
  j["max_level"] = s.maxDepth;
  j["dilate"] = info.dilate;
  j["threads"] = s.sampler.threads;
  j["time_s"] = s.sampler.seconds;
  j["area_samples"] = s.sampler.areaSamples;
  j["shader_evaluations"] = s.sampler.shaderEvaluations;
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
                 {"in_charts", s.chartTexels},
                 {"baked", s.coveredTexels},
                 {"dilated", s.dilatedTexels},
                 {"empty", b.width * b.height - s.coveredTexels - s.dilatedTexels},
                 {"non_finite", s.nonFiniteTexels},
                 {"certified", s.certifiedTexels},
                 {"uncertified", s.uncertifiedTexels}};
  // The guarantee on each texel's value: [mean_lower, mean_upper] holds the box-filtered shader;
  // certified texels have it within the tolerance (uncertified.png maps the others).
  j["certified_fraction"] =
      s.coveredTexels > 0 ? static_cast<double>(s.certifiedTexels) / static_cast<double>(s.coveredTexels) : 1.0;
  j["cells_refined"] = s.sampler.cellsRefined;
  j["cells_over_budget"] = s.sampler.cellsOverBudget;
  j["unresolved_regions"] = unresolved;
  // JSON has no infinity: an unbounded texel makes these null (texels.non_finite counts them).
  j["largest_bound"] = s.largestBound;
  j["mean_bound"] = s.meanBound;
  j["largest_mean_bound"] = s.largestMeanBound;
  const WidthFractions f = widthFractions(b);
  j["bound_fractions"] = {{"below_1/256", f.below1over256},
                          {"below_3%", f.below3percent},
                          {"5%_to_10%", f.from5to10percent},
                          {"above_10%", f.above10percent}};
  j["flags"] = info.flags;
  j["skipped"] = io::OrderedJson::array(
      {{{"what", "regions outside the UV charts"}, {"count", skipped}},
       {{"what", "texels outside the UV charts"}, {"count", b.width * b.height - s.chartTexels}}});
  j["error_png"] = {{"scale", "log2"},
                    {"darkest", std::ldexp(1.0, static_cast<int>(io::kHeatLowLog2))},
                    {"brightest", 1.0},
                    {"transparent", "outside the charts"}};
  if (!info.decisions.is_null()) {
    io::OrderedJson decisions = info.decisions;
    for (const auto& skipped : decisions["skipped"]) j["skipped"].push_back(skipped);
    decisions["skipped"].push_back({{"what", "texels outside the UV charts"},
                                    {"count", b.width * b.height - s.chartTexels},
                                    {"why", "no surface there: the sampler's chart mask never evaluates them"}});
    j["auto"] = decisions;
  }
  return j;
}

void writeTextureOutputs(const std::filesystem::path& folder, const TextureRunInfo& info,
                         const sample::TextureSummary& summary, const sample::TextureBuffers& b) {
  io::Image error(static_cast<int>(b.width), static_cast<int>(b.height), 1);
  // The error of each texel's value: the width of its guaranteed bound on the box-filtered mean.
  error.pixels = b.meanWidthPlane();
  std::vector<std::uint8_t> inside(b.state.size());
  for (std::size_t k = 0; k < b.state.size(); ++k) inside[k] = b.state[k] == sample::TexelState::Baked;
  // The files are independent: compress and write them concurrently (EXR compression dominates).
  std::vector<std::function<void()>> writes = {
      [&] { io::writeExr(folder / "value.exr", plane(b, b.value)); },
      [&] { io::writeExr(folder / "lower.exr", plane(b, b.lower)); },
      [&] { io::writeExr(folder / "upper.exr", plane(b, b.upper)); },
      [&] { io::writeExr(folder / "mean_lower.exr", plane(b, b.meanLower)); },
      [&] { io::writeExr(folder / "mean_upper.exr", plane(b, b.meanUpper)); },
      [&] { io::writeExr(folder / "error.exr", error); },
      [&] { io::writePng(folder / "error.png", io::heatMap(error, inside)); },
      [&] { io::writePng(folder / "uncertified.png", uncertifiedMap(b, info.tolerance)); },
      [&] { io::writePng(folder / "preview.png", io::previewFromPremultiplied(plane(b, b.value))); },
      [&] { io::writeJsonAtomically(folder / "stats.json", textureStatsJson(info, summary, b)); }};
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
