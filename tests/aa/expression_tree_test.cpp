// Random expression trees of depth up to 30 over all operations, evaluated as
// Affine, Interval and MPFR at random points of a box; containment holds for both range types.
// On correlated expressions Affine is tighter than Interval by the margins stated below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "mpfr_support.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa::Interval;
using aa_test::Mp;
using aa_test::MpExact;
using aa_test::Noise;
using aa_test::Rng;

// Operations of the trees. Domain-restricted functions appear with guards built from other
// operations (sqrt(|a|), log(a^2 + 1/2), ...) so that every point of every box is in the domain.
// clang-format off
// a list: kept as written
enum class Op {
  Var, Const, Neg, Add, Sub, Mul, Div, AddC, MulC, Recip, Sqr, Sqrt, PowInt, PowReal, Exp, Log, Sin, Cos, Tan,
  Atan, Atan2, Abs, Min, Max, Floor, Ceil, Fract, Mod, Step, Smoothstep, Clamp, Mix, Select, Count
};
// clang-format on
constexpr int kArity[] = {0, 0, 1, 2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
                          1, 1, 1, 2, 1, 2, 2, 1, 1, 1, 2, 2, 2, 1, 3, 2};
static_assert(sizeof(kArity) / sizeof(int) == static_cast<int>(Op::Count));

struct Node {
  Op op;
  int child[3] = {-1, -1, -1};
  double param = 0.0;
};

struct Tree {
  std::vector<Node> nodes;
  int root = -1;
  int depth = 0;
};

// Largest magnitude of an intermediate MPFR value of the last reference evaluation (it scales
// the reference's own rounding error, see the containment test).
double g_reference_magnitude = 0.0;

template <class S>
S eval_node(const Tree& t, int i, const std::array<S, 3>& vars);

template <class S>
S eval(const Tree& t, int i, const std::array<S, 3>& vars) {
  S v = eval_node<S>(t, i, vars);
  if constexpr (std::is_same_v<S, Mp>)
    g_reference_magnitude = std::max(g_reference_magnitude, std::fabs(static_cast<double>(v)));
  return v;
}

template <class S>
S eval_node(const Tree& t, int i, const std::array<S, 3>& vars) {
  using namespace aa;
  using std::abs;
  const Node& n = t.nodes[i];
  auto c = [&](int k) { return eval<S>(t, n.child[k], vars); };
  switch (n.op) {
    case Op::Var:
      return vars[static_cast<int>(n.param)];
    case Op::Const:
      return S(n.param);
    case Op::Neg:
      return S(-c(0));
    case Op::Add:
      return S(c(0) + c(1));
    case Op::Sub:
      return S(c(0) - c(1));
    case Op::Mul:
      return S(c(0) * c(1));
    case Op::Div:
      return S(c(0) / S(sqr(c(1)) + 0.5));
    case Op::AddC:
      return S(c(0) + n.param);
    case Op::MulC:
      return S(c(0) * n.param);
    case Op::Recip:
      return recip(S(sqr(c(0)) + 0.25));
    case Op::Sqr:
      return sqr(c(0));
    case Op::Sqrt:
      return S(sqrt(S(abs(c(0)))));
    case Op::PowInt:
      return S(pow(c(0), static_cast<int>(n.param)));
    case Op::PowReal:
      return S(pow(S(abs(c(0))), n.param));
    case Op::Exp:
      return S(exp(clamp(c(0), S(-6.0), S(6.0))));
    case Op::Log:
      return S(log(S(sqr(c(0)) + 0.5)));
    case Op::Sin:
      return S(sin(c(0)));
    case Op::Cos:
      return S(cos(c(0)));
    case Op::Tan:
      return S(tan(clamp(c(0), S(-1.3), S(1.3))));
    case Op::Atan:
      return S(atan(c(0)));
    case Op::Atan2:
      return S(atan2(c(0), c(1)));
    case Op::Abs:
      return S(abs(c(0)));
    case Op::Min:
      return S(min(c(0), c(1)));
    case Op::Max:
      return S(max(c(0), c(1)));
    case Op::Floor:
      return S(floor(c(0)));
    case Op::Ceil:
      return S(ceil(c(0)));
    case Op::Fract:
      return S(fract(c(0)));
    case Op::Mod:
      return S(mod(c(0), S(sqr(c(1)) + 0.5)));
    case Op::Step:
      return S(step(c(1), c(0)));
    case Op::Smoothstep: {
      const S e0 = c(1);
      return S(smoothstep(e0, S(e0 + 1.0), c(0)));
    }
    case Op::Clamp:
      return S(clamp(c(0), S(-1.0), S(1.0)));
    case Op::Mix: {
      // The reference computes mix as a + t (b - a): the same real function as (1 - t) a + t b,
      // but exact when a == b, as Affine's mix is. Otherwise its 200-bit rounding can flip a
      // comparison that mix(x, x, t) == x feeds into (step(x, mix(x, x, t)) is exactly 1).
      const S a = c(0), b = c(1), t = S(sqr(S(sin(c(2)))));
      if constexpr (std::is_same_v<S, Mp>)
        return S(a + t * (b - a));
      else
        return S(mix(a, b, t));
    }
    case Op::Select: {
      const S a = c(0), b = c(1);
      return S(select(a < b, a, S(b * 0.5)));
    }
    case Op::Count:
      break;
  }
  return S(0.0);
}

}  // namespace
// pow for MPFR with an integer exponent (found by ADL from eval<Mp>).
namespace boost::multiprecision {
inline aa_test::Mp pow(const aa_test::Mp& x, int n) { return pow(x, aa_test::Mp(n)); }
}  // namespace boost::multiprecision
namespace {

class TreeMaker {
 public:
  explicit TreeMaker(Rng& rng) : rng_(rng) {}
  Tree make(int depth, int vars) {
    Tree t;
    t.depth = depth;
    vars_ = vars;
    t.root = chain(t, depth);
    return t;
  }

 private:
  int leaf(Tree& t) {
    Node n;
    if (rng_.chance(0.75)) {
      n.op = Op::Var;
      n.param = rng_.integer(0, vars_ - 1);
    } else {
      n.op = Op::Const;
      n.param = rng_.uniform(-2.0, 2.0);
    }
    t.nodes.push_back(n);
    return static_cast<int>(t.nodes.size()) - 1;
  }
  // A node of exactly the given depth: its first child continues the chain, the others are
  // leaves or small subtrees.
  int chain(Tree& t, int depth) {
    if (depth <= 1) return leaf(t);
    Node n;
    n.op = static_cast<Op>(rng_.integer(static_cast<int>(Op::Neg), static_cast<int>(Op::Count) - 1));
    const int arity = kArity[static_cast<int>(n.op)];
    if (n.op == Op::AddC || n.op == Op::MulC) n.param = rng_.uniform(-1.5, 1.5);
    if (n.op == Op::PowInt) n.param = rng_.integer(2, 4);
    if (n.op == Op::PowReal) n.param = rng_.uniform(0.3, 2.5);
    n.child[0] = chain(t, depth - 1);
    for (int k = 1; k < arity; ++k) n.child[k] = rng_.chance(0.7) ? leaf(t) : chain(t, rng_.integer(1, 3));
    t.nodes.push_back(n);
    return static_cast<int>(t.nodes.size()) - 1;
  }
  Rng& rng_;
  int vars_ = 1;
};

struct Box {
  std::array<double, 3> centre{}, radius{};
};

Box random_box(Rng& rng) {
  Box b;
  for (int k = 0; k < 3; ++k) {
    b.centre[k] = rng.uniform(-2.0, 2.0);
    b.radius[k] = std::pow(10.0, rng.uniform(-6.0, -0.3));
  }
  return b;
}

TEST(AA_SUITE(ExpressionTrees), ContainmentAffineAndInterval) {
  Rng rng(2024 + aa_test::kTrialScale);
  TreeMaker maker(rng);
  const long trees = 1500 * aa_test::kTrialScale;
  const int points = 4;
  long checks = 0, escapes_aa = 0, escapes_ia = 0, entire_aa = 0, entire_ia = 0, tighter = 0, wider = 0, deep = 0;
  for (long i = 0; i < trees; ++i) {
    const int depth = (i % 5 == 0) ? 30 : rng.integer(1, 30);
    if (depth == 30) ++deep;
    const int nvars = rng.integer(1, 3);
    const Tree t = maker.make(depth, nvars);
    const Box box = random_box(rng);
    static constexpr int kBudgets[] = {8, 16, 32};
    AffineContext ctx(kBudgets[rng.integer(0, 2)]);
    std::array<Affine, 3> av;
    std::array<Interval, 3> iv;
    for (int k = 0; k < 3; ++k) {
      av[k] = ctx.input(box.centre[k], box.radius[k], static_cast<aa::Group>(k));
      iv[k] = av[k].range();
    }
    const Affine za = eval<Affine>(t, t.root, av);
    const Interval zi = eval<Interval>(t, t.root, iv);
    if (za.is_entire()) ++entire_aa;
    if (zi.is_entire()) ++entire_ia;
    if (za.range().width() < zi.width()) ++tighter;
    if (za.range().width() > zi.width()) ++wider;
    ASSERT_LE(za.size(), ctx.max_symbols());
    for (int p = 0; p < points; ++p) {
      Noise noise;
      std::array<Mp, 3> mv;
      for (int k = 0; k < 3; ++k) {
        const double e = rng.noise();
        noise.value[av[k].id(0).bits()] = e;
        mv[k] = Mp(box.centre[k]) + Mp(box.radius[k]) * Mp(e);
      }
      g_reference_magnitude = 0.0;
      const Mp z = eval<Mp>(t, t.root, mv);
      ASSERT_TRUE(isfinite(z));
      const MpExact truth(z);
      // The reference rounds too (200 bits: at most 2^-200 of the largest intermediate magnitude
      // per operation): allow it 2^-160 (M + 1) per node, M that magnitude. That is about 2^-100
      // below the rounding slack of any double result, so an escape of even one ulp of a double
      // is still found. (Without it, a result that is exactly affine, e.g. mix(x, x, t) = x with
      // no slack at all, fails on the reference's own rounding.)
      const MpExact tol =
          MpExact(std::ldexp(1.0, -160)) * (MpExact(g_reference_magnitude) + 1) * static_cast<int>(t.nodes.size());
      ++checks;
      const aa_test::Check c = aa_test::affine_contains(za, noise, truth, tol);
      if (!c.ok() && escapes_aa == 0) {
        for (size_t q = 0; q < t.nodes.size(); ++q)
          std::printf("  node %zu op %d children %d %d %d param %g\n", q, int(t.nodes[q].op), t.nodes[q].child[0],
                      t.nodes[q].child[1], t.nodes[q].child[2], t.nodes[q].param);
        for (int k = 0; k < 3; ++k) std::printf("  var %d = %s\n", k, aa_test::to_string(MpExact(mv[k])).c_str());
      }
      if (!c.ok() && ++escapes_aa <= 3)
        std::printf("ESCAPE affine tree %ld depth %d: %s truth %s\n", i, depth, aa_test::describe(za).c_str(),
                    aa_test::to_string(truth).c_str());
      if (!aa_test::interval_contains(zi, truth, tol) && ++escapes_ia <= 3)
        std::printf("ESCAPE interval tree %ld depth %d: [%.17g, %.17g] truth %s\n", i, depth, zi.lo(), zi.hi(),
                    aa_test::to_string(truth).c_str());
    }
  }
  std::printf(
      "trees %ld (depth 30: %ld), point checks %ld per type, escapes affine %ld interval %ld, "
      "whole-line results affine %ld interval %ld; affine narrower in %ld trees, wider in %ld\n",
      trees, deep, checks, escapes_aa, escapes_ia, entire_aa, entire_ia, tighter, wider);
  EXPECT_EQ(escapes_aa, 0);
  EXPECT_EQ(escapes_ia, 0);
  EXPECT_LT(entire_aa, trees / 10);
}

// ---- tightness on correlated expressions -------------------------------------------------------
struct Ratios {
  double worst = 0.0, sum = 0.0;
  long n = 0;
  void add(double r) {
    worst = std::max(worst, r);
    sum += r;
    ++n;
  }
  double mean() const { return sum / n; }
};

TEST(AA_SUITE(ExpressionTrees), AffineTighterOnCorrelatedExpressions) {
  Rng rng(77);
  const int boxes = 2000;
  Ratios self, logistic, diff_squares, poly, horner;
  for (int i = 0; i < boxes; ++i) {
    AffineContext ctx(16);
    const double r = std::pow(10.0, rng.uniform(-3.0, -1.0));  // radius 0.001 .. 0.1
    // x - x: Affine cancels exactly. Margin: width below 1e-12 of the interval width.
    {
      const double c = rng.uniform(-10.0, 10.0);
      const Affine x = ctx.input(c, r, aa::Group::Surface);
      const Interval xi = x.range();
      self.add((x - x).range().width() / (xi - xi).width());
    }
    // x (1 - x), x in [c - r, c + r], c in [0.3, 0.7]: affine width 2|1 - 2c| r + r^2 against
    // interval 2r + 2r^2, so ratio <= (0.8 + 0.1)/2 = 0.45. Margin: every box <= 0.5.
    {
      const double c = rng.uniform(0.3, 0.7);
      const Affine x = ctx.input(c, r, aa::Group::Surface);
      const Interval xi = x.range();
      logistic.add((x * (1.0 - x)).range().width() / (xi * (1.0 - xi)).width());
    }
    // (x + y)(x - y), x in a +- r, y in b +- r, a in [1, 2], |b| <= a/4: affine width
    // 4r(|a| + |b|) + 6r^2 against interval 8|a| r, so ratio <= 0.625 + 0.75 r/a <= 0.7.
    // Margin: every box <= 0.75.
    {
      const double a = rng.uniform(1.0, 2.0), b = rng.uniform(-0.25, 0.25) * a;
      const Affine x = ctx.input(a, r, aa::Group::Surface), y = ctx.input(b, r, aa::Group::View);
      const Interval xi = x.range(), yi = y.range();
      diff_squares.add(((x + y) * (x - y)).range().width() / ((xi + yi) * (xi - yi)).width());
    }
    // p(x) = x x x - 3 x x + 3 x - 1 = (x - 1)^3 in monomial form on c +- r, c in [0.5, 2]: to first
    // order in r the affine width is 2r |p'(c)| = 6r (c - 1)^2 and the interval width
    // 2r (3c^2 + 6c + 3), a ratio ((c - 1)/(c + 1))^2 <= 1/9; the O(r^2) error terms of the products
    // add at most about 0.2 for r <= 0.1. Margin: every box <= 0.4.
    {
      const double c = rng.uniform(0.5, 2.0);
      const Affine x = ctx.input(c, r, aa::Group::Surface);
      const Interval xi = x.range();
      const Affine pa = x * x * x - 3.0 * x * x + 3.0 * x - 1.0;
      const Interval pi = xi * xi * xi - 3.0 * xi * xi + 3.0 * xi - 1.0;
      poly.add(pa.range().width() / pi.width());
    }
    // The same cubic in Horner form, ((x - 3) x + 3) x - 1, is reported only: interval
    // arithmetic is nearly as good there (the signs of the partial results line up), so no margin
    // is claimed for it.
    {
      const double c = rng.uniform(0.5, 2.0);
      const Affine x = ctx.input(c, r, aa::Group::Surface);
      const Interval xi = x.range();
      horner.add((((x - 3.0) * x + 3.0) * x - 1.0).range().width() / (((xi - 3.0) * xi + 3.0) * xi - 1.0).width());
    }
  }
  std::printf("width Affine / Interval over %d boxes (radius 1e-3 .. 1e-1):\n", boxes);
  std::printf("  x - x          mean %.3g  worst %.3g  (margin: worst <= 1e-12)\n", self.mean(), self.worst);
  std::printf("  x (1 - x)      mean %.3f  worst %.3f  (margin: worst <= 0.5)\n", logistic.mean(), logistic.worst);
  std::printf("  (x + y)(x - y) mean %.3f  worst %.3f  (margin: worst <= 0.75)\n", diff_squares.mean(),
              diff_squares.worst);
  std::printf("  (x-1)^3 monomial mean %.3f  worst %.3f  (margin: worst <= 0.4)\n", poly.mean(), poly.worst);
  std::printf("  (x-1)^3 Horner   mean %.3f  worst %.3f  (reported only)\n", horner.mean(), horner.worst);
  EXPECT_LE(self.worst, 1e-12);
  EXPECT_LE(logistic.worst, 0.5);
  EXPECT_LE(diff_squares.worst, 0.75);
  EXPECT_LE(poly.worst, 0.4);
}

}  // namespace
