#pragma once
// Area samples from aa's number types: the input symbols of a region, and the conversion of
// Interval and Affine results into the sampler's channel forms.
//
// Region inputs: axis d gets x_d = centre + half_width * e_d, an input symbol of the axis's group,
// so e_d is exactly the region's normalised coordinate (see axis_range); when the range is not
// exactly representable, its rounding is added as an error term (not part of the input symbol).
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "aa/affine.hpp"
#include "aa/interval.hpp"
#include "aa/provenance.hpp"
#include "sample/area_evaluator.hpp"
#include "sample/area_sample.hpp"
#include "sample/domain.hpp"

namespace sample {

// The inputs of a region as Interval (no symbols).
struct IntervalInputs {
  std::array<aa::Interval, kMaxAxes> x{};
  std::array<aa::SymbolId, kMaxAxes> id{};
  IntervalInputs(const Domain& domain, const Region& region, int /*symbols*/) {
    for (int d = 0; d < domain.axes; ++d) {
      const AxisRange r = axis_range(domain, region, d);
      x[static_cast<std::size_t>(d)] = aa::Interval(r.lo, r.hi);
    }
  }
};

// The inputs of a region as Affine forms of one context (the forms must not outlive it).
struct AffineInputs {
  aa::AffineContext context;
  std::array<aa::Affine, kMaxAxes> x{};
  std::array<aa::SymbolId, kMaxAxes> id{};
  AffineInputs(const Domain& domain, const Region& region, int symbols) : context(symbols) {
    for (int d = 0; d < domain.axes; ++d) {
      const AxisRange r = axis_range(domain, region, d);
      auto& xd = x[static_cast<std::size_t>(d)];
      xd = context.input(r.centre, r.half_width, static_cast<aa::Group>(domain.axis[d].group));
      id[static_cast<std::size_t>(d)] = xd.id(0);
      if (r.error > 0) xd += aa::Affine::from_interval(aa::Interval(-r.error, r.error));
    }
  }
  AffineInputs(const AffineInputs&) = delete;
};

template <class S>
using RegionInputs = std::conditional_t<std::is_same_v<S, aa::Affine>, AffineInputs, IntervalInputs>;

inline ChannelForm form_of(const aa::Interval& v, const std::array<aa::SymbolId, kMaxAxes>&, int) {
  ChannelForm f;
  f.lower = v.lo();
  f.upper = v.hi();
  f.centre = v.is_bounded() ? v.mid() : 0.0;
  f.rest = v.is_bounded() ? v.rad() : std::numeric_limits<double>::infinity();
  return f;
}

// centre, the coefficients of the axes' input symbols as slopes, everything else (other symbols
// and the error term, summed and rounded up) as rest; the range; width per provenance group.
inline ChannelForm form_of(const aa::Affine& v, const std::array<aa::SymbolId, kMaxAxes>& ids, int axes) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ChannelForm f;
  const aa::Interval range = v.range();
  f.lower = range.lo();
  f.upper = range.hi();
  if (v.is_entire() || !range.is_bounded()) {
    f.rest = kInf;
    return f;
  }
  f.centre = v.centre();
  double rest = v.error();
  for (int i = 0; i < v.size(); ++i) {
    bool is_axis = false;
    for (int d = 0; d < axes; ++d)
      if (v.id(i) == ids[static_cast<std::size_t>(d)]) {
        f.slope[static_cast<std::size_t>(d)] = v.coef(i);
        is_axis = true;
      }
    if (!is_axis) rest += std::abs(v.coef(i));
  }
  // n additions, each rounding by at most u of the running sum.
  f.rest = std::nextafter(rest * (1.0 + (v.size() + 2) * std::numeric_limits<double>::epsilon()), kInf);
  const aa::GroupWidths widths = aa::width_by_group(v);
  for (int g = 0; g < aa::kGroupCount && g < kMaxGroups; ++g)
    f.group_width[static_cast<std::size_t>(g)] = widths.width[static_cast<std::size_t>(g)];
  return f;
}

inline std::uint32_t flags_of(const aa::Interval& v) { return v.flags().bits(); }
inline std::uint32_t flags_of(const aa::Affine& v) { return v.flags().bits(); }

// Fills one area sample from the channel values of a computation over the region's inputs:
// values[c] for c < channels.
template <class S, std::size_t N>
void fill_sample(const std::array<S, N>& values, int channels, const std::array<aa::SymbolId, kMaxAxes>& ids, int axes,
                 AreaSample& out) {
  out = AreaSample{};
  for (int c = 0; c < channels; ++c) {
    out.channel[static_cast<std::size_t>(c)] = form_of(values[static_cast<std::size_t>(c)], ids, axes);
    out.flags |= flags_of(values[static_cast<std::size_t>(c)]);
  }
}

// An evaluator for any function object F with `template <class S> std::array<S, C> operator()
// (const std::array<S, kMaxAxes>& x) const` (x[d] the input of axis d), evaluated as S = Affine
// or Interval over each region. Used by tests with analytic functions and as the model for the
// shader glue.
template <class S, class F, int C>
class FunctionAreaEvaluator final : public AreaEvaluator {
 public:
  explicit FunctionAreaEvaluator(F f, int symbols = 16) : f_(std::move(f)), symbols_(symbols) {}
  int channels() const override { return C; }
  Arithmetic arithmetic() const override {
    return std::is_same_v<S, aa::Affine> ? Arithmetic::Affine : Arithmetic::Interval;
  }
  void evaluate(const Domain& domain, const Region& region, AreaSample& out) const override {
    RegionInputs<S> in(domain, region, symbols_);
    const std::array<S, C> v = f_(in.x);
    fill_sample(v, C, in.id, domain.axes, out);
  }

 private:
  F f_;
  int symbols_;
};

}  // namespace sample
