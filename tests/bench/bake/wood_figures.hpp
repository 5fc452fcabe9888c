#pragma once
// The paper's figures 2 and 3: wood baked with IA and with AA at the same resolution and the same
// maximum level, and the distribution of per-texel bound widths. Shared by the benchmark (512^2)
// and the test (small).
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "bench_common.hpp"
#include "scene/chart_coverage.hpp"
#include "sample/texture_bake.hpp"
#include "scene/shader_evaluator.hpp"
#include "jobs/texture_outputs.hpp"

namespace bake::bench {

// Wood on the plane with its ring axis turned to the plane's normal, so that the texture shows
// the rings as a cross-section (the look of the paper's figure 2).
inline BakeObject wood_on_plane() {
  const glm::dmat4 rings_around_y = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 0, 1));
  return object("plane", "wood", io::Json::object(), rings_around_y);
}

struct WoodBake {
  sample::TextureSummary summary;
  sample::TextureBuffers buffers{1, 1, 4};
  WidthFractions fractions;
};

inline WoodBake bake_wood(const BakeObject& wood, sample::Arithmetic arith, std::int64_t n, double tol, int threads) {
  WoodBake w;
  EvaluatorSettings es;
  es.width = es.height = n;
  const auto evaluator = make_area_evaluator(wood, arith, es);
  const sample::ChartMask mask = chart_mask(*wood.surface, n, n);
  sample::TextureSettings ts;
  ts.width = ts.height = n;
  ts.dilate = 0;
  ts.sampler.tolerance = {tol, tol, tol, tol};
  ts.sampler.threads = threads;
  w.summary = sample::bake_texture(*evaluator, &mask, ts, 0, w.buffers);
  w.fractions = width_fractions(w.buffers);
  return w;
}

// Histogram of per-texel bound widths (max over channels): bins of `step` from 0, the last bin
// holding everything above.
inline std::vector<std::int64_t> width_histogram(const sample::TextureBuffers& b, double step, int bins) {
  std::vector<std::int64_t> h(static_cast<std::size_t>(bins), 0);
  for (std::int64_t j = 0; j < b.height; ++j)
    for (std::int64_t i = 0; i < b.width; ++i) {
      if (b.state[b.index(i, j)] != sample::TexelState::Baked) continue;
      const double w = b.bound_width(i, j);
      const int k = std::min(bins - 1, static_cast<int>(w / step));
      ++h[static_cast<std::size_t>(k)];
    }
  return h;
}

}  // namespace bake::bench
