#pragma once
// Evaluators with hand-derived, exact area forms, so that the sampler can be tested without the
// number types: a linear function (exactly affine), s^2 + t^2 (exact affine form plus a known
// remainder), and a disc indicator given as an exact range (interval-like, no slopes).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "sample/area_evaluator.hpp"
#include "sample/point_sampling.hpp"

namespace sample::testing {

inline double outward(double x) { return std::abs(x) * 8 * std::numeric_limits<double>::epsilon(); }

// f_c(s, t) = a_c + b_c s + c_c t, evaluated exactly as an affine form (rounding added as rest).
class LinearEvaluator : public AreaEvaluator, public PointFunction {
 public:
  double a[4] = {0.1, 0.5, 0.9, 1.0}, b[4] = {0.3, -0.2, 0.05, 0.0}, c[4] = {0.2, 0.1, -0.4, 0.0};
  int channels() const override { return 4; }
  Arithmetic arithmetic() const override { return Arithmetic::Affine; }
  mutable std::atomic<int> calls{0};
  void evaluate(const Domain& domain, const Region& region, AreaSample& out) const override {
    ++calls;
    const AxisRange s = axis_range(domain, region, 0), t = axis_range(domain, region, 1);
    out = AreaSample{};
    for (int k = 0; k < 4; ++k) {
      ChannelForm& f = out.channel[k];
      f.centre = a[k] + b[k] * s.centre + c[k] * t.centre;
      f.slope[0] = b[k] * s.half_width;
      f.slope[1] = c[k] * t.half_width;
      f.rest = outward(std::abs(a[k]) + std::abs(b[k] * s.centre) + std::abs(c[k] * t.centre) + std::abs(f.slope[0]) +
                       std::abs(f.slope[1])) +
               std::abs(b[k]) * s.error + std::abs(c[k]) * t.error;
      const double r = std::abs(f.slope[0]) + std::abs(f.slope[1]) + f.rest;
      f.lower = f.centre - 2 * r;  // deliberately loose: the form's reconstruction must do better
      f.upper = f.centre + 2 * r;
      f.group_width[0] = 2 * r;
    }
  }
  bool evaluate(const std::array<double, kMaxAxes>& x, std::array<double, kMaxChannels>& v) const override {
    for (int k = 0; k < 4; ++k) v[k] = a[k] + b[k] * x[0] + c[k] * x[1];
    return true;
  }
};

// f(s, t) = s^2 + t^2 in every channel. Over s = sc + sh e: s^2 = sc^2 + sh^2/2 + 2 sc sh e + sh^2 (e^2 - 1/2),
// the last term within +- sh^2 / 2.
class QuadraticEvaluator : public AreaEvaluator, public PointFunction {
 public:
  int channels() const override { return 1; }
  Arithmetic arithmetic() const override { return Arithmetic::Affine; }
  void evaluate(const Domain& domain, const Region& region, AreaSample& out) const override {
    const AxisRange s = axis_range(domain, region, 0), t = axis_range(domain, region, 1);
    out = AreaSample{};
    ChannelForm& f = out.channel[0];
    f.centre =
        s.centre * s.centre + s.half_width * s.half_width / 2 + t.centre * t.centre + t.half_width * t.half_width / 2;
    f.slope[0] = 2 * s.centre * s.half_width;
    f.slope[1] = 2 * t.centre * t.half_width;
    f.rest = s.half_width * s.half_width / 2 + t.half_width * t.half_width / 2;
    f.rest +=
        outward(std::abs(f.centre) + std::abs(f.slope[0]) + std::abs(f.slope[1]) + f.rest) + 4 * (s.error + t.error);
    // The exact range of a sum of squares over the box.
    auto sq = [](double lo, double hi) {
      const double m = lo <= 0 && hi >= 0 ? 0.0 : std::min(lo * lo, hi * hi);
      return std::pair{m, std::max(lo * lo, hi * hi)};
    };
    const auto [sl, su] = sq(s.lo, s.hi);
    const auto [tl, tu] = sq(t.lo, t.hi);
    f.lower = (sl + tl) * (1 - 4 * std::numeric_limits<double>::epsilon());
    f.upper = (su + tu) * (1 + 4 * std::numeric_limits<double>::epsilon());
    f.group_width[0] = 2 * (std::abs(f.slope[0]) + std::abs(f.slope[1]) + f.rest);
  }
  bool evaluate(const std::array<double, kMaxAxes>& x, std::array<double, kMaxChannels>& v) const override {
    v[0] = x[0] * x[0] + x[1] * x[1];
    return true;
  }
};

// 1 inside the disc (s - 0.5)^2 + (t - 0.5)^2 < r^2, else 0: given as its exact range over a box
// (0, 1 or both), the way interval arithmetic sees a hard edge.
class DiscEvaluator : public AreaEvaluator, public PointFunction {
 public:
  double radius = 0.3;
  int channels() const override { return 2; }
  Arithmetic arithmetic() const override { return Arithmetic::Interval; }
  mutable std::atomic<long> calls{0};
  void evaluate(const Domain& domain, const Region& region, AreaSample& out) const override {
    ++calls;
    const AxisRange s = axis_range(domain, region, 0), t = axis_range(domain, region, 1);
    // nearest and farthest squared distance of the box from the centre
    auto near = [](double lo, double hi) { return lo > 0.5 ? lo - 0.5 : hi < 0.5 ? 0.5 - hi : 0.0; };
    auto far = [](double lo, double hi) { return std::max(std::abs(lo - 0.5), std::abs(hi - 0.5)); };
    const double dn = std::pow(near(s.lo, s.hi), 2) + std::pow(near(t.lo, t.hi), 2);
    const double df = std::pow(far(s.lo, s.hi), 2) + std::pow(far(t.lo, t.hi), 2);
    const double r2 = radius * radius;
    const double lo = df < r2 ? 1.0 : 0.0;  // the whole box inside: 1 everywhere
    const double hi = dn < r2 ? 1.0 : 0.0;  // some point inside
    out = AreaSample{};
    for (int k = 0; k < 2; ++k) {
      ChannelForm& f = out.channel[k];
      f.centre = 0.5 * (lo + hi);
      f.rest = 0.5 * (hi - lo);
      f.lower = lo;
      f.upper = hi;
    }
  }
  bool evaluate(const std::array<double, kMaxAxes>& x, std::array<double, kMaxChannels>& v) const override {
    const double d = (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5);
    v[0] = v[1] = d < radius * radius ? 1.0 : 0.0;
    return true;
  }
};

}  // namespace sample::testing
