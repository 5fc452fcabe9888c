// Containment against MPFR (200 bits) for every operation, Affine and Interval.
//
// For each operation and trial: draw operand forms over a shared context of budget K = 4..8 (and
// now and then 16 or 32): inputs and derived symbols shared between operands, and half of the
// operands filled up to K with derived symbols of their own, so that operands are full and every
// operation condenses; magnitudes from 1e-300 to 1e300, trigonometric arguments up to 1e15; ranges
// at, near and touching domain edges), draw a noise assignment (ends, near-ends, 0 and uniform values in [-1, 1]),
// evaluate the operands there exactly in MPFR, apply the operation in MPFR, and check that the
// double result contains it: its range, and its value at that assignment widened by its new
// symbols and error term; and that its radius() bounds its terms and error term. Interval trials draw operand intervals and points inside them
// (endpoints included). Zero escapes allowed. The default run does >= 1e5 trials in total (the
// block operation sum_of_products 8 times as many as the others: >= 1e4 per variant); the
// *_stress build (label stress) 100 times as many.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <functional>
#include <vector>

#include "mpfr_support.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa::Interval;
using aa_test::Mp;
using MX = aa_test::MpExact;
using aa_test::Noise;
using aa_test::Rng;

enum class Domain { Any, ExpSafe, NonNeg, Pos, NonZero, Trig, Moderate, Unit, UnitBall };

constexpr long kTrialsPerOp = 1400 * aa_test::kTrialScale;  // per operation, for each of Affine and Interval

struct Operands {
  std::array<Affine, 3> a;
  std::array<Interval, 3> iv;
};

// Random affine forms over a few shared input symbols (radius 1, so e_i is the input) and
// derived symbols (from products and squares of inputs). Half of the forms are then filled up to
// the budget K with derived symbols of their own, so that operands are full and disjoint and every
// operation condenses (the budgets of the affine trials are K = 4..8).
class FormMaker {
 public:
  FormMaker(Rng& rng, AffineContext& ctx) : rng_(rng), ctx_(ctx) {
    const int n = rng.integer(1, 4);
    for (int i = 0; i < n; ++i) inputs_.push_back(ctx.input(0.0, 1.0, static_cast<aa::Group>(rng.integer(0, 5))));
    // a few derived symbols every operand may share
    for (int i = 0; i < 2; ++i) derived_.push_back(sqr(pick()) * rng.uniform(-1.0, 1.0) + pick() * pick());
  }

  Affine form(Domain d) {
    double s = rng_.scale();
    if (d == Domain::ExpSafe) s = std::pow(10.0, rng_.uniform(-3.0, 2.4));
    if (d == Domain::Trig) s = std::pow(10.0, rng_.uniform(-3.0, 15.0));
    if (d == Domain::Moderate) s = std::pow(10.0, rng_.uniform(-2.0, 1.5));
    if (d == Domain::Unit || d == Domain::UnitBall) s = 1.0;
    const double w = std::pow(10.0, rng_.uniform(-4.0, 0.0));  // relative width
    Affine x(rng_.uniform(-1.0, 1.0) * s);
    const int terms = rng_.integer(0, static_cast<int>(inputs_.size()));
    for (int i = 0; i < terms; ++i) x = x + pick() * (rng_.uniform(-1.0, 1.0) * s * w);
    if (rng_.chance(0.5)) x = x + derived_[rng_.integer(0, 1)] * (rng_.uniform(-0.5, 0.5) * s * w);
    if (rng_.chance(0.2)) x = x + sqr(pick()) * (rng_.uniform(-0.5, 0.5) * s * w);  // a fresh symbol
    switch (d) {
      case Domain::NonNeg:
      case Domain::Pos:
      case Domain::NonZero: {
        const Interval r = x.range();
        double target;
        const int k = rng_.integer(0, 3);
        if (k == 0 && d != Domain::Pos)
          target = 0.0;  // touching 0
        else if (k <= 1)
          target = s * std::ldexp(1.0, -rng_.integer(10, 60));  // near 0
        else
          target = s * rng_.uniform(0.0, 2.0);
        x = x + (target - r.lo());
        if (d == Domain::NonZero && rng_.chance(0.5)) x = -x;
        break;
      }
      case Domain::UnitBall: {
        // ranges in [-1, 1] (asin, acos): inside, touching an end, or reaching beyond it (clipped)
        const Interval r = x.range();
        const int k = rng_.integer(0, 5);
        if (k == 0)
          x = x + (1.0 - r.hi());
        else if (k == 1)
          x = x + (-1.0 - r.lo());
        else if (k == 2)
          x = x * std::ldexp(1.0, -rng_.integer(0, 40));  // near 0
        break;
      }
      case Domain::Unit: {
        // ranges around [0, 1] for smoothstep/clamp/mix parameters
        x = x * 0.5 + 0.5;
        break;
      }
      default:
        break;
    }
    if (rng_.chance(0.5)) fill(x, s * w);
    if (rng_.chance(0.05)) x = Affine(x.centre());  // exact constants too
    return x;
  }

  // Adds fresh derived symbols (squares of inputs, each a new symbol) of size about `scale` until x
  // holds K terms. The additions may condense x itself on the way; that is what they test too.
  void fill(Affine& x, double scale) {
    for (int guard = 0; x.size() < ctx_.max_symbols() && guard < 64; ++guard)
      x = x + sqr(pick() * rng_.uniform(0.5, 1.0) + rng_.uniform(-1.0, 1.0)) * (rng_.uniform(-0.5, 0.5) * scale);
  }

 private:
  const Affine& pick() { return inputs_[rng_.integer(0, static_cast<int>(inputs_.size()) - 1)]; }
  Rng& rng_;
  AffineContext& ctx_;
  std::vector<Affine> inputs_;
  std::vector<Affine> derived_;
};

// A point of an interval for the interval trials: an end, or inside.
double point_in(const Interval& r, Rng& rng) {
  const int k = rng.integer(0, 5);
  if (k == 0) return r.lo();
  if (k == 1) return r.hi();
  const double t = rng.uniform(0.0, 1.0);
  const double v = r.lo() + t * (r.hi() - r.lo());
  return std::clamp(v, r.lo(), r.hi());
}

// A random sub-interval of r (sometimes r itself, sometimes a point).
Interval sub_interval(const Interval& r, Rng& rng) {
  const int k = rng.integer(0, 4);
  if (k == 0) return r;
  if (k == 1) {
    const double p = point_in(r, rng);
    return Interval(p, p);
  }
  double a = point_in(r, rng), b = point_in(r, rng);
  if (a > b) std::swap(a, b);
  return Interval(a, b);
}

struct Op {
  const char* name;
  int arity;
  std::array<Domain, 3> domain;
  std::function<double(Rng&)> param;  // an extra per-trial parameter (exponent, scalar)
  std::function<Affine(const std::array<Affine, 3>&, double)> aa;
  std::function<Interval(const std::array<Interval, 3>&, double)> ia;
  std::function<MX(const std::array<MX, 3>&, double)> mp;
  // Whether the MPFR value is a true value of the operation (inside its domain).
  std::function<bool(const std::array<MX, 3>&, double)> defined = [](const auto&, double) { return true; };
  // Block operations run this many times kTrialsPerOp (>= 1e4 trials each in the default run).
  int trial_factor = 1;
};

double no_param(Rng&) { return 0.0; }
double scalar_param(Rng& rng) { return (rng.chance(0.5) ? 1.0 : -1.0) * rng.scale(); }

// clang-format off
// a table, one operation per entry: kept as written
std::vector<Op> make_ops() {
  using A = std::array<Affine, 3>;
  using I = std::array<Interval, 3>;
  using M = std::array<MX, 3>;
  const auto D = Domain::Any;
  std::vector<Op> ops;
  auto nonzero = [](const M& v, double) { return v[1] != 0; };
  ops.push_back({"neg", 1, {D}, no_param, [](const A& a, double) { return -a[0]; },
                 [](const I& a, double) { return -a[0]; }, [](const M& v, double) { return MX(-v[0]); }});
  ops.push_back({"add", 2, {D, D}, no_param, [](const A& a, double) { return a[0] + a[1]; },
                 [](const I& a, double) { return a[0] + a[1]; }, [](const M& v, double) { return MX(v[0] + v[1]); }});
  ops.push_back({"sub", 2, {D, D}, no_param, [](const A& a, double) { return a[0] - a[1]; },
                 [](const I& a, double) { return a[0] - a[1]; }, [](const M& v, double) { return MX(v[0] - v[1]); }});
  ops.push_back({"mul", 2, {D, D}, no_param, [](const A& a, double) { return a[0] * a[1]; },
                 [](const I& a, double) { return a[0] * a[1]; }, [](const M& v, double) { return MX(v[0] * v[1]); }});
  ops.push_back({"div", 2, {D, Domain::NonZero}, no_param, [](const A& a, double) { return a[0] / a[1]; },
                 [](const I& a, double) { return a[0] / a[1]; }, [](const M& v, double) { return MX(v[0] / v[1]); },
                 nonzero});
  ops.push_back({"add_scalar", 1, {D}, scalar_param, [](const A& a, double c) { return a[0] + c; },
                 [](const I& a, double c) { return a[0] + c; }, [](const M& v, double c) { return MX(v[0] + c); }});
  ops.push_back({"scalar_sub", 1, {D}, scalar_param, [](const A& a, double c) { return c - a[0]; },
                 [](const I& a, double c) { return c - a[0]; }, [](const M& v, double c) { return MX(c - v[0]); }});
  ops.push_back({"mul_scalar", 1, {D}, scalar_param, [](const A& a, double c) { return a[0] * c; },
                 [](const I& a, double c) { return a[0] * c; }, [](const M& v, double c) { return MX(v[0] * c); }});
  ops.push_back({"div_scalar", 1, {D}, scalar_param, [](const A& a, double c) { return a[0] / c; },
                 [](const I& a, double c) { return a[0] / c; }, [](const M& v, double c) { return MX(v[0] / c); }});
  ops.push_back({"scalar_div", 1, {Domain::NonZero}, scalar_param, [](const A& a, double c) { return c / a[0]; },
                 [](const I& a, double c) { return c / a[0]; }, [](const M& v, double c) { return MX(c / v[0]); },
                 [](const M& v, double) { return v[0] != 0; }});
  ops.push_back({"recip", 1, {Domain::NonZero}, no_param, [](const A& a, double) { return recip(a[0]); },
                 [](const I& a, double) { return recip(a[0]); }, [](const M& v, double) { return MX(1 / v[0]); },
                 [](const M& v, double) { return v[0] != 0; }});
  ops.push_back({"sqr", 1, {D}, no_param, [](const A& a, double) { return sqr(a[0]); },
                 [](const I& a, double) { return sqr(a[0]); }, [](const M& v, double) { return MX(v[0] * v[0]); }});
  ops.push_back({"sqrt", 1, {Domain::NonNeg}, no_param, [](const A& a, double) { return sqrt(a[0]); },
                 [](const I& a, double) { return sqrt(a[0]); }, [](const M& v, double) { return MX(sqrt(Mp(v[0]))); },
                 [](const M& v, double) { return v[0] >= 0; }});
  ops.push_back({"pow_int_pos", 1, {D}, [](Rng& r) { return double(r.integer(0, 7)); },
                 [](const A& a, double n) { return pow(a[0], int(n)); }, [](const I& a, double n) { return pow(a[0], int(n)); },
                 [](const M& v, double n) { return MX(pow(Mp(v[0]), Mp(n))); }});
  ops.push_back({"pow_int_neg", 1, {Domain::NonZero}, [](Rng& r) { return double(r.integer(-5, -1)); },
                 [](const A& a, double n) { return pow(a[0], int(n)); }, [](const I& a, double n) { return pow(a[0], int(n)); },
                 [](const M& v, double n) { return MX(pow(Mp(v[0]), Mp(n))); }, [](const M& v, double) { return v[0] != 0; }});
  ops.push_back({"pow_real_pos", 1, {Domain::NonNeg}, [](Rng& r) { return r.uniform(0.05, 4.0); },
                 [](const A& a, double p) { return pow(a[0], p); }, [](const I& a, double p) { return pow(a[0], p); },
                 [](const M& v, double p) { return MX(pow(Mp(v[0]), Mp(p))); }, [](const M& v, double) { return v[0] >= 0; }});
  ops.push_back({"pow_real_neg", 1, {Domain::Pos}, [](Rng& r) { return r.uniform(-3.0, -0.05); },
                 [](const A& a, double p) { return pow(a[0], p); }, [](const I& a, double p) { return pow(a[0], p); },
                 [](const M& v, double p) { return MX(pow(Mp(v[0]), Mp(p))); }, [](const M& v, double) { return v[0] > 0; }});
  ops.push_back({"exp", 1, {Domain::ExpSafe}, no_param, [](const A& a, double) { return exp(a[0]); },
                 [](const I& a, double) { return exp(a[0]); }, [](const M& v, double) { return MX(exp(Mp(v[0]))); }});
  ops.push_back({"log", 1, {Domain::Pos}, no_param, [](const A& a, double) { return log(a[0]); },
                 [](const I& a, double) { return log(a[0]); }, [](const M& v, double) { return MX(log(Mp(v[0]))); },
                 [](const M& v, double) { return v[0] > 0; }});
  ops.push_back({"sin", 1, {Domain::Trig}, no_param, [](const A& a, double) { return sin(a[0]); },
                 [](const I& a, double) { return sin(a[0]); }, [](const M& v, double) { return MX(sin(Mp(v[0]))); }});
  ops.push_back({"cos", 1, {Domain::Trig}, no_param, [](const A& a, double) { return cos(a[0]); },
                 [](const I& a, double) { return cos(a[0]); }, [](const M& v, double) { return MX(cos(Mp(v[0]))); }});
  ops.push_back({"tan", 1, {Domain::Moderate}, no_param, [](const A& a, double) { return tan(a[0]); },
                 [](const I& a, double) { return tan(a[0]); }, [](const M& v, double) { return MX(tan(Mp(v[0]))); }});
  ops.push_back({"atan", 1, {D}, no_param, [](const A& a, double) { return atan(a[0]); },
                 [](const I& a, double) { return atan(a[0]); }, [](const M& v, double) { return MX(atan(Mp(v[0]))); }});
  ops.push_back({"atan2", 2, {D, D}, no_param, [](const A& a, double) { return atan2(a[0], a[1]); },
                 [](const I& a, double) { return atan2(a[0], a[1]); },
                 [](const M& v, double) { return MX(atan2(Mp(v[0]), Mp(v[1]))); },
                 [](const M& v, double) { return v[0] != 0 || v[1] != 0; }});
  // Added for the shaders: asin, acos, sinh, cosh, tanh, exp2, log2, log10.
  auto in_unit = [](const M& v, double) { return v[0] >= -1 && v[0] <= 1; };
  ops.push_back({"asin", 1, {Domain::UnitBall}, no_param, [](const A& a, double) { return asin(a[0]); },
                 [](const I& a, double) { return asin(a[0]); }, [](const M& v, double) { return MX(asin(Mp(v[0]))); },
                 in_unit});
  ops.push_back({"acos", 1, {Domain::UnitBall}, no_param, [](const A& a, double) { return acos(a[0]); },
                 [](const I& a, double) { return acos(a[0]); }, [](const M& v, double) { return MX(acos(Mp(v[0]))); },
                 in_unit});
  ops.push_back({"sinh", 1, {Domain::ExpSafe}, no_param, [](const A& a, double) { return sinh(a[0]); },
                 [](const I& a, double) { return sinh(a[0]); }, [](const M& v, double) { return MX(sinh(Mp(v[0]))); }});
  ops.push_back({"sinh_any", 1, {D}, no_param, [](const A& a, double) { return sinh(a[0]); },
                 [](const I& a, double) { return sinh(a[0]); }, [](const M& v, double) { return MX(sinh(Mp(v[0]))); }});
  ops.push_back({"cosh", 1, {Domain::ExpSafe}, no_param, [](const A& a, double) { return cosh(a[0]); },
                 [](const I& a, double) { return cosh(a[0]); }, [](const M& v, double) { return MX(cosh(Mp(v[0]))); }});
  ops.push_back({"tanh", 1, {D}, no_param, [](const A& a, double) { return tanh(a[0]); },
                 [](const I& a, double) { return tanh(a[0]); }, [](const M& v, double) { return MX(tanh(Mp(v[0]))); }});
  ops.push_back({"tanh_moderate", 1, {Domain::Moderate}, no_param, [](const A& a, double) { return tanh(a[0]); },
                 [](const I& a, double) { return tanh(a[0]); }, [](const M& v, double) { return MX(tanh(Mp(v[0]))); }});
  ops.push_back({"exp2", 1, {Domain::ExpSafe}, no_param, [](const A& a, double) { return exp2(a[0]); },
                 [](const I& a, double) { return exp2(a[0]); }, [](const M& v, double) { return MX(exp2(Mp(v[0]))); }});
  ops.push_back({"log2", 1, {Domain::Pos}, no_param, [](const A& a, double) { return log2(a[0]); },
                 [](const I& a, double) { return log2(a[0]); }, [](const M& v, double) { return MX(log2(Mp(v[0]))); },
                 [](const M& v, double) { return v[0] > 0; }});
  ops.push_back({"log10", 1, {Domain::Pos}, no_param, [](const A& a, double) { return log10(a[0]); },
                 [](const I& a, double) { return log10(a[0]); }, [](const M& v, double) { return MX(log10(Mp(v[0]))); },
                 [](const M& v, double) { return v[0] > 0; }});
  // atan2 on boxes touching the axes: y touching 0 from either side, x >= 0 touching 0 (the origin
  // in the box is outside the domain and skipped).
  ops.push_back({"atan2_axes", 2, {Domain::NonZero, Domain::NonNeg}, no_param,
                 [](const A& a, double) { return atan2(a[0], a[1]); }, [](const I& a, double) { return atan2(a[0], a[1]); },
                 [](const M& v, double) { return MX(atan2(Mp(v[0]), Mp(v[1]))); },
                 [](const M& v, double) { return v[0] != 0 || v[1] != 0; }});
  ops.push_back({"abs", 1, {D}, no_param, [](const A& a, double) { return abs(a[0]); },
                 [](const I& a, double) { return abs(a[0]); }, [](const M& v, double) { return MX(abs(v[0])); }});
  ops.push_back({"min", 2, {D, D}, no_param, [](const A& a, double) { return min(a[0], a[1]); },
                 [](const I& a, double) { return min(a[0], a[1]); }, [](const M& v, double) { return aa::min(v[0], v[1]); }});
  ops.push_back({"max", 2, {D, D}, no_param, [](const A& a, double) { return max(a[0], a[1]); },
                 [](const I& a, double) { return max(a[0], a[1]); }, [](const M& v, double) { return aa::max(v[0], v[1]); }});
  ops.push_back({"floor", 1, {Domain::Moderate}, no_param, [](const A& a, double) { return floor(a[0]); },
                 [](const I& a, double) { return floor(a[0]); }, [](const M& v, double) { return MX(floor(v[0])); }});
  ops.push_back({"ceil", 1, {Domain::Moderate}, no_param, [](const A& a, double) { return ceil(a[0]); },
                 [](const I& a, double) { return ceil(a[0]); }, [](const M& v, double) { return MX(ceil(v[0])); }});
  ops.push_back({"fract", 1, {Domain::Moderate}, no_param, [](const A& a, double) { return fract(a[0]); },
                 [](const I& a, double) { return fract(a[0]); }, [](const M& v, double) { return aa::fract(v[0]); }});
  ops.push_back({"mod", 2, {Domain::Moderate, Domain::NonZero}, no_param, [](const A& a, double) { return mod(a[0], a[1]); },
                 [](const I& a, double) { return mod(a[0], a[1]); }, [](const M& v, double) { return aa::mod(v[0], v[1]); },
                 nonzero});
  ops.push_back({"step", 2, {Domain::Moderate, Domain::Moderate}, no_param,
                 [](const A& a, double) { return step(a[0], a[1]); }, [](const I& a, double) { return step(a[0], a[1]); },
                 [](const M& v, double) { return aa::step(v[0], v[1]); }});
  ops.push_back({"smoothstep", 3, {Domain::Unit, Domain::Unit, Domain::Unit}, no_param,
                 [](const A& a, double) { return smoothstep(a[0], a[1] + 0.5, a[2]); },
                 [](const I& a, double) { return smoothstep(a[0], a[1] + 0.5, a[2]); },
                 [](const M& v, double) { return aa::smoothstep(v[0], MX(v[1] + MX(0.5)), v[2]); }});
  ops.push_back({"clamp", 3, {Domain::Unit, Domain::Unit, Domain::Unit}, no_param,
                 [](const A& a, double) { return clamp(a[0], a[1] - 0.5, a[2] + 0.5); },
                 [](const I& a, double) { return clamp(a[0], a[1] - 0.5, a[2] + 0.5); },
                 [](const M& v, double) { return aa::clamp(v[0], MX(v[1] - MX(0.5)), MX(v[2] + MX(0.5))); }});
  ops.push_back({"mix", 3, {D, D, Domain::Unit}, no_param, [](const A& a, double) { return mix(a[0], a[1], a[2]); },
                 [](const I& a, double) { return mix(a[0], a[1], a[2]); },
                 [](const M& v, double) { return aa::mix(v[0], v[1], v[2]); }});
  // Fused sums of products (dot and cross products): a general pair and a square, and three
  // pairs of shared operands with mixed signs.
  ops.push_back({"sop_mixed", 3, {D, D, D}, no_param,
                 [](const A& a, double) {
                   const Affine* const x[2] = {&a[0], &a[2]};
                   const Affine* const y[2] = {&a[1], &a[2]};
                   const double w[2] = {1.0, -1.0};
                   return aa::sum_of_products(x, y, w);
                 },
                 [](const I& a, double) { return a[0] * a[1] - sqr(a[2]); },
                 [](const M& v, double) { return MX(v[0] * v[1] - v[2] * v[2]); }});
  ops.push_back({"sop_three", 3, {D, D, D}, no_param,
                 [](const A& a, double) {
                   const Affine* const x[3] = {&a[0], &a[1], &a[2]};
                   const Affine* const y[3] = {&a[1], &a[2], &a[0]};
                   const double w[3] = {1.0, 1.0, -1.0};
                   return aa::sum_of_products(x, y, w);
                 },
                 [](const I& a, double) { return a[0] * a[1] + a[1] * a[2] - a[2] * a[0]; },
                 [](const M& v, double) { return MX(v[0] * v[1] + v[1] * v[2] - v[2] * v[0]); }});
  ops.push_back({"sop_squares", 3, {D, D, D}, no_param,
                 [](const A& a, double) {
                   const Affine* const x[3] = {&a[0], &a[1], &a[2]};
                   const double w[3] = {1.0, 1.0, 1.0};
                   return aa::sum_of_products(x, x, w);
                 },
                 [](const I& a, double) { return sqr(a[0]) + sqr(a[1]) + sqr(a[2]); },
                 [](const M& v, double) { return MX(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }});
  for (auto it = ops.end() - 3; it != ops.end(); ++it) it->trial_factor = 8;  // the three sop_ entries
  ops.push_back({"select", 3, {D, D, D}, no_param,
                 [](const A& a, double) { return select(a[0] < a[1], a[1], a[2]); },
                 [](const I& a, double) { return select(a[0] < a[1], a[1], a[2]); },
                 [](const M& v, double) { return v[0] < v[1] ? v[1] : v[2]; }});
  // Comparisons: a certain answer must be right. Encoded as 1 (certainly true), 0 (certainly
  // false), [0, 1] (unknown), checked against the MPFR truth.
  auto encode = [](aa::Bool3 b) {
    return b.is_true() ? Interval(1.0) : b.is_false() ? Interval(0.0) : Interval(0.0, 1.0);
  };
  auto encode_a = [](aa::Bool3 b) {
    return b.is_true() ? Affine(1.0) : b.is_false() ? Affine(0.0) : Affine::from_interval(Interval(0.0, 1.0));
  };
  ops.push_back({"less", 2, {D, D}, no_param, [=](const A& a, double) { return encode_a(a[0] < a[1]); },
                 [=](const I& a, double) { return encode(a[0] < a[1]); },
                 [](const M& v, double) { return MX(v[0] < v[1] ? 1 : 0); }});
  ops.push_back({"less_equal", 2, {D, D}, no_param, [=](const A& a, double) { return encode_a(a[0] <= a[1]); },
                 [=](const I& a, double) { return encode(a[0] <= a[1]); },
                 [](const M& v, double) { return MX(v[0] <= v[1] ? 1 : 0); }});
  // clang-format on
  return ops;
}

struct Tally {
  long trials = 0, skipped = 0, outside_bound = 0, entire = 0, failures = 0;
};

void report(const char* kind, const Op& op, const Tally& t) {
  std::printf(
      "%-8s %-13s trials %7ld  skipped: outside domain %5ld, outside operand bound %5ld;  "
      "whole-line results %5ld  escapes %ld\n",
      kind, op.name, t.trials, t.skipped, t.outside_bound, t.entire, t.failures);
}

Tally run_affine(const Op& op, std::uint64_t seed) {
  Rng rng(seed);
  Tally t;
  for (long trial = 0; trial < kTrialsPerOp * op.trial_factor; ++trial) {
    // K = 4..8: forms are full, every operation condenses (fill()); K = 16 and 32 now and then.
    static constexpr int kBudgets[] = {4, 5, 6, 7, 8, 16, 32};
    AffineContext ctx(kBudgets[rng.integer(0, 6)]);
    FormMaker maker(rng, ctx);
    std::array<Affine, 3> a;
    for (int i = 0; i < op.arity; ++i) a[i] = maker.form(op.domain[i]);
    const double p = op.param(rng);
    const Affine z = op.aa(a, p);
    Noise noise;
    std::array<MX, 3> v;
    bool in_bounds = true;
    for (int i = 0; i < op.arity; ++i) {
      v[i] = aa_test::form_value(a[i], noise, rng, rng.noise());
      // A form stands for the values it takes inside its interval bound (affine.hpp): a noise
      // assignment outside it is no true value of the operand.
      in_bounds = in_bounds && aa_test::interval_contains(a[i].bound(), v[i]);
    }
    if (!in_bounds) {
      ++t.outside_bound;
      continue;
    }
    if (!op.defined(v, p)) {
      ++t.skipped;
      continue;
    }
    const MX truth = op.mp(v, p);
    if (!isfinite(truth)) {
      ++t.skipped;
      continue;
    }
    ++t.trials;
    if (z.is_entire()) ++t.entire;
    const aa_test::Check c = aa_test::affine_contains(z, noise, truth);
    if (!c.ok()) {
      if (++t.failures <= 5) {
        std::printf("ESCAPE affine %s (param %.17g) %s%s%s\n", op.name, p, c.range_ok ? "" : "range ",
                    c.value_ok ? "" : "value ", c.radius_ok ? "" : "radius");
        for (int i = 0; i < op.arity; ++i)
          std::printf("  operand %d: %s\n  value %s\n", i, aa_test::describe(a[i]).c_str(),
                      aa_test::to_string(v[i]).c_str());
        std::printf("  result: %s\n  truth %s\n", aa_test::describe(z).c_str(), aa_test::to_string(truth).c_str());
      }
    }
  }
  return t;
}

Tally run_interval(const Op& op, std::uint64_t seed) {
  Rng rng(seed);
  Tally t;
  for (long trial = 0; trial < kTrialsPerOp * op.trial_factor; ++trial) {
    AffineContext ctx(16);
    FormMaker maker(rng, ctx);
    std::array<Interval, 3> iv;
    std::array<MX, 3> v;
    for (int i = 0; i < op.arity; ++i) {
      iv[i] = sub_interval(maker.form(op.domain[i]).range(), rng);
      v[i] = point_in(iv[i], rng);
    }
    const double p = op.param(rng);
    if (!op.defined(v, p)) {
      ++t.skipped;
      continue;
    }
    const MX truth = op.mp(v, p);
    if (!isfinite(truth)) {
      ++t.skipped;
      continue;
    }
    ++t.trials;
    const Interval z = op.ia(iv, p);
    if (z.is_entire()) ++t.entire;
    if (!aa_test::interval_contains(z, truth)) {
      if (++t.failures <= 5) {
        std::printf("ESCAPE interval %s (param %.17g)\n", op.name, p);
        for (int i = 0; i < op.arity; ++i)
          std::printf("  operand %d: [%.17g, %.17g] point %s\n", i, iv[i].lo(), iv[i].hi(),
                      aa_test::to_string(v[i]).c_str());
        std::printf("  result [%.17g, %.17g] flags %s\n  truth %s\n", z.lo(), z.hi(), aa::to_string(z.flags()).c_str(),
                    aa_test::to_string(truth).c_str());
      }
    }
  }
  return t;
}

#define CONTAINMENT AA_SUITE(Containment)
class CONTAINMENT : public ::testing::TestWithParam<int> {};

TEST_P(CONTAINMENT, AffineAndInterval) {
  static const std::vector<Op> ops = make_ops();
  const Op& op = ops[GetParam()];
  const std::uint64_t seed = 0x5eed0000u + 977u * GetParam() + 1000003u * aa_test::kTrialScale;
  const Tally ta = run_affine(op, seed);
  const Tally ti = run_interval(op, seed + 1);
  report("Affine", op, ta);
  report("Interval", op, ti);
  EXPECT_EQ(ta.failures, 0) << op.name;
  EXPECT_EQ(ti.failures, 0) << op.name;
  // The trials must mostly be real: not skipped, and not vacuous whole-line results.
  EXPECT_GT(ta.trials, kTrialsPerOp / 2) << op.name;
  EXPECT_GT(ti.trials, kTrialsPerOp / 2) << op.name;
  EXPECT_LT(ta.entire, ta.trials / 2) << op.name;
  EXPECT_LT(ti.entire, ti.trials / 2) << op.name;
}

std::string op_name(const ::testing::TestParamInfo<int>& info) {
  static const std::vector<Op> ops = make_ops();
  return ops[info.param].name;
}

INSTANTIATE_TEST_SUITE_P(Ops, CONTAINMENT, ::testing::Range(0, static_cast<int>(make_ops().size())), op_name);

// The libm widening (kLibmUlps = 2) is justified by glibc's documented maximum errors of 1 ulp;
// measure the largest error here and fail above 1 ulp. Also check the widened values contain the
// exact ones.
double ulp_error(double r, const Mp& exact) {
  const double e = static_cast<double>(exact);
  int ex;
  std::frexp(e == 0.0 ? std::numeric_limits<double>::min() : e, &ex);
  const double ulp = std::ldexp(1.0, std::max(ex - 53, -1074));
  return static_cast<double>(abs(Mp(r) - exact) / Mp(ulp));
}

TEST(AA_SUITE(LibmAccuracy), WithinDocumentedUlps) {
  Rng rng(42 + aa_test::kTrialScale);
  const long n = 4000 * aa_test::kTrialScale;
  struct Fn {
    const char* name;
    std::function<double(double, double)> f;
    std::function<Mp(const Mp&, const Mp&)> ref;
    double lo_exp, hi_exp;  // argument magnitude range 10^lo .. 10^hi
    bool positive;
  };
  const std::vector<Fn> fns = {
      {"exp", [](double x, double) { return std::exp(x); }, [](const Mp& x, const Mp&) { return Mp(exp(x)); }, -6, 2.85,
       false},
      {"log", [](double x, double) { return std::log(x); }, [](const Mp& x, const Mp&) { return Mp(log(x)); }, -300,
       300, true},
      {"sin", [](double x, double) { return std::sin(x); }, [](const Mp& x, const Mp&) { return Mp(sin(x)); }, -6, 8,
       false},
      {"cos", [](double x, double) { return std::cos(x); }, [](const Mp& x, const Mp&) { return Mp(cos(x)); }, -6, 8,
       false},
      {"tan", [](double x, double) { return std::tan(x); }, [](const Mp& x, const Mp&) { return Mp(tan(x)); }, -6, 8,
       false},
      {"atan", [](double x, double) { return std::atan(x); }, [](const Mp& x, const Mp&) { return Mp(atan(x)); }, -20,
       20, false},
      {"atan2", [](double x, double y) { return std::atan2(x, y); },
       [](const Mp& x, const Mp& y) { return Mp(atan2(x, y)); }, -20, 20, false},
      {"asin", [](double x, double) { return std::asin(x); }, [](const Mp& x, const Mp&) { return Mp(asin(x)); }, -20,
       0, false},
      {"acos", [](double x, double) { return std::acos(x); }, [](const Mp& x, const Mp&) { return Mp(acos(x)); }, -20,
       0, false},
      {"exp2", [](double x, double) { return std::exp2(x); }, [](const Mp& x, const Mp&) { return Mp(exp2(x)); }, -6,
       3.0, false},
      {"log2", [](double x, double) { return std::log2(x); }, [](const Mp& x, const Mp&) { return Mp(log2(x)); }, -300,
       300, true},
      {"pow", [](double x, double y) { return std::pow(x, y); }, [](const Mp& x, const Mp& y) { return Mp(pow(x, y)); },
       -2, 2, true},
  };
  for (const Fn& fn : fns) {
    double worst = 0.0;
    long escapes = 0;
    for (long i = 0; i < n; ++i) {
      double x = std::pow(10.0, rng.uniform(fn.lo_exp, fn.hi_exp));
      const std::string name = fn.name;
      if ((name == "asin" || name == "acos") && rng.chance(0.5)) x = 1.0 - std::pow(10.0, rng.uniform(-16.0, 0.0));
      if (name == "log2" && rng.chance(0.3)) x = 1.0 + std::pow(10.0, rng.uniform(-15.0, 0.0)) * rng.uniform(-0.5, 0.5);
      if (!fn.positive && rng.chance(0.5)) x = -x;
      double y = (rng.chance(0.5) ? 1.0 : -1.0) * std::pow(10.0, rng.uniform(-3.0, 1.0));
      if (std::string(fn.name) == "pow") y = rng.uniform(-20.0, 20.0);
      const double r = fn.f(x, y);
      const Mp exact = fn.ref(Mp(x), Mp(y));
      if (!std::isfinite(r) || !isfinite(exact)) continue;
      worst = std::max(worst, ulp_error(r, exact));
      if (!(Mp(aa::libm_down(r)) <= exact && exact <= Mp(aa::libm_up(r)))) ++escapes;
    }
    std::printf("libm %-6s max error %.3f ulp over %ld arguments (documented <= 1, widened by %d)\n", fn.name, worst, n,
                aa::kLibmUlps);
    EXPECT_LE(worst, 1.0) << fn.name;
    EXPECT_EQ(escapes, 0) << fn.name;
  }
}

}  // namespace
