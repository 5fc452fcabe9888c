// aa_bench: nanoseconds per operation for double, Interval and Affine at K = 8, 16, 32, and the
// project's target: a shader-like expression of about 20 operations (sqrt, sin, exp, a division)
// evaluated over a box, in units of point samples, beside Boost.Interval, all in one run.
// Every number is the median over repetitions of the thread's CPU time (CLOCK_THREAD_CPUTIME_ID:
// robust against other processes on a shared machine). Usage: aa_bench [--quick] [--tsv]
// --tsv prints one tab-separated line per number (row, column, value) instead of the tables, for
// scripts/aa_bench_compare.sh, which builds this file against another revision's bake/aa too.
#include <boost/numeric/interval.hpp>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "aa/aa.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa::Interval;
double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

int g_reps = 21;
volatile double g_sink = 0.0;

inline void consume(double v) { g_sink = g_sink + v; }
inline void consume(const Interval& v) { consume(v.lo()); }
inline void consume(const Affine& v) { consume(v.centre() + v.error()); }

// Median over repetitions of the time per call of body(i) for i in [0, n).
template <class Body>
double median_ns(int n, Body&& body) {
  std::vector<double> t;
  for (int r = 0; r < g_reps; ++r) {
    const double t0 = cpu_ns();
    for (int rep = 0; rep < 8; ++rep)
      for (int i = 0; i < n; ++i) body(i);
    const double t1 = cpu_ns();
    t.push_back((t1 - t0) / (8.0 * n));
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

// Operands: N values of each kind. Affine operands hold `fill` terms: two inputs plus derived
// symbols, as a form deep inside a shader at budget K does.
constexpr int N = 256;

struct Operands {
  std::vector<double> d1, d2;
  std::vector<Interval> i1, i2;
  std::vector<Affine> a1, a2;
};

Operands make_operands(AffineContext& ctx, int fill) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.2, 0.9);
  Operands o;
  const Affine u = ctx.input(0.5, 0.01, aa::Group::Surface), v = ctx.input(0.5, 0.01, aa::Group::Surface);
  for (int i = 0; i < N; ++i) {
    const double c1 = U(rng), c2 = U(rng);
    o.d1.push_back(c1);
    o.d2.push_back(c2);
    Affine x = c1 + 0.01 * (u - 0.5) + 0.02 * (v - 0.5);
    Affine y = c2 + 0.015 * (v - 0.5) - 0.01 * (u - 0.5);
    for (int k = 0; x.size() < fill && k < 64; ++k) x = x + 1e-4 * sin(u * (k + 1.0));
    for (int k = 0; y.size() < fill && k < 64; ++k) y = y + 1e-4 * cos(v * (k + 1.0));
    o.a1.push_back(x);
    o.a2.push_back(y);
    o.i1.push_back(x.range());
    o.i2.push_back(y.range());
  }
  return o;
}

struct Row {
  const char* name;
  std::function<void(int, const Operands&)> d, i, a;
};

std::vector<Row> rows() {
  using O = const Operands&;
  std::vector<Row> r;
#define ROW(NAME, EXPR)                   \
  r.push_back({NAME,                      \
               [](int k, O o) {           \
                 const auto& x = o.d1[k]; \
                 const auto& y = o.d2[k]; \
                 (void)y;                 \
                 using namespace aa;      \
                 consume(EXPR);           \
               },                         \
               [](int k, O o) {           \
                 const auto& x = o.i1[k]; \
                 const auto& y = o.i2[k]; \
                 (void)y;                 \
                 using namespace aa;      \
                 consume(EXPR);           \
               },                         \
               [](int k, O o) {           \
                 const auto& x = o.a1[k]; \
                 const auto& y = o.a2[k]; \
                 (void)y;                 \
                 using namespace aa;      \
                 consume(EXPR);           \
               }})
  ROW("x + y", x + y);
  ROW("x * 1.5", x * 1.5);
  ROW("x * y", x * y);
  ROW("x / y", x / y);
  ROW("sqr(x)", sqr(x));
  ROW("sqrt(x)", sqrt(x));
  ROW("exp(x)", exp(x));
  ROW("log(x)", log(x));
  ROW("sin(x)", sin(x));
  ROW("cos(x)", cos(x));
  ROW("atan(x)", atan(x));
  ROW("pow(x, 2.5)", pow(x, 2.5));
  ROW("pow(x, 3)", pow(x, 3));
  ROW("abs(x - 0.5)", abs(x - 0.5));
  ROW("max(x, y)", max(x, y));
  ROW("floor(4x)", floor(x * 4.0));
  ROW("smoothstep", smoothstep(0.3, 0.7, x));
  ROW("x < y", select(x < y, x, y));
#undef ROW
  return r;
}

// ---- the shader-like expression -----------------------------------------------------------------
// 21 operations: 7 multiplications, 6 additions/subtractions, a negation, a division, sqrt,
// sin, exp, and 3 more additions of constants.
template <class S>
S shader_expression(const S& u, const S& v) {
  using namespace aa;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const S x = u * 4.0 - 2.0;
  const S y = v * 4.0 - 2.0;
  const S r2 = x * x + y * y;
  const S r = sqrt(r2 + 0.01);
  const S w = sin(r * 6.0 + u);
  const S g = exp(-(r2 * 0.5));
  const S d = (w * g + 1.0) / (r + 1.0);
  return d * 0.5 + v * 0.25;
}

using BoostInterval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<
                boost::numeric::interval_lib::save_state<boost::numeric::interval_lib::rounded_transc_std<double>>,
                boost::numeric::interval_lib::checking_base<double>>>;

}  // namespace

int main(int argc, char** argv) {
  bool tsv = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) g_reps = 5;
    if (std::strcmp(argv[i], "--tsv") == 0) tsv = true;
  }
  if (!tsv)
    std::printf(
        "aa_bench: median over %d repetitions of thread CPU time; Affine operands hold K terms "
        "(2 inputs + derived symbols of their own: x and y share only the inputs)\n\n",
        g_reps);

  // ---- ns per operation -------------------------------------------------------------------------
  const int budgets[] = {8, 16, 32};
  std::vector<AffineContext*> ctxs;
  std::vector<Operands> ops;
  for (int k : budgets) {
    ctxs.push_back(new AffineContext(k));
    ops.push_back(make_operands(*ctxs.back(), k));
  }
  if (!tsv)
    std::printf("%-14s %10s %10s %10s %10s %10s\n", "ns/operation", "double", "Interval", "Affine K=8", "K=16", "K=32");
  for (const Row& row : rows()) {
    const double td = median_ns(N, [&](int k) { row.d(k, ops[0]); });
    const double ti = median_ns(N, [&](int k) { row.i(k, ops[0]); });
    double ta[3];
    for (int b = 0; b < 3; ++b) ta[b] = median_ns(N, [&](int k) { row.a(k, ops[b]); });
    if (tsv) {
      std::printf("%s\tdouble\t%.2f\n%s\tInterval\t%.2f\n", row.name, td, row.name, ti);
      for (int b = 0; b < 3; ++b) std::printf("%s\tAffine K=%d\t%.2f\n", row.name, budgets[b], ta[b]);
    } else {
      std::printf("%-14s %10.1f %10.1f %10.1f %10.1f %10.1f\n", row.name, td, ti, ta[0], ta[1], ta[2]);
    }
  }

  // ---- the 21-operation expression over boxes of two sizes ---------------------------------------
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.05, 0.95);
  std::vector<double> pu(N), pv(N);
  for (int i = 0; i < N; ++i) pu[i] = U(rng), pv[i] = U(rng);
  for (const int side : {32, 512}) {
    const double h = 0.5 / side;  // box half-size: a side x side sampling of the unit square
    const double t_point = median_ns(N, [&](int i) { consume(shader_expression(pu[i], pv[i])); });
    const double t_interval = median_ns(
        N, [&](int i) { consume(shader_expression(Interval(pu[i] - h, pu[i] + h), Interval(pv[i] - h, pv[i] + h))); });
    const double t_boost = median_ns(N, [&](int i) {
      consume(shader_expression(BoostInterval(pu[i] - h, pu[i] + h), BoostInterval(pv[i] - h, pv[i] + h)).lower());
    });
    double t_affine[3], w_affine[3] = {0, 0, 0};
    double w_interval = 0, w_boost = 0;
    for (int b = 0; b < 3; ++b) {
      t_affine[b] = median_ns(N, [&](int i) {
        AffineContext ctx(budgets[b]);
        const Affine u = ctx.input(pu[i], h, aa::Group::Surface), v = ctx.input(pv[i], h, aa::Group::Surface);
        consume(shader_expression(u, v));
      });
      for (int i = 0; i < N; ++i) {
        AffineContext ctx(budgets[b]);
        const Affine u = ctx.input(pu[i], h, aa::Group::Surface), v = ctx.input(pv[i], h, aa::Group::Surface);
        w_affine[b] += shader_expression(u, v).range().width() / N;
      }
    }
    for (int i = 0; i < N; ++i) {
      w_interval += shader_expression(Interval(pu[i] - h, pu[i] + h), Interval(pv[i] - h, pv[i] + h)).width() / N;
      w_boost += boost::numeric::width(
                     shader_expression(BoostInterval(pu[i] - h, pu[i] + h), BoostInterval(pv[i] - h, pv[i] + h))) /
                 N;
    }
    char row[64];
    std::snprintf(row, sizeof row, "expression 1/%d", side);
    if (tsv) {
      std::printf("%s\tdouble ns\t%.2f\n%s\tInterval ps\t%.3f\n%s\tInterval width\t%.5g\n", row, t_point, row,
                  t_interval / t_point, row, w_interval);
      for (int b = 0; b < 3; ++b)
        std::printf("%s\tAffine K=%d ps\t%.3f\n%s\tAffine K=%d width\t%.5g\n", row, budgets[b], t_affine[b] / t_point,
                    row, budgets[b], w_affine[b]);
      std::printf("%s\tBoost ps\t%.3f\n", row, t_boost / t_point);
      continue;
    }
    std::printf("\nshader-like expression (21 operations: sqrt, sin, exp, one division) over boxes of side 1/%d\n",
                side);
    std::printf("%-26s %10s %16s %14s\n", "number type", "ns/eval", "point samples", "mean width");
    std::printf("%-26s %10.1f %16.2f %14s\n", "double (point sample)", t_point, 1.0, "-");
    std::printf("%-26s %10.1f %16.2f %14.4g\n", "aa::Interval", t_interval, t_interval / t_point, w_interval);
    for (int b = 0; b < 3; ++b) {
      char name[64];
      std::snprintf(name, sizeof name, "aa::Affine K=%d", budgets[b]);
      std::printf("%-26s %10.1f %16.2f %14.4g\n", name, t_affine[b], t_affine[b] / t_point, w_affine[b]);
    }
    std::printf("%-26s %10.1f %16.2f %14.4g\n", "Boost.Interval (transc_std)", t_boost, t_boost / t_point, w_boost);
  }
  if (!tsv) std::printf("\ntargets: Affine <= 10 point samples (the seed paper: 5-10), Interval <= 5\n");
  for (auto* c : ctxs) delete c;
  return 0;
}
