#pragma once
// The shading functions for point types: double, float, and any other floating-point class
// with the usual operators and an ADL floor (boost::multiprecision::number<mpfr_float_backend<N>>
// in the tests). They are small templates defined here; nothing heavy is templated in bake/aa
// (Interval and Affine functions are ordinary functions defined in .cpp files).
//
// The definitions are the contract's (SHADERS.md): Interval and Affine compute enclosures of
// exactly these functions.
//   step(e, x)          = x < e ? 0 : 1
//   smoothstep(a, b, x) = x < a ? 0 : x >= b ? 1 : w^2 (3 - 2w), w = (x - a)/(b - a)
//   clamp(x, lo, hi)    = min(max(x, lo), hi)
//   mix(a, b, t)        = (1 - t) a + t b
//   fract(x)            = x - floor(x)
//   mod(a, b)           = a - b floor(a / b)
//   select(c, a, b)     = c ? a : b
//   min(a, b)           = b < a ? b : a        max(a, b) = a < b ? b : a
//   sqr(x) = x x,  recip(x) = 1 / x
//   lower(x) = upper(x) = x, to_interval(x) = the outward-rounded double interval around x.
//
// With Boost.Multiprecision use et_off numbers (number<mpfr_float_backend<200>, et_off>), or pass
// named variables: the templates deduce their type from the arguments, and an expression template
// is not a number type.
//
// The libm functions for double (sqrt, exp, ..., floor, abs, pow, atan2; asin, acos, sinh, cosh, tanh,
// exp2, log2, log10) are std's, brought into
// namespace aa so that generic code finds one name set with `using namespace aa;`.
#include <cmath>
#include <concepts>
#include <type_traits>

#include "aa/bool3.hpp"
#include "aa/interval.hpp"

namespace aa {

class Affine;

using std::abs;
using std::acos;
using std::asin;
using std::atan;
using std::atan2;
using std::ceil;
using std::cos;
using std::cosh;
using std::exp;
using std::exp2;
using std::floor;
using std::log;
using std::log10;
using std::log2;
using std::pow;
using std::sin;
using std::sinh;
using std::sqrt;
using std::tan;
using std::tanh;

template <class T>
concept RangeNumber = std::same_as<std::remove_cvref_t<T>, Interval> || std::same_as<std::remove_cvref_t<T>, Affine>;

// A point number: not a range type, not a truth value, with ordered arithmetic.
template <class T>
concept PointNumber = !RangeNumber<T> && !std::same_as<std::remove_cvref_t<T>, bool> &&
                      !std::same_as<std::remove_cvref_t<T>, Bool3> && requires(const T& a) {
  { a < a } -> std::convertible_to<bool>;
  T(a + a);
  T(a - a);
  T(a * a);
  T(a / a);
};

// The common type of two point arguments: an arithmetic argument adopts the other's type.
template <class A, class B>
using point_common_t = std::conditional_t<std::is_arithmetic_v<A>,
                                          std::conditional_t<std::is_arithmetic_v<B>, std::common_type_t<A, B>, B>, A>;

template <PointNumber T>
constexpr T sqr(const T& x) {
  return T(x * x);
}

template <PointNumber T>
constexpr T recip(const T& x) {
  return T(T(1) / x);
}

template <PointNumber A, PointNumber B>
constexpr point_common_t<A, B> min(const A& a, const B& b) {
  using R = point_common_t<A, B>;
  const R ra(a), rb(b);
  return rb < ra ? rb : ra;
}

template <PointNumber A, PointNumber B>
constexpr point_common_t<A, B> max(const A& a, const B& b) {
  using R = point_common_t<A, B>;
  const R ra(a), rb(b);
  return ra < rb ? rb : ra;
}

template <PointNumber A, PointNumber B>
constexpr point_common_t<A, B> step(const A& edge, const B& x) {
  using R = point_common_t<A, B>;
  return R(x) < R(edge) ? R(0) : R(1);
}

template <PointNumber A, PointNumber B, PointNumber C>
point_common_t<point_common_t<A, B>, C> smoothstep(const A& e0, const B& e1, const C& x) {
  using R = point_common_t<point_common_t<A, B>, C>;
  const R a(e0), b(e1), v(x);
  if (v < a) return R(0);
  if (!(v < b)) return R(1);
  const R w = R((v - a) / (b - a));
  return R(w * w * (R(3) - R(2) * w));
}

template <PointNumber A, PointNumber B, PointNumber C>
point_common_t<point_common_t<A, B>, C> clamp(const A& x, const B& lo, const C& hi) {
  using R = point_common_t<point_common_t<A, B>, C>;
  const R v(x), l(lo), h(hi);
  const R m = v < l ? l : v;
  return h < m ? h : m;
}

template <PointNumber A, PointNumber B, PointNumber C>
point_common_t<point_common_t<A, B>, C> mix(const A& a, const B& b, const C& t) {
  using R = point_common_t<point_common_t<A, B>, C>;
  const R ra(a), rb(b), rt(t);
  return R((R(1) - rt) * ra + rt * rb);
}

template <PointNumber T>
T fract(const T& x) {
  using std::floor;
  return T(x - T(floor(x)));
}

template <PointNumber A, PointNumber B>
point_common_t<A, B> mod(const A& a, const B& b) {
  using std::floor;
  using R = point_common_t<A, B>;
  const R ra(a), rb(b);
  const R q = R(ra / rb);
  return R(ra - rb * R(floor(q)));
}

template <PointNumber A, PointNumber B>
point_common_t<A, B> select(bool cond, const A& a, const B& b) {
  using R = point_common_t<A, B>;
  return cond ? R(a) : R(b);
}

template <PointNumber T>
constexpr T lower(const T& x) {
  return x;
}
template <PointNumber T>
constexpr T upper(const T& x) {
  return x;
}

// The smallest double interval containing x (x converted to the nearest double, then widened
// by one ulp on a side where the conversion moved).
template <PointNumber T>
Interval to_interval(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return Interval(x);
  } else {
    const double d = static_cast<double>(x);
    if (std::isnan(d)) return Interval(d);
    double lo = d, hi = d;
    if (std::isinf(d) || T(d) > x) lo = next_down(d);
    if (std::isinf(d) || T(d) < x) hi = next_up(d);
    if (d == kInf) lo = kMaxDouble;
    if (d == -kInf) hi = -kMaxDouble;
    return Interval(lo, hi);
  }
}

}  // namespace aa
