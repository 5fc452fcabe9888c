// Numerical stability. Chains of 10^4 operations (10^6 under the stress label) at
// magnitudes from 1e-300 to 1e300 and in the subnormal range, for Affine and Interval: no NaN, no
// crash, bounds finite wherever the true value is (every intermediate stays representable by
// construction), symbol counts never above K, and containment of the MPFR value of the same chain.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "mpfr_support.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa::Interval;
using aa_test::Mp;
using aa_test::MpExact;

constexpr long kChainLength = 10000 * aa_test::kTrialScale;

// One step of a chain at magnitude m (x stays near m in size; y is a second input near m).
// kind 6 picks one of the others from the step number; kind 7 walks the magnitude from 1e-300 to
// 1e300 and back by factors of 1e10 (then m is ignored).
template <class S>
S step_chain(int kind, long i, const S& x, const S& y, double m) {
  using namespace aa;
  if (kind == 6) kind = static_cast<int>((i * 7919) % 6);
  switch (kind) {
    case 0:
      return S(x * 0.75 + y * 0.25);
    case 1:
      return S(S(x * 3.0) / 3.0);
    case 2:
      return S(S(sin(S(x / m))) * m + y * 0.2);  // x/m in [0.5, 2]: sin in (0.47, 1]
    case 3:
      return S(S(exp(S(log(S(x / m))))) * m);
    case 4:
      return S(S(sqrt(sqr(S(x / m)))) * m);
    case 5:
      return S(m / S(m / x));
    case 7: {
      const long phase = i % 120;
      return phase < 30 || phase >= 90 ? S(x * 1e10) : S(x / 1e10);
    }
  }
  return x;
}

const char* kChainNames[] = {"linear", "scale", "sin", "exp-log", "sqrt-sqr", "recip", "mixed", "magnitude walk"};

struct Result {
  long nan = 0, not_finite = 0, over_budget = 0, escapes = 0, checked = 0;
};

void check_affine(const Affine& z, int budget, Result& r) {
  if (std::isnan(z.centre()) || std::isnan(z.error())) ++r.nan;
  for (int k = 0; k < z.size(); ++k)
    if (!std::isfinite(z.coef(k))) ++r.nan;
  const Interval rg = z.range();
  if (std::isnan(rg.lo()) || std::isnan(rg.hi())) ++r.nan;
  if (!rg.is_bounded()) ++r.not_finite;
  if (z.size() > budget) ++r.over_budget;
}

void run_chain(int kind, double m, int budget, const char* label) {
  AffineContext ctx(budget);
  const double e_u = 0.3, e_v = -0.7;  // the noise point followed in MPFR
  double start = m, width = 1e-6;
  if (kind == 7) start = 1.0;
  // x starts in [start (1 - w), start (1 + w)] shifted to 1.25 m so x/m sits in [0.5, 2]
  const double c = (kind == 7) ? start : 1.25 * m;
  const Affine ax = ctx.input(c, c * width, aa::Group::Surface);
  const Affine ay = ctx.input(c, c * width, aa::Group::View);
  Affine x = ax;
  Interval ix = ax.range(), iy = ay.range();
  Mp mx = Mp(c) + Mp(c * width) * e_u, my = Mp(c) + Mp(c * width) * e_v;
  Result ra, ri;
  for (long i = 0; i < kChainLength; ++i) {
    x = step_chain<Affine>(kind, i, x, ay, m);
    ix = step_chain<Interval>(kind, i, ix, iy, m);
    mx = step_chain<Mp>(kind, i, mx, my, m);
    check_affine(x, budget, ra);
    if (std::isnan(ix.lo()) || std::isnan(ix.hi())) ++ri.nan;
    if (!ix.is_bounded()) ++ri.not_finite;
    if (i % 97 == 0 || i + 1 == kChainLength) {
      aa_test::Noise noise;
      noise.value[ax.id(0).bits()] = e_u;
      noise.value[ay.id(0).bits()] = e_v;
      const MpExact truth(mx);
      ++ra.checked;
      ++ri.checked;
      if (!aa_test::affine_contains(x, noise, truth).ok()) ++ra.escapes;
      if (!aa_test::interval_contains(ix, truth)) ++ri.escapes;
    }
  }
  const Interval fr = x.range();
  std::printf(
      "%-15s m=%-8.0e K=%-2d  affine range [%.6e, %.6e] width/|x| %.2e  interval width/|x| %.2e  "
      "(nan %ld+%ld, unbounded %ld+%ld, over K %ld, escapes %ld+%ld of %ld)\n",
      label, m, budget, fr.lo(), fr.hi(), fr.width() / std::fabs(fr.mid()), ix.width() / std::fabs(ix.mid()), ra.nan,
      ri.nan, ra.not_finite, ri.not_finite, ra.over_budget, ra.escapes, ri.escapes, ra.checked);
  EXPECT_EQ(ra.nan + ri.nan, 0) << label << " m=" << m;
  EXPECT_EQ(ra.not_finite + ri.not_finite, 0) << label << " m=" << m;
  EXPECT_EQ(ra.over_budget, 0) << label;
  EXPECT_EQ(ra.escapes + ri.escapes, 0) << label << " m=" << m;
}

#define CHAINS AA_SUITE(Chains)
class CHAINS : public ::testing::TestWithParam<int> {};

TEST_P(CHAINS, StayFiniteAndContain) {
  const int kind = GetParam();
  if (kind == 7) {
    for (int budget : {8, 32}) run_chain(kind, 1.0, budget, kChainNames[kind]);
    return;
  }
  // 1e-310 and 1e-315 are subnormal (35 and 28 significant bits). Deeper down every operation's
  // absolute rounding error of up to one subnormal step is a large fraction of the value (at 4e-320,
  // 13 bits, a chain of 10^4 divisions pushes any enclosure to 0), so the chains stop at 1e-315 and
  // the bottom of the range is tested operation by operation below.
  for (double m : {1e-300, 1e-150, 1.0, 1e150, 1e300, 1e-310, 1e-315})
    run_chain(kind, m, kind == 6 ? 8 : 16, kChainNames[kind]);
}

INSTANTIATE_TEST_SUITE_P(Kinds, CHAINS, ::testing::Range(0, 8));

// Subnormal arithmetic directly: sums, products and quotients at the bottom of the range stay
// enclosed, finite and NaN-free.
TEST(AA_SUITE(Subnormals), ArithmeticStaysEnclosed) {
  AffineContext ctx(8);
  const double d = std::numeric_limits<double>::denorm_min();
  const Affine x = ctx.input(1000 * d, 10 * d, aa::Group::Surface);
  const Affine y = ctx.input(-300 * d, 7 * d, aa::Group::View);
  const Affine ops[] = {x + y,   x - y,     x * y,     x * 0.5,   x / 3.0, sqr(x),
                        sqrt(x), x * 1e300, x / 1e-10, max(x, y), abs(y)};
  aa_test::Noise noise;
  noise.value[x.id(0).bits()] = 0.5;
  noise.value[y.id(0).bits()] = -1.0;
  const MpExact X = MpExact(1000 * d) + MpExact(10 * d) * MpExact(0.5);
  const MpExact Y = MpExact(-300 * d) - MpExact(7 * d);
  const MpExact truths[] = {
      X + Y, X - Y, X * Y, X * 0.5, X / 3, X * X, MpExact(sqrt(Mp(X))), X * MpExact(1e300), X / MpExact(1e-10), X, -Y};
  for (size_t k = 0; k < std::size(ops); ++k) {
    Result r;
    check_affine(ops[k], 8, r);
    EXPECT_EQ(r.nan + r.not_finite, 0) << k;
    EXPECT_TRUE(aa_test::affine_contains(ops[k], noise, truths[k]).ok()) << k << " " << aa_test::describe(ops[k]);
  }
  const Interval ix = x.range(), iy = y.range();
  EXPECT_TRUE(aa_test::interval_contains(ix * iy, X * Y));
  EXPECT_TRUE(aa_test::interval_contains(ix / Interval(3.0), X / 3));
  EXPECT_LE((ix * iy).hi(), 0.0);  // the product of a positive and a negative stays <= 0
}

}  // namespace
