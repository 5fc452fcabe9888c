// Unit tests of the number types: construction, exact cases, flags, budget, provenance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

#include <boost/multiprecision/mpfr.hpp>

#include "aa/aa.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa::Bool3;
using aa::Flag;
using aa::Group;
using aa::Interval;

TEST(Rounding, NextUpDown) {
  EXPECT_EQ(aa::next_up(1.0), std::nextafter(1.0, 2.0));
  EXPECT_EQ(aa::next_down(1.0), std::nextafter(1.0, 0.0));
  EXPECT_EQ(aa::next_up(-1.0), std::nextafter(-1.0, 0.0));
  EXPECT_EQ(aa::next_up(0.0), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(aa::next_up(-0.0), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(aa::next_down(0.0), -std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(aa::next_up(aa::kInf), aa::kInf);
  EXPECT_EQ(aa::next_down(aa::kInf), aa::kMaxDouble);
  EXPECT_EQ(aa::next_up(-aa::kInf), -aa::kMaxDouble);
  EXPECT_EQ(aa::next_up(-std::numeric_limits<double>::denorm_min()), 0.0);
  EXPECT_TRUE(std::isnan(aa::next_up(std::nan(""))));
}

TEST(Rounding, DirectedSumsAreTight) {
  EXPECT_EQ(aa::add_down(1.0, 2.0), 3.0);
  EXPECT_EQ(aa::add_up(1.0, 2.0), 3.0);
  // 1 + 2^-60 is not representable: the bounds bracket it by one ulp.
  EXPECT_EQ(aa::add_down(1.0, 0x1p-60), 1.0);
  EXPECT_EQ(aa::add_up(1.0, 0x1p-60), aa::next_up(1.0));
  EXPECT_EQ(aa::add_down(aa::kMaxDouble, aa::kMaxDouble), aa::kMaxDouble);
  EXPECT_EQ(aa::add_up(aa::kMaxDouble, aa::kMaxDouble), aa::kInf);
}

TEST(Interval, BasicArithmetic) {
  const Interval a(1.0, 2.0), b(-3.0, 4.0);
  const Interval s = a + b;
  EXPECT_EQ(s.lo(), -2.0);
  EXPECT_EQ(s.hi(), 6.0);
  const Interval p = a * b;
  EXPECT_LE(p.lo(), -6.0);
  EXPECT_GE(p.hi(), 8.0);
  EXPECT_LT(p.hi(), 8.000001);
  const Interval q = a / Interval(2.0, 4.0);
  EXPECT_LE(q.lo(), 0.25);
  EXPECT_GE(q.hi(), 1.0);
  EXPECT_TRUE((Interval(0.0, 0.0) * Interval::entire()).contains(0.0));
  EXPECT_EQ((Interval(0.0, 0.0) * Interval::entire()).hi(), 0.0);
}

TEST(Interval, DegenerateInputsGiveFlagsNotNaN) {
  const Interval d = Interval(1.0, 2.0) / Interval(-1.0, 1.0);
  EXPECT_TRUE(d.is_entire());
  EXPECT_TRUE(d.flags().has(Flag::DivisionByZero));
  const Interval s = sqrt(Interval(-1.0, 4.0));
  EXPECT_TRUE(s.flags().has(Flag::DomainClipped));
  EXPECT_EQ(s.lo(), 0.0);
  EXPECT_GE(s.hi(), 2.0);
  const Interval l = log(Interval(-1.0, 1.0));
  EXPECT_TRUE(l.flags().has(Flag::DomainClipped));
  EXPECT_EQ(l.lo(), -aa::kInf);
  const Interval n(std::nan(""));
  EXPECT_TRUE(n.is_entire());
  EXPECT_TRUE(n.flags().has(Flag::NonFiniteInput));
  const Interval o = exp(Interval(1.0, 1000.0));
  EXPECT_TRUE(o.flags().has(Flag::Overflow));
  EXPECT_EQ(o.hi(), aa::kInf);
  // flags travel
  EXPECT_TRUE((d + Interval(1.0)).flags().has(Flag::DivisionByZero));
}

TEST(Interval, Comparisons) {
  EXPECT_TRUE((Interval(1.0, 2.0) < Interval(3.0, 4.0)).is_true());
  EXPECT_TRUE((Interval(3.0, 4.0) < Interval(1.0, 3.0)).is_false());
  EXPECT_TRUE((Interval(1.0, 3.0) < Interval(2.0, 4.0)).is_unknown());
  EXPECT_TRUE((Interval(1.0, 2.0) <= 2.0).is_true());
  EXPECT_TRUE((Interval(1.0, 2.0) < 2.0).is_unknown());
  const Interval j = select(Interval(0.0, 1.0) < 0.5, Interval(1.0), Interval(3.0));
  EXPECT_EQ(j.lo(), 1.0);
  EXPECT_EQ(j.hi(), 3.0);
  EXPECT_TRUE(j.flags().has(Flag::Discontinuity));
}

TEST(Interval, TrigonometryFindsExtrema) {
  const Interval s = sin(Interval(0.0, 3.5));
  EXPECT_EQ(s.hi(), 1.0);
  EXPECT_LT(s.lo(), std::sin(3.5));
  EXPECT_GT(s.lo(), std::sin(3.5) - 1e-15);
  const Interval c = cos(Interval(1.0, 4.0));
  EXPECT_EQ(c.lo(), -1.0);
  EXPECT_GT(c.hi(), std::cos(1.0) - 1e-15);
  EXPECT_LT(c.hi(), std::cos(1.0) + 1e-15);
  EXPECT_TRUE(tan(Interval(1.0, 2.0)).is_entire());
  EXPECT_TRUE(tan(Interval(1.0, 2.0)).flags().has(Flag::DivisionByZero));
}

TEST(Affine, InputsAndCoefficients) {
  AffineContext ctx(8);
  const Affine u = ctx.input(0.5, 0.5, Group::Surface);
  const Affine v = ctx.input(Interval(2.0, 3.0), Group::Light);
  EXPECT_EQ(u.size(), 1);
  EXPECT_TRUE(u.id(0).is_input());
  EXPECT_EQ(u.id(0).mask(), aa::mask_of(Group::Surface));
  EXPECT_EQ(u.coefficient(u.id(0)), 0.5);
  const Affine w = 3.0 * u - 2.0 * v + 1.0;
  EXPECT_EQ(w.coefficient(u.id(0)), 1.5);
  EXPECT_EQ(w.coefficient(v.id(0)), -1.0);
  EXPECT_EQ(w.context(), &ctx);
  const Interval r = u.range();
  EXPECT_EQ(r.lo(), 0.0);
  EXPECT_EQ(r.hi(), 1.0);
}

TEST(Affine, CorrelationsCancel) {
  AffineContext ctx(16);
  const Affine x = ctx.input(0.5, 0.5, Group::Surface);
  const Affine zero = x - x;
  EXPECT_EQ(zero.range().lo(), 0.0);
  EXPECT_EQ(zero.range().hi(), 0.0);
  const Interval r = (x * (1.0 - x)).range();
  EXPECT_LE(r.lo(), 0.0);
  EXPECT_GE(r.hi(), 0.25);
  EXPECT_LT(r.hi(), 0.25 + 1e-12);  // x (1 - x) over [0, 1]: the improved product is exact here
  EXPECT_GT(r.lo(), -1e-12);
}

TEST(Affine, DegenerateInputs) {
  AffineContext ctx(8);
  const Affine x = ctx.input(0.0, 1.0, Group::Surface);
  const Affine d = 1.0 / x;
  EXPECT_TRUE(d.is_entire());
  EXPECT_TRUE(d.flags().has(Flag::DivisionByZero));
  EXPECT_TRUE(d.range().is_entire());
  EXPECT_TRUE(sqrt(x).flags().has(Flag::DomainClipped));
  EXPECT_TRUE(log(x).is_entire());
  EXPECT_TRUE(exp(x * 1000.0).flags().has(Flag::Overflow));
  const Affine n(std::nan(""));
  EXPECT_TRUE(n.is_entire());
  EXPECT_TRUE(n.flags().has(Flag::NonFiniteInput));
  EXPECT_TRUE((n + x).is_entire());
  EXPECT_TRUE(ctx.input(std::nan(""), 1.0, Group::View).flags().has(Flag::NonFiniteInput));
}

TEST(Affine, BudgetCondensesSmallestDerivedSymbols) {
  AffineContext ctx(4);
  const Affine u = ctx.input(0.5, 0.5, Group::Surface);
  const Affine v = ctx.input(0.5, 0.25, Group::View);
  Affine acc = u;
  for (int i = 0; i < 20; ++i) {
    // each round adds two derived symbols (sin, and the product): beyond K = 4 they condense
    acc = 0.5 * acc + 0.01 * sin(u * (i + 1.0)) * v + 0.1 * v;
    ASSERT_LE(acc.size(), 4);
  }
  // The two inputs are never condensed.
  EXPECT_NE(acc.coefficient(u.id(0)), 0.0);
  EXPECT_NE(acc.coefficient(v.id(0)), 0.0);
  EXPECT_GT(acc.error(), 0.0);
  EXPECT_THROW(ctx.set_max_symbols(1), std::invalid_argument);
  ctx.input(0.0, 1.0, Group::Light);
  ctx.input(0.0, 1.0, Group::Light);
  EXPECT_THROW(ctx.input(0.0, 1.0, Group::Light), std::length_error);
}

// No global state: threads with their own contexts compute exactly what one thread computes.
TEST(Affine, ThreadsWithOwnContextsAgree) {
  auto work = [](int seed) {
    AffineContext ctx(16);
    const Affine u = ctx.input(0.1 * seed, 0.05, Group::Surface), v = ctx.input(0.3, 0.02, Group::Light);
    Affine acc = u;
    for (int i = 0; i < 200; ++i) acc = sin(acc * 1.3 + v) * 0.9 + sqrt(sqr(u) + 1.0) * 0.05;
    const Interval r = acc.range();
    return std::pair{r.lo(), r.hi()};
  };
  std::vector<std::pair<double, double>> serial, parallel(8);
  for (int t = 0; t < 8; ++t) serial.push_back(work(t));
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) threads.emplace_back([&, t] { parallel[t] = work(t); });
  for (auto& th : threads) th.join();
  EXPECT_EQ(serial, parallel);
}

TEST(Affine, ContextsMustNotMix) {
  AffineContext a, b;
  const Affine x = a.input(0.0, 1.0, Group::Surface);
  const Affine y = b.input(0.0, 1.0, Group::Surface);
  EXPECT_THROW(x + y, std::invalid_argument);
  EXPECT_NO_THROW(x + Affine(2.0));
}

TEST(Affine, ProvenanceAttributesWidth) {
  AffineContext ctx(16);
  const Affine u = ctx.input(0.5, 0.5, Group::Surface);
  const Affine l = ctx.input(0.0, 0.1, Group::Light);
  const Affine f = 2.0 * u + l;
  const aa::GroupWidths w = width_by_group(f);
  EXPECT_DOUBLE_EQ(w[Group::Surface], 2.0);
  EXPECT_DOUBLE_EQ(w[Group::Light], 0.2);
  EXPECT_EQ(w[Group::View], 0.0);
  const Affine g = sin(u) * exp(l);  // derived symbols carry Surface|Light
  const aa::GroupWidths wg = width_by_group(g);
  EXPECT_GT(wg[Group::Surface], 0.0);
  EXPECT_GT(wg[Group::Light], 0.0);
  EXPECT_EQ(wg[Group::View], 0.0);
  EXPECT_NEAR(wg.total(), 2.0 * g.radius(), 1e-12);  // the affine width (range() may be narrower: bound)
  EXPECT_TRUE(depends_on(g, aa::mask_of(Group::Light)));
  EXPECT_FALSE(depends_on(sin(u), aa::mask_of(Group::Light)));
  // An unknown comparison carries its groups into select's join.
  const Affine s = select(l < 0.0, Affine(1.0), Affine(2.0));
  EXPECT_TRUE(depends_on(s, aa::mask_of(Group::Light)));
  EXPECT_TRUE(s.flags().has(Flag::Discontinuity));
}

TEST(Affine, SelectJoinContainsBothSides) {
  AffineContext ctx(16);
  const Affine u = ctx.input(0.5, 0.5, Group::Surface);
  const Affine a = 2.0 * u + 1.0, b = sin(u);
  const Affine j = select(Bool3::unknown(), a, b);
  for (double e = -1.0; e <= 1.0; e += 0.125) {
    auto noise = [&](aa::SymbolId s) { return s == u.id(0) ? e : 0.0; };
    const Interval jv = j.evaluate([&](aa::SymbolId s) { return s == u.id(0) ? e : 0.0; });
    // the join's value set at this assignment (its own new symbol free) contains a(e) and b(e)
    const double rest = jv.rad() + 2.0 * std::fabs(j.coef(j.size() - 1));
    EXPECT_LE(std::fabs(a.evaluate(noise).mid() - jv.mid()), rest);
    EXPECT_LE(std::fabs(std::sin(0.5 + 0.5 * e) - jv.mid()), rest);
  }
}

TEST(PointTypes, SameDefinitions) {
  EXPECT_EQ(aa::step(0.5, 0.25), 0.0);
  EXPECT_EQ(aa::step(0.5, 0.5), 1.0);
  EXPECT_EQ(aa::smoothstep(0.0, 1.0, 0.5), 0.5);
  EXPECT_EQ(aa::smoothstep(1.0, 1.0, 1.0), 1.0);
  EXPECT_EQ(aa::smoothstep(1.0, 1.0, 0.5), 0.0);
  EXPECT_EQ(aa::clamp(2.0, 0.0, 1.0), 1.0);
  EXPECT_EQ(aa::mix(1.0, 3.0, 0.5), 2.0);
  EXPECT_EQ(aa::fract(-0.25), 0.75);
  EXPECT_EQ(aa::mod(-0.5, 1.0), 0.5);
  EXPECT_EQ(aa::select(true, 1.0, 2.0), 1.0);
  EXPECT_EQ(aa::sqr(3.0), 9.0);
  EXPECT_EQ(aa::recip(4.0), 0.25);
  EXPECT_EQ(aa::lower(2.0), 2.0);
  EXPECT_TRUE(aa::to_interval(0.1).contains(0.1));
}

using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<200>, boost::multiprecision::et_off>;
using MpEt = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<200>>;

TEST(PointTypes, WorkWithMpfr) {
  const Mp x("0.3");
  EXPECT_EQ(aa::step(Mp(0.5), x), Mp(0));
  EXPECT_EQ(aa::step(0.25, x), Mp(1));
  const Mp s = aa::smoothstep(0.0, 1.0, x);
  EXPECT_EQ(s, x * x * (3 - 2 * x));
  EXPECT_EQ(aa::clamp(x, 0.5, 1.0), Mp(0.5));
  EXPECT_EQ(aa::mix(Mp(1), Mp(3), x), (1 - x) * 1 + x * 3);
  EXPECT_EQ(aa::fract(Mp("-0.25")), Mp("0.75"));
  EXPECT_EQ(aa::mod(Mp("-0.5"), 1.0), Mp("0.5"));
  EXPECT_EQ(aa::select(false, x, 2.0), Mp(2));
  EXPECT_EQ(aa::min(x, 1.0), x);
  EXPECT_EQ(aa::max(x, 1.0), Mp(1));
  EXPECT_EQ(aa::sqr(x), x * x);
  const Interval r = aa::to_interval(x);
  EXPECT_LT(Mp(r.lo()), x);  // 0.3 is not a double: strictly inside
  EXPECT_GT(Mp(r.hi()), x);
  EXPECT_EQ(aa::next_up(r.lo()), r.hi());
  // default (expression-template) numbers work when passed as named values
  const MpEt y("0.75");
  const MpEt t = aa::smoothstep(MpEt(0), MpEt(1), y);
  EXPECT_EQ(t, y * y * (3 - 2 * y));
  EXPECT_EQ(aa::step(0.5, y), MpEt(1));
}

}  // namespace

// Every Interval result is a valid interval (lo <= hi, no NaN, never lo = +inf or hi = -inf) for
// the edge operands of every function: points at 0 (both signs), at the largest double, at the
// smallest subnormal, half-lines, the whole line. pow(x, p) with p < 0 at [0, 0] used to give
// [+inf, +inf], and then p - p had NaN bounds.
TEST(Interval, EveryResultIsAValidInterval) {
  using aa::kInf;
  using aa::kMaxDouble;
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<Interval> edges = {Interval(0.0),
                                       Interval(-0.0),
                                       Interval(-0.0, 0.0),
                                       Interval(tiny),
                                       Interval(-tiny, tiny),
                                       Interval(kMaxDouble),
                                       Interval(-kMaxDouble),
                                       Interval(kMaxDouble, kInf),
                                       Interval(-kInf, -kMaxDouble),
                                       Interval(-kInf, kInf),
                                       Interval(0.0, kInf),
                                       Interval(-kInf, 0.0),
                                       Interval(-1.0, 0.0),
                                       Interval(0.0, 1.0),
                                       Interval(1e308, kMaxDouble),
                                       Interval(-2.0, 3.0),
                                       Interval(709.0, 710.0),
                                       Interval(-1e300, 1e300),
                                       Interval(1e15, 1e15 + 2.0)};
  auto valid = [](const Interval& r) {
    return !std::isnan(r.lo()) && !std::isnan(r.hi()) && r.lo() <= r.hi() && r.lo() != kInf && r.hi() != -kInf;
  };
  long checked = 0;
  auto check = [&](const Interval& r, const char* what, const Interval& a, const Interval& b) {
    ++checked;
    EXPECT_TRUE(valid(r)) << what << " of [" << a.lo() << ", " << a.hi() << "] and [" << b.lo() << ", " << b.hi()
                          << "] gives [" << r.lo() << ", " << r.hi() << "]";
    const Interval d = r - r;  // must stay valid too
    EXPECT_TRUE(valid(d)) << what << ": r - r";
  };
  const double exponents[] = {-3.0, -2.5, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 2.5, 3.0, 1e9 + 0.5};
  for (const Interval& a : edges) {
    const Interval none(0.0);
    check(-a, "neg", a, none);
    check(sqr(a), "sqr", a, none);
    check(sqrt(a), "sqrt", a, none);
    check(recip(a), "recip", a, none);
    check(abs(a), "abs", a, none);
    check(exp(a), "exp", a, none);
    check(log(a), "log", a, none);
    check(sin(a), "sin", a, none);
    check(cos(a), "cos", a, none);
    check(tan(a), "tan", a, none);
    check(atan(a), "atan", a, none);
    check(asin(a), "asin", a, none);
    check(acos(a), "acos", a, none);
    check(sinh(a), "sinh", a, none);
    check(cosh(a), "cosh", a, none);
    check(tanh(a), "tanh", a, none);
    check(exp2(a), "exp2", a, none);
    check(log2(a), "log2", a, none);
    check(log10(a), "log10", a, none);
    check(floor(a), "floor", a, none);
    check(ceil(a), "ceil", a, none);
    check(fract(a), "fract", a, none);
    for (double p : exponents) {
      check(pow(a, p), "pow(x, p)", a, Interval(p));
      if (p == std::trunc(p)) check(pow(a, static_cast<int>(p)), "pow(x, n)", a, Interval(p));
    }
    for (const Interval& b : edges) {
      check(a + b, "+", a, b);
      check(a - b, "-", a, b);
      check(a * b, "*", a, b);
      check(a / b, "/", a, b);
      check(pow(a, b), "pow(x, y)", a, b);
      check(atan2(a, b), "atan2", a, b);
      check(min(a, b), "min", a, b);
      check(max(a, b), "max", a, b);
      check(mod(a, b), "mod", a, b);
      check(step(a, b), "step", a, b);
      check(smoothstep(a, b, Interval(0.5)), "smoothstep", a, b);
      check(clamp(Interval(0.5), a, b), "clamp", a, b);
      check(mix(a, b, Interval(0.0, 1.0)), "mix", a, b);
    }
  }
  EXPECT_GT(checked, 5000);
}

namespace {

// The special cases of IEEE 1788 atan2 off the branch cut and the origin are tight; the cut and
// a box containing the origin keep both ends (a point evaluation at (+-0, -0) gives +-pi, at
// (+-0, +0) gives 0).
TEST(IntervalAtan2, AxesTightCutAndOriginConservative) {
  using aa::Interval;
  const double half_pi = std::numbers::pi / 2, pi = std::numbers::pi;
  auto is = [](const Interval& r, double lo, double hi) { return r.lo() == lo && r.hi() == hi; };
  auto whole = [&](const Interval& r) {
    return r.lo() <= -pi && r.hi() >= pi && r.flags().has(aa::Flag::Discontinuity);
  };
  const Interval zero(0.0), pos(0.0, aa::kInf), unit(0.0, 1.0);
  EXPECT_TRUE(is(atan2(zero, Interval(0.1, 1.0)), 0.0, 0.0));
  EXPECT_TRUE(is(atan2(Interval(0.5, 1.0), zero), half_pi, aa::next_up(half_pi)));
  EXPECT_TRUE(is(atan2(Interval(-2.0, -0.5), zero), -aa::next_up(half_pi), -half_pi));
  EXPECT_TRUE(is(atan2(Interval(0.1, 1.0), Interval::entire()), 0.0, aa::next_up(pi)));
  // Boxes containing the origin.
  EXPECT_TRUE(whole(atan2(zero, pos)));
  EXPECT_TRUE(whole(atan2(Interval(-2.0, 0.0), unit)));
  EXPECT_TRUE(whole(atan2(Interval(0.0, 1.0), zero)));
  EXPECT_TRUE(whole(atan2(Interval::entire(), unit)));
  EXPECT_TRUE(whole(atan2(zero, zero)));
  // The cut: atan2(+0, x < 0) = pi but atan2(-0, x < 0) = -pi, so both stay.
  const Interval cut = atan2(zero, Interval(-2.0, -0.1));
  EXPECT_LE(cut.lo(), -pi);
  EXPECT_GE(cut.hi(), pi);
  EXPECT_TRUE(cut.flags().has(aa::Flag::Discontinuity));
}

// The added functions: exact cases, domain clipping, poles, and Affine forms that follow the
// input (slope near f'(centre), range no wider than interval arithmetic's).
TEST(ShaderFunctions, ExactCasesDomainsAndSlopes) {
  using aa::Interval;
  EXPECT_EQ(asin(Interval(0.0)).lo(), 0.0);
  EXPECT_EQ(acos(Interval(1.0)).hi(), 0.0);
  EXPECT_EQ(exp2(Interval(3.0)).lo(), 8.0);
  EXPECT_EQ(exp2(Interval(3.0)).hi(), 8.0);
  EXPECT_EQ(log2(Interval(0.125)).lo(), -3.0);
  EXPECT_EQ(log10(Interval(1000.0)).hi(), 3.0);
  EXPECT_EQ(sinh(Interval(0.0)).hi(), 0.0);
  EXPECT_EQ(cosh(Interval(0.0)).lo(), 1.0);
  EXPECT_EQ(tanh(Interval(0.0)).lo(), 0.0);
  EXPECT_TRUE(asin(Interval(0.5, 2.0)).flags().has(aa::Flag::DomainClipped));
  EXPECT_TRUE(acos(Interval(-3.0, -2.0)).flags().has(aa::Flag::DomainClipped));
  EXPECT_LE(acos(Interval(-3.0, -2.0)).lo(), std::numbers::pi);
  EXPECT_EQ(log2(Interval(0.0, 1.0)).lo(), -aa::kInf);
  EXPECT_TRUE(log10(Interval(-1.0, 1.0)).flags().has(aa::Flag::DomainClipped));
  EXPECT_TRUE(sinh(Interval(700.0, 800.0)).flags().has(aa::Flag::Overflow));
  EXPECT_EQ(tanh(Interval(-aa::kInf, aa::kInf)).lo(), -1.0);
  EXPECT_LE(cosh(Interval(-1.0, 2.0)).lo(), 1.0);

  struct Case {
    const char* name;
    aa::Affine (*fa)(const aa::Affine&);
    Interval (*fi)(const Interval&) noexcept;
    double (*df)(double);
    double centre, radius;
  };
  const Case cases[] = {
      {"asin", aa::asin, aa::asin, [](double t) { return 1.0 / std::sqrt(1.0 - t * t); }, 0.3, 0.05},
      {"acos", aa::acos, aa::acos, [](double t) { return -1.0 / std::sqrt(1.0 - t * t); }, -0.6, 0.05},
      {"sinh", aa::sinh, aa::sinh, [](double t) { return std::cosh(t); }, 1.5, 0.05},
      {"sinh0", aa::sinh, aa::sinh, [](double t) { return std::cosh(t); }, 0.01, 0.05},
      {"cosh", aa::cosh, aa::cosh, [](double t) { return std::sinh(t); }, -2.0, 0.05},
      {"tanh", aa::tanh, aa::tanh, [](double t) { return 1.0 - std::tanh(t) * std::tanh(t); }, 0.4, 0.05},
      {"exp2", aa::exp2, aa::exp2, [](double t) { return std::exp2(t) * std::numbers::ln2; }, 3.0, 0.05},
      {"log2", aa::log2, aa::log2, [](double t) { return 1.0 / (t * std::numbers::ln2); }, 5.0, 0.05},
      {"log10", aa::log10, aa::log10, [](double t) { return 1.0 / (t * std::numbers::ln10); }, 0.2, 0.01},
  };
  {
    aa::AffineContext ctx(8);
    const aa::Affine x = ctx.input(0.8, 0.5, aa::Group::Surface);  // [0.3, 1.3]: clipped at 1
    const aa::Affine z = aa::asin(x);
    EXPECT_TRUE(z.flags().has(aa::Flag::DomainClipped));
    EXPECT_LE(z.range().hi(), aa::next_up(std::numbers::pi / 2));
    EXPECT_TRUE(aa::acos(x).flags().has(aa::Flag::DomainClipped));
    EXPECT_TRUE(aa::log2(x - 1.0).is_entire());
    const aa::Affine y = ctx.input(0.0, 1.0, aa::Group::Surface), w = ctx.input(0.5, 0.5, aa::Group::Surface);
    EXPECT_TRUE(aa::atan2(y, w).flags().has(aa::Flag::Discontinuity));  // the origin is in the box
  }
  for (const Case& c : cases) {
    aa::AffineContext ctx(8);
    const aa::Affine x = ctx.input(c.centre, c.radius, aa::Group::Surface);
    const aa::Affine z = c.fa(x);
    const double slope = z.coefficient(x.id(0)) / c.radius;
    EXPECT_NEAR(slope, c.df(c.centre), 0.02 * std::fabs(c.df(c.centre))) << c.name;
    const Interval iv = c.fi(Interval(c.centre - c.radius, c.centre + c.radius));
    EXPECT_LE(z.range().hi() - z.range().lo(), (iv.hi() - iv.lo()) * (1.0 + 1e-9)) << c.name;
    // The correlation is kept: f(x) - slope x is much narrower than f(x).
    const aa::Affine d = z - x * slope;
    EXPECT_LT(d.range().hi() - d.range().lo(), 0.1 * (iv.hi() - iv.lo())) << c.name;
  }
}

}  // namespace

// Monotone functions keep the linear part of their argument: their exact range is always a little
// narrower than a Taylor form's, and choosing between the two by whole width gave the interval
// range on a fresh symbol every time (a smoothstep then had no slope at all, and a texel's mean
// could be bounded no better than its range).
TEST(ShaderFunctions, MonotoneFunctionsKeepTheirSlope) {
  struct Case {
    const char* name;
    aa::Affine (*fa)(const aa::Affine&);
    double (*f)(double);
    double (*df)(double);
    double centre, radius;
  };
  const Case cases[] = {
      {"smoothstep", [](const aa::Affine& x) { return aa::smoothstep(aa::Affine(0.0), aa::Affine(0.8), x); },
       [](double t) { return aa::smoothstep(0.0, 0.8, t); },
       [](double t) {
         const double w = t / 0.8;
         return 6.0 * w * (1.0 - w) / 0.8;
       },
       0.2, 0.01},
      {"smoothstep-falling-edge",
       [](const aa::Affine& x) { return aa::smoothstep(aa::Affine(0.83), aa::Affine(1.0), x); },
       [](double t) { return aa::smoothstep(0.83, 1.0, t); },
       [](double t) {
         const double w = (t - 0.83) / 0.17;
         return 6.0 * w * (1.0 - w) / 0.17;
       },
       0.9, 0.01},
      {"atan", aa::atan, [](double t) { return std::atan(t); }, [](double t) { return 1.0 / (1.0 + t * t); }, 0.5,
       0.05},
      {"tan", aa::tan, [](double t) { return std::tan(t); }, [](double t) { return 1.0 + std::tan(t) * std::tan(t); },
       0.3, 0.05},
  };
  for (const Case& c : cases) {
    aa::AffineContext ctx(8);
    const aa::Affine x = ctx.input(c.centre, c.radius, aa::Group::Surface);
    const aa::Affine z = c.fa(x);
    const double slope = z.coefficient(x.id(0)) / c.radius;
    EXPECT_NEAR(slope, c.df(c.centre), 0.02 * std::fabs(c.df(c.centre))) << c.name;
    // What is not linear in x is second order: far below the range's width.
    const double width = std::fabs(c.f(c.centre + c.radius) - c.f(c.centre - c.radius));
    EXPECT_LT(z.radius() - std::fabs(z.coefficient(x.id(0))), 0.05 * width) << c.name;
    // And the form still holds the function at every point, its range no wider than needed.
    for (int k = 0; k <= 20; ++k) {
      const double e = -1.0 + k / 10.0, v = c.f(c.centre + c.radius * e);
      const double lin = z.centre() + z.coefficient(x.id(0)) * e,
                   other = z.radius() - std::fabs(z.coefficient(x.id(0)));
      EXPECT_LE(lin - other, v + 1e-15) << c.name << " at " << e;
      EXPECT_GE(lin + other, v - 1e-15) << c.name << " at " << e;
    }
  }
}
