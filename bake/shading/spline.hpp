#pragma once
// spline(x; k0 .. k(n-1)), n >= 4: RenderMan's Catmull-Rom spline with its end rule. x is clamped to
// [0, 1]; there are n - 3 segments with breakpoints at j / (n - 3); x = 0 gives k1, x = 1 gives
// k(n-2); the first and last knots only shape the end tangents. Segment j interpolates k(j+1) to
// k(j+2) with local parameter t = x (n - 3) - j:
//   value = 1/2 [ k_j b0(t) + k(j+1) b1(t) + k(j+2) b2(t) + k(j+3) b3(t) ]
//   b0 = -t (1-t)^2,  b1 = 3t^3 - 5t^2 + 2,  b2 = t (1 + 4t - 3t^2),  b3 = -t^2 (1-t).
// The knots are doubles and are exact; the basis is evaluated in S, so range types bound the exact
// polynomial. Over a range of x that spans several segments, each segment is evaluated on its
// local parameter restricted to [0, 1] and the results are joined (at most n - 3 of them); affine
// forms inside [0, 1] take the Taylor block of spline_block.hpp instead.

#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

#include "shading/number.hpp"
#include "shading/spline_block.hpp"
#include "shading/vec.hpp"

namespace shading {

namespace detail {
// The four Catmull-Rom basis polynomials at local parameter t (without the factor 1/2).
template <class S>
struct SplineBasis {
  S b0, b1, b2, b3;
  explicit SplineBasis(const S& t) {
    S omt = 1.0 - t;
    S t2 = t * t;
    b0 = -(t * omt * omt);
    b1 = t2 * (3.0 * t - 5.0) + 2.0;
    b2 = t * (1.0 + 4.0 * t - 3.0 * t2);
    b3 = -(t2 * omt);
  }
  S apply(const double* k) const { return 0.5 * (k[0] * b0 + k[1] * b1 + k[2] * b2 + k[3] * b3); }
};

template <class S>
S join_values(const S& a, const S& b) {
  return join(a, b);
}
template <class S>
Color<S> join_values(const Color<S>& a, const Color<S>& b) {
  return Color<S>(join(a.r, b.r), join(a.g, b.g), join(a.b, b.b));
}

// Calls f(basis, j) for each segment j that x can reach, with the basis at its local parameter,
// and joins what f returns (f returns S or Color<S>).
template <class S, class F>
auto for_spline_segments(const S& x, std::size_t n, F&& f) {
  using namespace aa;
  if (n < 4) throw std::invalid_argument("spline: needs at least 4 knots");
  const int segments = int(n - 3);
  S y = clamp_range(x, 0.0, 1.0) * double(segments);
  if constexpr (!is_range_v<S>) {
    int j = int(double(floor(y)));
    if (j > segments - 1) j = segments - 1;
    if (j < 0) j = 0;
    return f(SplineBasis<S>(y - double(j)), j);
  } else {
    double lo = lower_of(y), hi = upper_of(y);
    if (!(lo > 0.0)) lo = 0.0;  // also NaN: then every segment is joined
    if (!(hi < double(segments))) hi = double(segments);
    int j0 = int(std::floor(lo));
    int j1 = int(std::floor(hi));
    if (j1 > segments - 1) j1 = segments - 1;
    if (j0 > j1) j0 = j1;
    if (j0 == j1) return f(SplineBasis<S>(y - double(j0)), j0);
    auto result = f(SplineBasis<S>(clamp_range(y - double(j0), 0.0, 1.0)), j0);
    for (int j = j0 + 1; j <= j1; ++j) {
      auto part = f(SplineBasis<S>(clamp_range(y - double(j), 0.0, 1.0)), j);
      result = join_values(result, part);
    }
    return result;
  }
}

}  // namespace detail

template <class S>
S spline(const S& x, std::span<const double> knots) {
  if constexpr (std::is_same_v<S, aa::Affine>) {
    aa::Affine out;
    if (detail::spline_block(x, knots.data(), knots.size(), out)) return out;
  }
  return detail::for_spline_segments(x, knots.size(),
                                     [&](const detail::SplineBasis<S>& b, int j) { return b.apply(knots.data() + j); });
}

// Colour spline: per channel, sharing the basis. knots holds n colours.
template <class S>
Color<S> spline(const S& x, std::span<const Color<double>> knots) {
  if constexpr (std::is_same_v<S, aa::Affine>) {
    constexpr std::size_t kMaxKnots = 64;
    if (knots.size() <= kMaxKnots) {
      Color<S> c;
      bool ok = true;
      for (int ch = 0; ch < 3 && ok; ++ch) {
        double k[kMaxKnots];
        for (std::size_t i = 0; i < knots.size(); ++i) k[i] = knots[i][ch];
        ok = detail::spline_block(x, k, knots.size(), c[ch]);
      }
      if (ok) return c;
    }
  }
  return detail::for_spline_segments(x, knots.size(), [&](const detail::SplineBasis<S>& b, int j) {
    Color<S> c;
    for (int ch = 0; ch < 3; ++ch) {
      double k[4] = {knots[j][ch], knots[j + 1][ch], knots[j + 2][ch], knots[j + 3][ch]};
      c[ch] = b.apply(k);
    }
    return c;
  });
}

}  // namespace shading
