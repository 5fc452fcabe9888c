#include "sample/texture_bake.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

#include "sample/reconstruct.hpp"

namespace sample {

namespace {
double down(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
double up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }
}  // namespace

float float_down(double x) {
  if (std::isnan(x)) return -std::numeric_limits<float>::infinity();
  auto f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

float float_up(double x) {
  if (std::isnan(x)) return std::numeric_limits<float>::infinity();
  auto f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// A value estimate as float: saturated at the largest finite float, so an estimate beyond float's
// range (only where the bound is unbounded and flagged) never turns into an infinite texel.
float float_value(double x) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return static_cast<float>(std::clamp(x, -kMax, kMax));
}

TextureBuffers::TextureBuffers(std::int64_t w, std::int64_t h, int c) : width(w), height(h), channels(c) {
  const auto n = static_cast<std::size_t>(w * h);
  value.assign(4 * n, 0.0f);
  lower.assign(4 * n, 0.0f);
  upper.assign(4 * n, 0.0f);
  mean_lower.assign(4 * n, 0.0f);
  mean_upper.assign(4 * n, 0.0f);
  state.assign(n, TexelState::Empty);
  depth.assign(n, 0);
}

float TextureBuffers::bound_width(std::int64_t i, std::int64_t j) const {
  const std::size_t k = index(i, j);
  if (state[k] != TexelState::Baked) return 0.0f;
  float w = 0.0f;
  for (int c = 0; c < channels; ++c) w = std::max(w, upper[4 * k + c] - lower[4 * k + c]);
  return w;
}

std::vector<float> TextureBuffers::range_width_plane() const { return plane(&TextureBuffers::bound_width); }

float TextureBuffers::mean_width(std::int64_t i, std::int64_t j) const {
  const std::size_t k = index(i, j);
  if (state[k] != TexelState::Baked) return 0.0f;
  float w = 0.0f;
  for (int c = 0; c < channels; ++c) {
    // In double (exact for float operands' difference up to one rounding), rounded up to float.
    const float d = float_up(static_cast<double>(mean_upper[4 * k + c]) - mean_lower[4 * k + c]);
    w = std::max(w, d);
  }
  return w;
}

std::vector<float> TextureBuffers::mean_width_plane() const { return plane(&TextureBuffers::mean_width); }

std::vector<float> TextureBuffers::plane(float (TextureBuffers::*texel)(std::int64_t, std::int64_t) const) const {
  std::vector<float> e(static_cast<std::size_t>(width * height));
  for (std::int64_t j = 0; j < height; ++j)
    for (std::int64_t i = 0; i < width; ++i) e[index(i, j)] = (this->*texel)(i, j);
  return e;
}

bool TextureBuffers::certified(std::int64_t i, std::int64_t j, const std::array<double, 4>& tolerance) const {
  const std::size_t k = index(i, j);
  if (state[k] != TexelState::Baked) return false;
  for (int c = 0; c < channels; ++c)
    if (!(static_cast<double>(mean_upper[4 * k + c]) - mean_lower[4 * k + c] <= tolerance[static_cast<std::size_t>(c)]))
      return false;
  return true;
}

Domain texture_domain(std::int64_t width, std::int64_t height, int sub_levels, int surface_group) {
  Domain d;
  d.axes = 2;
  d.axis[0] = Axis{width, 0.0, 1.0, surface_group};
  d.axis[1] = Axis{height, 0.0, 1.0, surface_group};
  d.sub_levels = sub_levels;
  return d;
}

int max_depth(const Domain& domain) {
  // Every split halves (at least) each split axis; the deepest leaf is one unit on every axis.
  int depth = 0;
  for (int a = 0; a < domain.axes; ++a) {
    int k = 0;
    while ((std::int64_t{1} << k) < domain.units(a)) ++k;
    depth = std::max(depth, k);
  }
  return depth;
}

namespace {

// Writes leaves into the buffers. Leaves covering whole texels overwrite them; pieces of a texel
// (sub-texel levels) are combined: joins for the range bounds, area-weighted sums for the mean.
// Pieces where the object was not found (empty samples) add nothing, so a texel on a chart's edge
// holds a sum over less than its whole area; normalise() turns the sums into means over the area
// found (without it such texels came out darker and more transparent than every piece of them).
class TextureSink final : public RegionSink {
 public:
  TextureSink(TextureBuffers& out, const ChartMask* coverage)
      : out_(out), coverage_(coverage), found_(out.state.size(), 0.0), edge_(out.state.size(), 0) {}

  // Divides the area-weighted sums of partly found texels by the area found (outward rounding
  // for the mean bounds). Found areas are sums of power-of-two fractions (exact), except on a
  // chart's edge, where the pieces' areas on the charts round: a relative error e in the weights
  // moves a weighted mean by at most e / (area found) of the spread of the pieces' bounds, which
  // the bounds are widened by (the range bound caps it).
  // Also keeps each value inside its bounds: the value of a pieced texel is a float sum of the
  // pieces' values, whose rounding can step a hair outside bounds that are tight.
  // What one leaf gives one cell it touches: its weight (share of the cell's area, on the charts),
  // each channel's reconstruction there, whether it covers the cell wholly (and unclipped), and
  // whether it was clipped to a chart's edge. False when that part of the cell is off the charts.
  struct Contribution {
    double weight = 0.0;
    std::array<CellBound, 4> bound{};
    bool whole = false;
    bool edge = false;
  };
  bool contribution(const Domain& domain, const Region& region, const AreaSample& sample, std::int64_t i,
                    std::int64_t j, Contribution& p) const {
    if (coverage_ && !coverage_->covered(i, j)) return false;
    const std::int64_t upc = domain.units_per_cell();
    const CellPlace place = cell_place(domain, region, {i, j});
    // The piece's share of the texel's area (a power-of-two fraction: exact).
    const auto piece = [&](int d, std::int64_t c) {
      const std::int64_t a = std::max(region.lo[d], c * upc), b = std::min(region.hi[d], (c + 1) * upc);
      return static_cast<double>(b - a) / static_cast<double>(upc);
    };
    p.weight = piece(0, i) * piece(1, j);
    // A texel on a chart's edge: the piece counts with its area on the charts, and its mean is
    // taken at that area's centroid.
    std::optional<MeanPoint> mean;
    if (coverage_ && coverage_->on_chart_edge(i, j)) {
      const ChartMoments m = coverage_->piece_moments(domain, region, i, j);
      if (!(m.area > 0.0)) return false;  // this part of the texel is off the charts
      p.weight *= m.area;
      mean.emplace();
      for (int d = 0; d < 2; ++d) {
        const auto q = static_cast<std::size_t>(d);
        mean->at[q] = place.centre[q] + (2.0 * m.centroid[q] - 1.0) * place.half_size[q];
        mean->error[q] = 2.0 * m.centroid_error * place.half_size[q] + 4.0 * std::numeric_limits<double>::epsilon();
      }
      p.edge = true;
    }
    p.whole = covers_whole_cells(domain, region) && !mean;
    for (int c = 0; c < out_.channels; ++c) {
      const ChannelForm& f = sample.channel[static_cast<std::size_t>(c)];
      CellBound& b = p.bound[static_cast<std::size_t>(c)];
      b = mean ? reconstruct_cell(domain, f, place, *mean) : reconstruct_cell(domain, f, place);
      const double e = sample.estimate[static_cast<std::size_t>(c)];
      if (sample.has_estimate && std::isfinite(e) && b.mean_lower <= b.mean_upper)
        b.value = std::clamp(e, b.mean_lower, b.mean_upper);
    }
    return true;
  }

  void normalise() {
    for (std::size_t k = 0; k < found_.size(); ++k) {
      const double a = found_[k];
      if (out_.state[k] != TexelState::Baked || !(a > 0.0)) continue;
      for (int c = 0; c < out_.channels; ++c) {
        const std::size_t q = 4 * k + static_cast<std::size_t>(c);
        if (a != 1.0 || edge_[k]) {
          out_.value[q] = float_value(static_cast<double>(out_.value[q]) / a);
          double lo = std::nextafter(out_.mean_lower[q] / a, -std::numeric_limits<double>::infinity());
          double hi = std::nextafter(out_.mean_upper[q] / a, std::numeric_limits<double>::infinity());
          if (edge_[k]) {
            const double spread = static_cast<double>(out_.upper[q]) - out_.lower[q];
            const double widen = spread * std::min(1.0, 1e-12 / a);
            lo = std::max(lo - widen, static_cast<double>(out_.lower[q]));
            hi = std::min(hi + widen, static_cast<double>(out_.upper[q]));
          }
          out_.mean_lower[q] = float_down(lo);
          out_.mean_upper[q] = float_up(hi);
        }
        // Both bounds hold the true mean (every value of the texel lies in its range bound, so
        // does their mean), so their intersection is not empty; the mean bound is kept inside
        // the range bound (the outward steps of the sums above can take it a hair outside).
        const float lo = std::max(out_.lower[q], out_.mean_lower[q]), hi = std::min(out_.upper[q], out_.mean_upper[q]);
        if (lo <= hi) {
          out_.mean_lower[q] = lo;
          out_.mean_upper[q] = hi;
          out_.value[q] = std::clamp(out_.value[q], lo, hi);
        }
      }
    }
  }

  void accept(const Domain& domain, const Region& region, const AreaSample& sample) override {
    if (sample.empty) return;
    const std::int64_t upc = domain.units_per_cell();
    const std::int64_t i0 = region.lo[0] / upc, i1 = (region.hi[0] - 1) / upc;
    const std::int64_t j0 = region.lo[1] / upc, j1 = (region.hi[1] - 1) / upc;
    for (std::int64_t j = j0; j <= j1; ++j)
      for (std::int64_t i = i0; i <= i1; ++i) {
        Contribution p;
        if (!contribution(domain, region, sample, i, j, p)) continue;
        const std::size_t k = out_.index(i, j);
        const bool first = p.whole || out_.state[k] == TexelState::Empty;
        for (int c = 0; c < out_.channels; ++c) {
          const CellBound& b = p.bound[static_cast<std::size_t>(c)];
          const std::size_t q = 4 * k + static_cast<std::size_t>(c);
          if (p.whole) {
            out_.value[q] = float_value(b.value);
            out_.lower[q] = float_down(b.lower);
            out_.upper[q] = float_up(b.upper);
            out_.mean_lower[q] = float_down(b.mean_lower);
            out_.mean_upper[q] = float_up(b.mean_upper);
          } else if (first) {
            out_.value[q] = float_value(p.weight * b.value);
            out_.lower[q] = float_down(b.lower);
            out_.upper[q] = float_up(b.upper);
            out_.mean_lower[q] = float_down(p.weight * b.mean_lower);
            out_.mean_upper[q] = float_up(p.weight * b.mean_upper);
          } else {
            out_.value[q] = float_value(out_.value[q] + p.weight * b.value);
            out_.lower[q] = std::min(out_.lower[q], float_down(b.lower));
            out_.upper[q] = std::max(out_.upper[q], float_up(b.upper));
            // The double sum rounds by at most one ulp of double: step once more outward before
            // rounding to float.
            out_.mean_lower[q] = float_down(down(static_cast<double>(out_.mean_lower[q]) + p.weight * b.mean_lower));
            out_.mean_upper[q] = float_up(up(static_cast<double>(out_.mean_upper[q]) + p.weight * b.mean_upper));
          }
        }
        found_[k] = p.whole ? 1.0 : (first ? 0.0 : found_[k]) + p.weight;
        edge_[k] = edge_[k] || p.edge;
        out_.state[k] = TexelState::Baked;
        out_.depth[k] =
            std::max<std::uint8_t>(first ? 0 : out_.depth[k], static_cast<std::uint8_t>(std::min(region.depth, 255)));
      }
  }

  // The pieces of one cell at once (best-first refinement below a texel, up to thousands of them):
  // summed in double and rounded to float once, where rounding the running sums to float after
  // every piece would add an ulp per piece to the bound.
  void accept_pieces(const Domain& domain, std::span<const Region> regions,
                     std::span<const AreaSample> samples) override {
    if (regions.empty()) return;
    const std::int64_t upc = domain.units_per_cell();
    const std::int64_t i = regions[0].lo[0] / upc, j = regions[0].lo[1] / upc;
    std::array<double, 4> value{}, mean_lo{}, mean_hi{}, lo{}, hi{};
    double found = 0.0;
    bool any = false, edge = false;
    int depth = 0;
    for (std::size_t n = 0; n < regions.size(); ++n) {
      Contribution p;
      if (samples[n].empty || !contribution(domain, regions[n], samples[n], i, j, p)) continue;
      for (int c = 0; c < out_.channels; ++c) {
        const auto q = static_cast<std::size_t>(c);
        const CellBound& b = p.bound[q];
        value[q] += p.weight * b.value;
        mean_lo[q] = any ? down(mean_lo[q] + p.weight * b.mean_lower) : p.weight * b.mean_lower;
        mean_hi[q] = any ? up(mean_hi[q] + p.weight * b.mean_upper) : p.weight * b.mean_upper;
        lo[q] = any ? std::min(lo[q], b.lower) : b.lower;
        hi[q] = any ? std::max(hi[q], b.upper) : b.upper;
      }
      found += p.weight;
      edge = edge || p.edge;
      depth = std::max(depth, regions[n].depth);
      any = true;
    }
    if (!any) return;
    const std::size_t k = out_.index(i, j);
    for (int c = 0; c < out_.channels; ++c) {
      const auto q = static_cast<std::size_t>(c);
      const std::size_t o = 4 * k + q;
      out_.value[o] = float_value(value[q]);
      out_.lower[o] = float_down(lo[q]);
      out_.upper[o] = float_up(hi[q]);
      out_.mean_lower[o] = float_down(mean_lo[q]);
      out_.mean_upper[o] = float_up(mean_hi[q]);
    }
    // normalise() divides by the area found: a whole texel without clipping has found = 1 exactly
    // (a sum of power-of-two fractions) and needs nothing more.
    found_[k] = found;
    edge_[k] = edge;
    out_.state[k] = TexelState::Baked;
    out_.depth[k] = static_cast<std::uint8_t>(std::min(depth, 255));
  }

 private:
  TextureBuffers& out_;
  const ChartMask* coverage_;
  std::vector<double> found_;       // per texel: the share of its area where the object was found
  std::vector<std::uint8_t> edge_;  // per texel: clipped to the charts (its weights are not exact)
};

}  // namespace

std::int64_t dilate(TextureBuffers& b, int rings) {
  std::int64_t filled = 0;
  const std::int64_t w = b.width, h = b.height;
  for (int ring = 0; ring < rings; ++ring) {
    const std::vector<TexelState> before = b.state;
    std::int64_t filled_this_ring = 0;
    for (std::int64_t j = 0; j < h; ++j)
      for (std::int64_t i = 0; i < w; ++i) {
        const std::size_t k = b.index(i, j);
        if (before[k] != TexelState::Empty) continue;
        int n = 0;
        std::array<double, 4> sum{};
        std::array<float, 4> lo{}, hi{}, mlo{}, mhi{};
        for (std::int64_t dj = -1; dj <= 1; ++dj)
          for (std::int64_t di = -1; di <= 1; ++di) {
            const std::int64_t x = i + di, y = j + dj;
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            const std::size_t q = b.index(x, y);
            if (before[q] == TexelState::Empty) continue;
            for (int c = 0; c < 4; ++c) {
              const std::size_t p = 4 * q + static_cast<std::size_t>(c);
              sum[c] += b.value[p];
              lo[c] = n == 0 ? b.lower[p] : std::min(lo[c], b.lower[p]);
              hi[c] = n == 0 ? b.upper[p] : std::max(hi[c], b.upper[p]);
              mlo[c] = n == 0 ? b.mean_lower[p] : std::min(mlo[c], b.mean_lower[p]);
              mhi[c] = n == 0 ? b.mean_upper[p] : std::max(mhi[c], b.mean_upper[p]);
            }
            ++n;
          }
        if (n == 0) continue;
        for (int c = 0; c < 4; ++c) {
          const std::size_t p = 4 * k + static_cast<std::size_t>(c);
          b.value[p] = static_cast<float>(sum[c] / n);
          b.lower[p] = lo[c];
          b.upper[p] = hi[c];
          b.mean_lower[p] = mlo[c];
          b.mean_upper[p] = mhi[c];
        }
        b.state[k] = TexelState::Dilated;
        ++filled_this_ring;
      }
    filled += filled_this_ring;
    if (filled_this_ring == 0) break;
  }
  return filled;
}

TextureSummary bake_texture(const AreaEvaluator& evaluator, const ChartMask* coverage, const TextureSettings& settings,
                            int surface_group, TextureBuffers& out, Progress* progress) {
  const int sub_levels = evaluator.arithmetic() == Arithmetic::Point ? 0 : settings.sub_levels;
  const Domain domain = texture_domain(settings.width, settings.height, sub_levels, surface_group);
  SamplerSettings sampler = settings.sampler;
  sampler.uniform = evaluator.arithmetic() == Arithmetic::Point;
  out = TextureBuffers(settings.width, settings.height, evaluator.channels());
  TextureSink sink(out, coverage);
  TextureSummary summary;
  summary.sampler = sample_adaptively(domain, evaluator, coverage, sink, sampler, progress);
  sink.normalise();
  summary.max_depth = max_depth(domain);
  summary.chart_texels = coverage ? coverage->covered_count() : settings.width * settings.height;
  double sum_bound = 0.0;
  for (std::int64_t j = 0; j < out.height; ++j)
    for (std::int64_t i = 0; i < out.width; ++i) {
      const std::size_t k = out.index(i, j);
      if (out.state[k] != TexelState::Baked) continue;
      ++summary.covered_texels;
      const double w = out.bound_width(i, j);
      double mw = 0.0;
      bool finite = true;
      for (int c = 0; c < out.channels; ++c) {
        const std::size_t q = 4 * k + static_cast<std::size_t>(c);
        mw = std::max(mw, static_cast<double>(out.mean_upper[q]) - out.mean_lower[q]);
        finite = finite && std::isfinite(out.lower[q]) && std::isfinite(out.upper[q]) &&
                 std::isfinite(out.mean_lower[q]) && std::isfinite(out.mean_upper[q]);
      }
      if (!finite) ++summary.non_finite_texels;
      ++(out.certified(i, j, sampler.tolerance) ? summary.certified_texels : summary.uncertified_texels);
      summary.largest_bound = std::max(summary.largest_bound, w);
      summary.largest_mean_bound = std::max(summary.largest_mean_bound, mw);
      sum_bound += w;
    }
  if (summary.covered_texels > 0) summary.mean_bound = sum_bound / static_cast<double>(summary.covered_texels);
  summary.dilated_texels = dilate(out, settings.dilate);
  return summary;
}

}  // namespace sample
