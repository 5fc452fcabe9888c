#include "svbrdf/adaptive_acquisition.hpp"

#include "sample/reconstruct.hpp"

#include <algorithm>
#include <string>
#include "aa/group.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace svbrdf {

namespace {

constexpr sample::Acceptance kAcceptance = sample::Acceptance::LinearRemainder;

// The sampler's view of the texel: channels R, G, B of TexelShader::area.
class TexelAreaEvaluator final : public sample::AreaEvaluator {
 public:
  explicit TexelAreaEvaluator(const TexelShader& shader) : shader_(shader) {}
  int channels() const override { return 3; }
  sample::Arithmetic arithmetic() const override { return sample::Arithmetic::Affine; }
  void evaluate(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const override {
    if (!shader_.area(domain, region, out))
      throw std::runtime_error("adaptive svbrdf acquisition: the shader has no area evaluation");
    // Acceptance looks at the non-linear remainder only (LinearRemainder), so splitting should
    // follow the groups that remainder comes from: take each axis's own linear term (its input
    // symbol, 2 |slope| wide, all of it in the axis's group) out of the group widths.
    for (int c = 0; c < 3; ++c) {
      sample::ChannelForm& f = out.channel[c];
      for (int d = 0; d < domain.axes; ++d) {
        double& w = f.group_width[static_cast<std::size_t>(domain.axis[d].group)];
        w = std::max(0.0, w - 2.0 * std::abs(f.slope[d]));
      }
    }
  }

 private:
  const TexelShader& shader_;
};

// Turns leaves into fit samples (see the header). The sampler runs on one thread per texel, so
// the sink needs no locking.
class SampleSink final : public sample::RegionSink {
 public:
  // base[d]: fine cells per base cell on axis d.
  SampleSink(const TexelShader& shader, double tolerance, const std::array<std::int64_t, sample::kMaxAxes>& base,
             std::vector<BrdfSample>& out)
      : shader_(shader), tolerance_(tolerance), base_(base), out_(out) {}

  void accept(const sample::Domain& domain, const sample::Region& region, const sample::AreaSample& s) override {
    if (s.empty) return;
    bool within = true;
    for (int c = 0; c < 3; ++c)
      within = within && sample::acceptance_width(domain, region, s.channel[c], kAcceptance) <= tolerance_;
    // Every base cell the leaf touches, in a fixed order; the piece of it inside the leaf.
    std::array<std::int64_t, sample::kMaxAxes> first{}, last{}, cell{};
    for (int d = 0; d < domain.axes; ++d) {
      first[d] = region.lo[d] / base_[d];
      last[d] = (region.hi[d] - 1) / base_[d];
      cell[d] = first[d];
    }
    std::array<sample::AxisRange, sample::kMaxAxes> range{};
    for (int d = 0; d < domain.axes; ++d) range[d] = sample::axis_range(domain, region, d);
    while (true) {
      emit(domain, region, s, within, range, cell);
      int d = 0;
      while (d < domain.axes && ++cell[d] > last[d]) cell[d] = first[d], ++d;
      if (d == domain.axes) break;
    }
  }

  std::uint64_t point_evaluations = 0;

 private:
  void emit(const sample::Domain& domain, const sample::Region& region, const sample::AreaSample& s, bool within,
            const std::array<sample::AxisRange, sample::kMaxAxes>& range,
            const std::array<std::int64_t, sample::kMaxAxes>& cell) {
    // The piece's normalised (e) and real (x) centre, and its ends on each axis.
    std::array<double, sample::kMaxAxes> e{}, x{}, x0{}, x1{};
    for (int d = 0; d < domain.axes; ++d) {
      const std::int64_t a = std::max(region.lo[d], cell[d] * base_[d]);
      const std::int64_t b = std::min(region.hi[d], (cell[d] + 1) * base_[d]);
      const auto span = static_cast<double>(region.span(d));
      e[d] = static_cast<double>(a + b - region.lo[d] - region.hi[d]) / span;
      x[d] = range[d].centre + range[d].half_width * e[d];
      x0[d] = range[d].centre + range[d].half_width * (static_cast<double>(2 * a - region.lo[d] - region.hi[d]) / span);
      x1[d] = range[d].centre + range[d].half_width * (static_cast<double>(2 * b - region.lo[d] - region.hi[d]) / span);
    }
    BrdfSample b;
    b.light = direction_from_angles(x[kLightTheta], x[kLightPhi]);
    b.view = direction_from_angles(x[kViewTheta], x[kViewPhi]);
    // Its share of texel area x light solid angle x view solid angle (up to a constant factor).
    b.weight = (x1[kTexelU] - x0[kTexelU] > 0 ? x1[kTexelU] - x0[kTexelU] : 1.0) *
               (x1[kTexelV] - x0[kTexelV] > 0 ? x1[kTexelV] - x0[kTexelV] : 1.0) *
               direction_measure(x0[kLightTheta], x1[kLightTheta], x0[kLightPhi], x1[kLightPhi]) *
               direction_measure(x0[kViewTheta], x1[kViewTheta], x0[kViewPhi], x1[kViewPhi]);
    if (within) {
      for (int c = 0; c < 3; ++c) {
        const sample::ChannelForm& f = s.channel[c];
        double v = f.centre;
        for (int d = 0; d < domain.axes; ++d) v += f.slope[d] * e[d];
        b.radiance[c] = std::clamp(v, f.lower, f.upper);
      }
    } else {
      b.radiance = shader_.point(Eigen::Vector2d(x[kTexelU], x[kTexelV]), b.light, b.view);
      ++point_evaluations;
    }
    out_.push_back(b);
  }

  const TexelShader& shader_;
  double tolerance_;
  std::array<std::int64_t, sample::kMaxAxes> base_;
  std::vector<BrdfSample>& out_;
};

thread_local sample::SamplerStats t_last_stats;

}  // namespace

AdaptiveAcquisition::AdaptiveAcquisition(const AdaptiveAcquisitionOptions& o) : options_(o) {
  if (o.light_z_cells < 1 || o.light_w_cells < 1 || o.view_z_cells < 1 || o.view_w_cells < 1)
    throw std::invalid_argument("adaptive acquisition: cell counts must be at least 1");
  if (o.sub_levels < 0 || o.sub_levels > 6 || o.texel_levels < 0 || o.texel_levels > 6)
    throw std::invalid_argument("adaptive acquisition: sub-levels and texel levels must be between 0 and 6");
  if (!(o.tolerance > 0.0)) throw std::invalid_argument("adaptive acquisition: the tolerance must be > 0");
  if (!(o.range.max_light_deg > 0.0 && o.range.max_light_deg <= 90.0 && o.range.max_view_deg > 0.0 &&
        o.range.max_view_deg <= 90.0))
    throw std::invalid_argument("adaptive acquisition: the direction range must be within (0, 90] degrees");
}

std::string AdaptiveAcquisition::setting() const {
  char text[200];
  std::snprintf(
      text, sizeof text, "%dx%d lights x %dx%d views, %d sub-levels, tol %.4g, %s", options_.light_z_cells,
      options_.light_w_cells, options_.view_z_cells, options_.view_w_cells, options_.sub_levels, options_.tolerance,
      options_.texel_area ? ("texel " + std::to_string(1 << options_.texel_levels) + "^2").c_str() : "texel centre");
  return text;
}

sample::Domain AdaptiveAcquisition::domain() const {
  sample::Domain d;
  d.axes = kAcquisitionAxes;
  d.sub_levels = 0;  // the fine cells are the sampler's cells (see the header)
  auto axis = [](std::int64_t cells, double lo, double hi, aa::Group g) {
    sample::Axis a;
    a.cells = cells;
    a.lo = lo;
    a.hi = hi;
    a.group = static_cast<int>(g);
    return a;
  };
  const double t0 = options_.texel_area ? 0.0 : 0.5, t1 = options_.texel_area ? 1.0 : 0.5;
  const std::int64_t texel = options_.texel_area ? std::int64_t{1} << options_.texel_levels : 1;
  const std::int64_t fine = std::int64_t{1} << options_.sub_levels;
  d.axis[kTexelU] = axis(texel, t0, t1, aa::Group::Surface);
  d.axis[kTexelV] = axis(texel, t0, t1, aa::Group::Surface);
  const double deg = kPi / 180.0;
  d.axis[kLightTheta] = axis(options_.light_z_cells * fine, 0.0, options_.range.max_light_deg * deg, aa::Group::Light);
  d.axis[kLightPhi] = axis(options_.light_w_cells * fine, 0.0, 2.0 * kPi, aa::Group::Light);
  d.axis[kViewTheta] = axis(options_.view_z_cells * fine, 0.0, options_.range.max_view_deg * deg, aa::Group::View);
  d.axis[kViewPhi] = axis(options_.view_w_cells * fine, 0.0, 2.0 * kPi, aa::Group::View);
  return d;
}

const sample::SamplerStats& AdaptiveAcquisition::last_stats() { return t_last_stats; }

std::vector<BrdfSample> AdaptiveAcquisition::acquire(const TexelShader& shader, AcquisitionCounters& counters) const {
  const auto start = std::chrono::steady_clock::now();
  const sample::Domain domain = this->domain();
  TexelAreaEvaluator evaluator(shader);
  std::vector<BrdfSample> out;
  std::array<std::int64_t, sample::kMaxAxes> base{};
  base[kTexelU] = domain.axis[kTexelU].cells;
  base[kTexelV] = domain.axis[kTexelV].cells;
  for (int d : {kLightTheta, kLightPhi, kViewTheta, kViewPhi}) base[d] = std::int64_t{1} << options_.sub_levels;
  SampleSink sink(shader, options_.tolerance, base, out);
  sample::SamplerSettings settings;
  settings.tolerance = {options_.tolerance, options_.tolerance, options_.tolerance, options_.tolerance};
  settings.acceptance = kAcceptance;
  settings.threads = 1;  // texels run in parallel; one texel's tree on one thread
  settings.parallel_grain_cells = std::numeric_limits<std::int64_t>::max();  // never spawn tasks
  t_last_stats = sample::sample_adaptively(domain, evaluator, nullptr, sink, settings);
  counters.samples += out.size();
  counters.area_evaluations += t_last_stats.area_samples;
  counters.point_evaluations += sink.point_evaluations;
  counters.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace svbrdf
