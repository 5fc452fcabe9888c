// aa_demo: bounds of a few shader-like expressions over a box of (x, y), by interval arithmetic
// (aa::Interval) and affine arithmetic (aa::Affine), beside the true range estimated by dense
// sampling (a 401 x 401 grid of double evaluations: an estimate from inside, not a bound).
// Usage: aa_demo [x_lo x_hi y_lo y_hi]    (default box [0.4, 0.6] x [0.1, 0.3])
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "aa/aa.hpp"

namespace {

using aa::Affine;
using aa::AffineContext;
using aa::Interval;

template <class S>
S eval(int which, const S& x, const S& y) {
  using namespace aa;
  switch (which) {
    case 0:
      return S(x * (1.0 - x));
    case 1:
      return S((x + y) * (x - y));
    case 2:
      return S(sin(S(x * 6.0)) - x * 0.8);
    case 3:
      return S(x / sqrt(S(sqr(x) + sqr(y))));  // normalize(x, y).x
    case 4:
      return S((x - y) / (x + y));
    case 5:
      return S(smoothstep(0.3, 0.7, S(x - y * 0.5)) * (1.0 - x));
    case 6:
      return S(pow(S(max(0.0, S(1.0 - sqr(S(x - 0.5)) - sqr(S(y - 0.2))))), 10));  // a highlight
    case 7: {
      const S r = S(sqrt(S(sqr(x) + sqr(y))) * 10.0);
      return S(r - floor(r));
    }  // wood rings
  }
  return x;
}

const char* kNames[] = {"x (1 - x)",         "(x + y)(x - y)",          "sin(6x) - 0.8x",  "x / |(x, y)|",
                        "(x - y) / (x + y)", "smoothstep(x-y/2) (1-x)", "max(0,1-r^2)^10", "fract(10 |(x,y)|)"};

}  // namespace

int main(int argc, char** argv) {
  double xl = 0.4, xh = 0.6, yl = 0.1, yh = 0.3;
  if (argc == 5) {
    char* end;
    double v[4];
    for (int i = 0; i < 4; ++i) {
      v[i] = std::strtod(argv[i + 1], &end);
      if (*end != '\0') {
        std::fprintf(stderr, "aa_demo: not a number: %s\n", argv[i + 1]);
        return 1;
      }
    }
    xl = v[0], xh = v[1], yl = v[2], yh = v[3];
    if (!(xl <= xh && yl <= yh)) {
      std::fprintf(stderr, "aa_demo: need x_lo <= x_hi and y_lo <= y_hi\n");
      return 1;
    }
  } else if (argc != 1) {
    std::fprintf(stderr, "usage: aa_demo [x_lo x_hi y_lo y_hi]\n");
    return 1;
  }
  std::printf("box x in [%g, %g], y in [%g, %g]; sampled = 401 x 401 grid (inner estimate of the true range)\n\n", xl,
              xh, yl, yh);
  std::printf("%-24s %-23s %-23s %-23s %9s %9s %7s\n", "expression", "sampled range", "interval (IA)",
              "affine (AA, K=16)", "IA width", "AA width", "AA/IA");
  bool all_contained = true;
  for (int e = 0; e < 8; ++e) {
    double lo = 1e300, hi = -1e300;
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double v = eval<double>(e, xl + (xh - xl) * i / n, yl + (yh - yl) * j / n);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    const Interval ia = eval<Interval>(e, Interval(xl, xh), Interval(yl, yh));
    AffineContext ctx(16);
    const Affine ax = ctx.input(Interval(xl, xh), aa::Group::Surface);
    const Affine ay = ctx.input(Interval(yl, yh), aa::Group::Surface);
    const Interval aa_range = eval<Affine>(e, ax, ay).range();
    const bool ok = ia.lo() <= lo && hi <= ia.hi() && aa_range.lo() <= lo && hi <= aa_range.hi();
    all_contained = all_contained && ok;
    char s[3][64];
    std::snprintf(s[0], 64, "[%.5f, %.5f]", lo, hi);
    std::snprintf(s[1], 64, "[%.5f, %.5f]", ia.lo(), ia.hi());
    std::snprintf(s[2], 64, "[%.5f, %.5f]", aa_range.lo(), aa_range.hi());
    std::printf("%-24s %-23s %-23s %-23s %9.4f %9.4f %7.2f%s\n", kNames[e], s[0], s[1], s[2], ia.width(),
                aa_range.width(), aa_range.width() / ia.width(), ok ? "" : "  NOT CONTAINED");
  }
  std::printf("\nboth bounds contain every sample: %s\n", all_contained ? "yes" : "NO");
  return all_contained ? 0 : 1;
}
