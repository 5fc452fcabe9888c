#pragma once
// The number types shading code is written over, and the few generic helpers it needs on top of
// the aa contract (bake/aa/README.md): `S` is a point type (double, an MPFR float) or a range type
// (aa::Interval, aa::Affine). Everything here is found by ADL or `using namespace aa`.

#include <cmath>
#include <type_traits>
#include <utility>

#include "aa/aa.hpp"

namespace shading {

// Point types (double) use std's functions and aa's point helpers; bring both into this
// namespace so that unqualified calls here see them next to the dual-number overloads.
using aa::clamp;
using aa::fract;
using aa::lower;
using aa::mix;
using aa::mod;
using aa::recip;
using aa::select;
using aa::smoothstep;
using aa::sqr;
using aa::step;
using aa::upper;
using std::abs;
using std::atan2;
using std::ceil;
using std::cos;
using std::exp;
using std::floor;
using std::log;
using std::max;
using std::min;
using std::pow;
using std::sin;
using std::sqrt;
using std::tan;

// True for types whose values are ranges (their comparisons are three-valued). Point types give a
// plain bool from `<`, so the test is exactly the contract's distinction.
template <class S>
inline constexpr bool is_range_v = !std::is_same_v<decltype(std::declval<const S&>() < std::declval<const S&>()), bool>;

// Lower and upper bound of a value as doubles (degenerate for double, outward for the others).
template <class S>
double lower_of(const S& x) {
  using namespace aa;
  return double(lower(x));
}
template <class S>
double upper_of(const S& x) {
  using namespace aa;
  return double(upper(x));
}

// The join (hull) of two values: a value that contains both at every point of the input domain.
// Used where a function is evaluated piecewise (noise cells, spline segments) and the pieces are
// joined. Point types never reach this with differing pieces; they keep the first.
template <class S>
S join(const S& a, const S& b) {
  if constexpr (std::is_same_v<S, aa::Interval>) {
    return aa::hull(a, b);
  } else if constexpr (std::is_same_v<S, aa::Affine>) {
    return aa::join(a, b);
  } else if constexpr (is_range_v<S>) {
    return aa::select(aa::Bool3::unknown(), a, b);
  } else {
    (void)b;
    return a;
  }
}

// A value of S that is only known to lie in [lo, hi] (a certified range, no dependence on inputs).
template <class S>
S certified_range(double lo, double hi) {
  if constexpr (is_range_v<S>)
    return join(S(lo), S(hi));
  else
    return S(0.5 * (lo + hi));
}

// clamp(x, lo, hi) whose result is never wider than [lo, hi]: for range types a clamp whose
// bounds reach outside [lo, hi] (an unbounded x gives an unbounded affine clamp) is replaced by
// the certified range [lo, hi], which contains clamp(x) for every x.
template <class S>
S clamp_range(const S& x, double lo, double hi) {
  using namespace aa;
  S c = clamp(x, S(lo), S(hi));
  if constexpr (is_range_v<S>) {
    const double slack = 1e-12 * (std::abs(lo) + std::abs(hi) + 1.0);
    if (!(lower_of(c) >= lo - slack) || !(upper_of(c) <= hi + slack)) return certified_range<S>(lo, hi);
  }
  return c;
}

// profile(fract(x)) for a profile that is continuous across the integers (profile(0) = profile(1),
// as a ring's). fract jumps by 1 at each integer: evaluated as written, a range that straddles an
// integer makes fract [0, 1] on a fresh symbol and the profile of that the profile's whole range,
// although the composition is continuous. Here a range that meets two unit cells k and k + 1
// evaluates the profile on both branches, x - k and x - (k + 1), each over the whole range (the
// profile's formula extends past [0, 1]), and joins them: at every point one branch is the value.
// Ranges over more than two cells, unbounded ones and point types take profile(fract(x)).
template <class S, class Profile>
S fract_profile(const S& x, Profile&& profile) {
  using namespace aa;
  if constexpr (is_range_v<S>) {
    const double lo = lower_of(x), hi = upper_of(x);
    if (std::isfinite(lo) && std::isfinite(hi)) {
      const double k = std::floor(lo);
      if (std::floor(hi) == k + 1.0 && std::abs(k) < 0x1p52)
        return join(S(profile(S(x - k))), S(profile(S(x - (k + 1.0)))));
    }
  }
  return profile(S(fract(x)));
}

}  // namespace shading
