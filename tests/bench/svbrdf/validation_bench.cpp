// The validation error of baked BRDF maps: how well the maps' model reproduces the shader on
// directions and texel points the bake never saw. For `texels` covered texels, evenly spread over
// the map, a dense independent uniform set (n x 2n lights x n x 2n views, its own seed; each
// sample the mean of the shader at a 4 x 4 jittered grid of texel points, the texel's box-filtered
// response the maps stand for) is compared with the texel's parameters as stored; the relative
// RMS (sample.hpp, view-cosine weights as the fit-error map uses) is averaged over the texels.
//
//   svbrdf_validation_bench SVBRDF_FOLDER MODEL SHADER [texels=256] [n=6] [params-json]
//
// SVBRDF_FOLDER is <out>/<scene>/<object>/svbrdf of `bake svbrdf --model MODEL --shader SHADER`.
#include "scene/bake_object.hpp"
#include "shaders/registry.hpp"
#include "svbrdf/acquisition.hpp"
#include "svbrdf/fit_weights.hpp"
#include "svbrdf/maps.hpp"
#include "svbrdf/material_texel.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace svbrdf;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SVBRDF_FOLDER MODEL SHADER [texels=256] [n=6] [params-json]\n", argv[0]);
    return 2;
  }
  const std::string folder = argv[1], model = argv[2], shader = argv[3];
  const int wanted = argc > 4 ? std::atoi(argv[4]) : 256;
  const int n = argc > 5 ? std::atoi(argv[5]) : 6;
  const nlohmann::json params = argc > 6 ? nlohmann::json::parse(argv[6]) : nlohmann::json::object();
  const SvbrdfMaps maps = read_svbrdf_maps(folder);
  const auto surface = bake::make_builtin_surface(model);
  const shaders::Material material = shaders::make_material(shader, params);

  std::vector<std::size_t> covered;
  for (std::size_t k = 0; k < maps.params.size(); ++k)
    if (maps.covered[k]) covered.push_back(k);
  const std::size_t count = std::min<std::size_t>(covered.size(), std::size_t(std::max(wanted, 1)));
  std::vector<std::size_t> picked;
  for (std::size_t k = 0; k < count; ++k) picked.push_back(covered[(2 * k + 1) * covered.size() / (2 * count)]);

  UniformAcquisitionOptions o;
  o.light_z = o.view_z = n;
  o.light_phi = o.view_phi = 2 * n;
  o.seed = 987654321;  // not the bake's
  o.jitter_in_texel = true;
  o.texel_grid = 4;
  const UniformAcquisition validation(o);
  FitWeighting weighting;  // view cosine, no cut, absolute residuals: the fit-error map's measure
  std::vector<double> error(picked.size(), -1.0);
  tbb::parallel_for(std::size_t(0), picked.size(), [&](std::size_t p) {
    const std::size_t k = picked[p];
    const int i = int(k % std::size_t(maps.width)), j = int(k / std::size_t(maps.width));
    const double w = 1.0 / maps.width, h = 1.0 / maps.height;
    try {
      const MaterialTexel texel(material, *surface, surface::Rect{i * w, j * h, (i + 1) * w, (j + 1) * h});
      AcquisitionCounters counters;
      std::vector<BrdfSample> samples = validation.acquire(texel, counters);
      std::erase_if(samples, [](const BrdfSample& s) { return !s.radiance.allFinite(); });
      apply_fit_weighting(samples, error_weighting(weighting));
      if (!samples.empty()) error[p] = relative_rms(maps.params[k], samples);
    } catch (const std::invalid_argument&) {
    }
  });
  std::vector<double> valid;
  for (const double e : error)
    if (e >= 0.0 && std::isfinite(e)) valid.push_back(e);
  if (valid.empty()) {
    std::fprintf(stderr, "no texel could be validated\n");
    return 1;
  }
  std::sort(valid.begin(), valid.end());
  double mean = 0.0;
  for (const double e : valid) mean += e;
  mean /= double(valid.size());
  std::printf(
      "%s %s %s: validation error over %zu texels (%zu samples each): mean %.4f median %.4f p95 %.4f max %.4f\n",
      model.c_str(), shader.c_str(), folder.c_str(), valid.size(), validation.samples_per_texel(), mean,
      valid[valid.size() / 2], valid[std::min(valid.size() - 1, valid.size() * 95 / 100)], valid.back());
  return 0;
}
