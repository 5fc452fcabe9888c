// Full forms with disjoint derived symbols through every multi-operand operation of bake/aa, at the
// budgets K = 8, 16, 24 and 32 and with the most operands each takes: sum_of_products with 1-4
// pairs, linear_form with 1-4 forms, +, -, *, join. Such operands make the intermediate merge as
// long as it can be (2 * 4 * K + 1 terms for four pairs); a scratch buffer sized for two forms
// overflowed there (a stack-buffer-overflow under ASan, a crash at -O2). Each result must hold at
// most K terms, keep its radius invariant and contain the MPFR value of the operation at random
// noise assignments (mpfr_support.hpp), so the test checks more than the absence of a crash;
// the ASan/UBSan preset (`ctest --preset debug`) runs it too.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "mpfr_support.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa_test::MpExact;
using aa_test::Noise;
using aa_test::Rng;

constexpr int kBudgets[] = {8, 16, 24, 32};
constexpr int kTrials = 60 * aa_test::kTrialScale;

// A form of exactly K terms: two shared inputs and K - 2 derived symbols of its own (each sqr of
// an input is a fresh symbol), so no two forms made here share a derived symbol.
Affine full_form(const Affine& u, const Affine& v, Rng& rng) {
  const int k = u.context()->max_symbols();
  Affine x = rng.uniform(-2.0, 2.0) + u * rng.uniform(-1.0, 1.0) + v * rng.uniform(-1.0, 1.0);
  for (int guard = 0; x.size() < k && guard < 4 * k; ++guard)
    x = x + sqr(u * rng.uniform(0.5, 1.0) + rng.uniform(-1.0, 1.0)) * rng.uniform(-0.1, 0.1);
  return x;
}

struct Case {
  std::vector<Affine> forms;
  Noise noise;
  std::vector<MpExact> values;
};

// `count` full forms of one context and their exact values at one random noise assignment. A
// form stands for the values inside its interval bound (affine.hpp), so an assignment that puts
// an operand outside its bound is no true value of it: such assignments are drawn again.
Case make_case(AffineContext& ctx, int count, Rng& rng) {
  Case c;
  const Affine u = ctx.input(0.0, 1.0, aa::Group::Surface), v = ctx.input(0.0, 1.0, aa::Group::View);
  for (int i = 0; i < count; ++i) c.forms.push_back(full_form(u, v, rng));
  for (int attempt = 0; attempt < 1000; ++attempt) {
    c.noise = Noise();
    c.values.clear();
    bool inside = true;
    for (const Affine& f : c.forms) {
      c.values.push_back(aa_test::form_value(f, c.noise, rng, rng.noise()));
      inside = inside && aa_test::interval_contains(f.bound(), c.values.back());
    }
    if (inside) return c;
  }
  ADD_FAILURE() << "no noise assignment inside the operands' bounds";
  return c;
}

void expect_contains(const Affine& z, const Case& c, const MpExact& truth, int budget, const char* what) {
  ASSERT_LE(z.size(), budget) << what;
  ASSERT_FALSE(z.is_entire()) << what;
  const aa_test::Check check = aa_test::affine_contains(z, c.noise, truth);
  EXPECT_TRUE(check.range_ok) << what << ": " << aa_test::describe(z);
  EXPECT_TRUE(check.value_ok) << what << ": " << aa_test::describe(z);
  EXPECT_TRUE(check.radius_ok) << what << ": " << aa_test::describe(z);
}

TEST(AA_SUITE(FullForms), MadeFormsAreFullAndDisjoint) {
  for (int k : kBudgets) {
    AffineContext ctx(k);
    Rng rng(k);
    const Case c = make_case(ctx, 2, rng);
    for (const Affine& f : c.forms) EXPECT_EQ(f.size(), k);
    int shared = 0;
    for (int i = 0; i < c.forms[0].size(); ++i) shared += c.forms[1].coefficient(c.forms[0].id(i)) != 0.0;
    EXPECT_EQ(shared, 2) << "only the two inputs are shared";
  }
}

TEST(AA_SUITE(FullForms), SumOfProductsWithOneToFourPairs) {
  for (int k : kBudgets)
    for (int pairs = 1; pairs <= aa::kMaxBlockInputs; ++pairs)
      for (int trial = 0; trial < kTrials; ++trial) {
        AffineContext ctx(k);
        Rng rng(1000 * k + 10 * pairs + trial);
        const Case c = make_case(ctx, 2 * pairs, rng);
        std::array<const Affine*, aa::kMaxBlockInputs> x{}, y{};
        std::array<double, aa::kMaxBlockInputs> w{};
        MpExact truth = 0;
        for (int p = 0; p < pairs; ++p) {
          // pair 0 is a square when trial is odd (the square branch merges one list)
          const int a = 2 * p, b = (p == 0 && trial % 2) ? 2 * p : 2 * p + 1;
          x[p] = &c.forms[a];
          y[p] = &c.forms[b];
          w[p] = rng.chance(0.5) ? 1.0 : -1.0;
          truth += MpExact(w[p]) * c.values[a] * c.values[b];
        }
        const Affine z =
            aa::sum_of_products(std::span(x.data(), pairs), std::span(y.data(), pairs), std::span(w.data(), pairs));
        expect_contains(z, c, truth, k, "sum_of_products");
      }
}

TEST(AA_SUITE(FullForms), LinearFormWithOneToFourForms) {
  for (int k : kBudgets)
    for (int count = 1; count <= aa::kMaxBlockInputs; ++count)
      for (int trial = 0; trial < kTrials; ++trial) {
        AffineContext ctx(k);
        Rng rng(2000 * k + 10 * count + trial);
        const Case c = make_case(ctx, count, rng);
        std::array<const Affine*, aa::kMaxBlockInputs> x{};
        std::array<double, aa::kMaxBlockInputs> g{}, m{};
        const double c0 = rng.uniform(-1.0, 1.0);
        MpExact truth = c0;
        for (int i = 0; i < count; ++i) {
          x[i] = &c.forms[i];
          g[i] = rng.uniform(-3.0, 3.0);
          m[i] = c.forms[i].centre() + rng.uniform(-0.1, 0.1);
          truth += MpExact(g[i]) * (c.values[i] - MpExact(m[i]));
        }
        const Affine z = aa::linear_form(c0, std::span(g.data(), count), std::span(x.data(), count),
                                         std::span(m.data(), count), 1e-3, aa::Interval::entire());
        // The result stands for c0 + sum g (x - m) up to delta on its new symbol (free here).
        expect_contains(z, c, truth, k, "linear_form");
      }
}

TEST(AA_SUITE(FullForms), BinaryOperationsAndJoin) {
  for (int k : kBudgets)
    for (int trial = 0; trial < kTrials; ++trial) {
      AffineContext ctx(k);
      Rng rng(3000 * k + trial);
      const Case c = make_case(ctx, 2, rng);
      const Affine &x = c.forms[0], &y = c.forms[1];
      const MpExact &vx = c.values[0], &vy = c.values[1];
      expect_contains(x + y, c, vx + vy, k, "x + y");
      expect_contains(x - y, c, vx - vy, k, "x - y");
      expect_contains(x * y, c, vx * vy, k, "x * y");
      expect_contains(x * x, c, vx * vx, k, "x * x");
      expect_contains(aa::join(x, y), c, vx, k, "join (a side)");
      expect_contains(aa::join(x, y), c, vy, k, "join (b side)");
    }
}

}  // namespace
