#include "svbrdf/map_fit.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace svbrdf {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What one tile adds to the statistics (merged under a lock when the tile is done).
struct TileStats {
  AcquisitionCounters acquisition;
  double fit_seconds = 0.0;
  std::uint64_t lm_runs = 0, lm_iterations = 0;
  std::int64_t fitted = 0, skipped = 0;
  std::uint64_t non_finite = 0;
};

// A texel's samples as the fit weighs them and as the fit error weighs them (dropping non-finite
// ones); false where the texel cannot be fitted.
bool texel_samples(const TexelFactory& texels, int i, int j, const DirectionAcquisition& acquisition,
                   const MapFitOptions& options, std::unique_ptr<TexelProbe>& probe, std::vector<BrdfSample>& fit,
                   std::vector<BrdfSample>& all, AcquisitionCounters& counters, std::uint64_t& non_finite) {
  try {
    probe = texels(i, j);
  } catch (const std::invalid_argument&) {
    return false;
  }
  fit = acquisition.acquire(*probe, counters);
  const std::size_t before = fit.size();
  std::erase_if(fit, [](const BrdfSample& s) { return !s.radiance.allFinite(); });
  non_finite += before - fit.size();
  // The map's fit error is the relative RMS over all acquired samples (with the view cosine when
  // chosen), whatever the fit itself emphasised (cut, relative residuals): one meaning for every map.
  all = fit;
  apply_fit_weighting(all, error_weighting(options.weighting));
  apply_fit_weighting(fit, options.weighting);
  return !fit.empty();
}

void fit_tile(int i0, int j0, int i1, int j1, const std::vector<std::uint8_t>& covered, const TexelFactory& texels,
              const DirectionAcquisition& acquisition, const MapFitOptions& options, SvbrdfMaps& maps, TileStats& ts,
              MapFitProgress* progress) {
  bool have_previous = false;
  BrdfParams previous;
  for (int j = j0; j < j1; ++j)
    for (int i = i0; i < i1; ++i) {
      const std::size_t k = maps.index(i, j);
      if (!covered[k]) continue;
      std::unique_ptr<TexelProbe> probe;
      std::vector<BrdfSample> samples, all;
      AcquisitionCounters counters;
      const bool usable =
          texel_samples(texels, i, j, acquisition, options, probe, samples, all, counters, ts.non_finite);
      ts.acquisition += counters;
      if (!usable) {
        ++ts.skipped;
        continue;
      }
      FitOptions fo = options.fit;
      fo.warm_start = options.warm_start && have_previous ? &previous : nullptr;
      const auto t0 = Clock::now();
      const FitResult fit = fit_texel(samples, fo);
      ts.fit_seconds += since(t0);
      ts.lm_runs += static_cast<std::uint64_t>(fit.lm_runs);
      ts.lm_iterations += static_cast<std::uint64_t>(fit.lm_iterations);
      maps.params[k] = fit.params;
      maps.fit_error[k] = static_cast<float>(relative_rms(fit.params, all));
      maps.covered[k] = 1;
      maps.ambient[k] = probe->ambient_response();
      maps.opacity[k] = static_cast<float>(probe->opacity());
      previous = fit.params;
      have_previous = true;
      ++ts.fitted;
      if (progress) progress->cells_done.fetch_add(1, std::memory_order_relaxed);
    }
}

}  // namespace

LobeTrial choose_lobe_model(int width, int height, const std::vector<std::uint8_t>& covered, const TexelFactory& texels,
                            const DirectionAcquisition& acquisition, const MapFitOptions& options, int trial_texels) {
  const auto start = Clock::now();
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (covered[static_cast<std::size_t>(j) * width + i]) cells.emplace_back(i, j);
  std::vector<std::pair<int, int>> picked;
  const std::size_t n = std::min<std::size_t>(cells.size(), static_cast<std::size_t>(std::max(trial_texels, 1)));
  for (std::size_t k = 0; k < n; ++k) picked.push_back(cells[(2 * k + 1) * cells.size() / (2 * n)]);
  std::vector<double> ward(picked.size(), -1.0), renderman(picked.size(), -1.0);
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), picked.size(), [&](std::size_t k) {
      std::unique_ptr<TexelProbe> probe;
      std::vector<BrdfSample> fit, all;
      AcquisitionCounters counters;
      std::uint64_t non_finite = 0;
      if (!texel_samples(texels, picked[k].first, picked[k].second, acquisition, options, probe, fit, all, counters,
                         non_finite))
        return;
      for (const LobeModel m : {LobeModel::Ward, LobeModel::RenderMan}) {
        FitOptions fo = options.fit;
        fo.lobe = m;
        fo.warm_start = nullptr;
        const FitResult r = fit_texel(fit, fo);
        (m == LobeModel::Ward ? ward : renderman)[k] = relative_rms(r.params, all);
      }
    });
  });
  LobeTrial trial;
  for (std::size_t k = 0; k < picked.size(); ++k) {
    if (ward[k] < 0.0 || !std::isfinite(ward[k]) || !std::isfinite(renderman[k])) continue;
    trial.ward_error += ward[k];
    trial.renderman_error += renderman[k];
    ++trial.texels;
  }
  if (trial.texels > 0) {
    trial.ward_error /= trial.texels;
    trial.renderman_error /= trial.texels;
  }
  trial.chosen = trial.renderman_error <= trial.ward_error ? LobeModel::RenderMan : LobeModel::Ward;
  trial.seconds = since(start);
  return trial;
}

SvbrdfMaps fit_map(int width, int height, const std::vector<std::uint8_t>& covered, const TexelFactory& texels,
                   const DirectionAcquisition& acquisition, const MapFitOptions& options, MapFitStats& stats,
                   MapFitProgress* progress) {
  if (width < 1 || height < 1 || covered.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("fit_map: the chart mask does not match the map size");
  if (options.tile < 1) throw std::invalid_argument("fit_map: the tile size must be at least 1");
  const auto start = Clock::now();
  SvbrdfMaps maps(width, height);
  if (progress)
    progress->cells_total =
        static_cast<std::uint64_t>(std::count_if(covered.begin(), covered.end(), [](auto c) { return c != 0; }));
  const int tiles_x = (width + options.tile - 1) / options.tile;
  const int tiles_y = (height + options.tile - 1) / options.tile;
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(std::max(threads, tbb::this_task_arena::max_concurrency())));
  tbb::task_arena arena(threads);
  std::mutex merge;
  stats = MapFitStats{};
  arena.execute([&] {
    tbb::parallel_for(0, tiles_x * tiles_y, [&](int t) {
      const int i0 = (t % tiles_x) * options.tile, j0 = (t / tiles_x) * options.tile;
      TileStats ts;
      fit_tile(i0, j0, std::min(i0 + options.tile, width), std::min(j0 + options.tile, height), covered, texels,
               acquisition, options, maps, ts, progress);
      std::lock_guard<std::mutex> lock(merge);
      stats.acquisition += ts.acquisition;
      stats.fit_seconds += ts.fit_seconds;
      stats.lm_runs += ts.lm_runs;
      stats.lm_iterations += ts.lm_iterations;
      stats.texels_fitted += ts.fitted;
      stats.texels_skipped += ts.skipped;
      stats.non_finite_samples += ts.non_finite;
    });
  });
  stats.threads = threads;
  stats.wall_seconds = since(start);
  return maps;
}

std::int64_t dilate(SvbrdfMaps& maps, int rings) {
  const int w = maps.width, h = maps.height;
  std::vector<std::uint8_t> filled(maps.covered);
  std::vector<float> rank(maps.fit_error);  // a filled texel's source's fit error
  std::int64_t count = 0;
  static constexpr int kNeighbours[8][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<std::uint8_t> next(filled);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const std::size_t k = maps.index(i, j);
        if (filled[k]) continue;
        std::ptrdiff_t best = -1;
        for (const auto& d : kNeighbours) {
          const int x = i + d[0], y = j + d[1];
          if (x < 0 || y < 0 || x >= w || y >= h) continue;
          const std::size_t n = maps.index(x, y);
          if (!filled[n]) continue;
          if (best < 0 || rank[n] < rank[static_cast<std::size_t>(best)]) best = static_cast<std::ptrdiff_t>(n);
        }
        if (best < 0) continue;
        const auto b = static_cast<std::size_t>(best);
        maps.params[k] = maps.params[b];
        maps.ambient[k] = maps.ambient[b];
        maps.opacity[k] = maps.opacity[b];
        // fit_error stays 0 and coverage 0: nothing was fitted here.
        rank[k] = rank[b];
        next[k] = 1;
        ++count;
      }
    filled.swap(next);
  }
  return count;
}

}  // namespace svbrdf
