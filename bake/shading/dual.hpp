#pragma once
// Forward-mode dual numbers over a number type S: a value and its partial derivatives with respect
// to the surface parameters u and v, all three of type S. RenderMan's Du, Dv, calculatenormal and
// area are exact derivatives computed this way, never finite differences.
//
// Rules are the usual ones (product rule, chain rule). Discontinuous functions (floor, step) have
// derivative 0 where they are constant; abs takes the derivative's sign from the value through
// select, so over a range that straddles 0 the derivative is the join of +d and -d.

#include "shading/number.hpp"
#include "shading/vec.hpp"

namespace shading {

template <class S>
struct Dual {
  S v{}, du{}, dv{};
  Dual() = default;
  Dual(double c) : v(c), du(0.0), dv(0.0) {}  // NOLINT: constants convert implicitly
  // clang-format off
  // clang-format 14 mangles requires clauses: kept as written
  template <class U>
    requires(!std::is_same_v<U, double> && std::is_constructible_v<S, const U&> &&
             !std::is_same_v<U, Dual<S>>)
  Dual(const U& c) : v(c), du(0.0), dv(0.0) {}  // NOLINT: values of S convert implicitly
  // clang-format on
  Dual(S v_, S du_, S dv_) : v(std::move(v_)), du(std::move(du_)), dv(std::move(dv_)) {}
  // u or v themselves as independent variables.
  static Dual variable_u(const S& u) { return Dual(u, S(1.0), S(0.0)); }
  static Dual variable_v(const S& v) { return Dual(v, S(0.0), S(1.0)); }
};

template <class T>
struct is_dual : std::false_type {};
template <class S>
struct is_dual<Dual<S>> : std::true_type {};

// The value part of a scalar that may or may not be a dual.
template <class T>
const auto& value_of(const T& x) {
  if constexpr (is_dual<T>::value)
    return x.v;
  else
    return x;
}
template <class T>
auto value_of(const Vec3<T>& p) {
  if constexpr (is_dual<T>::value)
    return Vec3<decltype(p.x.v)>(p.x.v, p.y.v, p.z.v);
  else
    return p;
}

template <class S>
Dual<S> operator-(const Dual<S>& a) {
  return {-a.v, -a.du, -a.dv};
}
template <class S>
Dual<S> operator+(const Dual<S>& a, const Dual<S>& b) {
  return {a.v + b.v, a.du + b.du, a.dv + b.dv};
}
template <class S>
Dual<S> operator-(const Dual<S>& a, const Dual<S>& b) {
  return {a.v - b.v, a.du - b.du, a.dv - b.dv};
}
template <class S>
Dual<S> operator*(const Dual<S>& a, const Dual<S>& b) {
  return {a.v * b.v, a.v * b.du + a.du * b.v, a.v * b.dv + a.dv * b.v};
}
template <class S>
Dual<S> operator/(const Dual<S>& a, const Dual<S>& b) {
  S inv = 1.0 / b.v;
  S q = a.v * inv;
  return {q, (a.du - q * b.du) * inv, (a.dv - q * b.dv) * inv};
}
// Mixed with a constant k (double, or S for Dual<S>): no derivative from k.
// clang-format off
// clang-format 14 mangles requires clauses: kept as written
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator+(const Dual<S>& a, const K& k) { return {a.v + k, a.du, a.dv}; }
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator+(const K& k, const Dual<S>& a) { return {k + a.v, a.du, a.dv}; }
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator-(const Dual<S>& a, const K& k) { return {a.v - k, a.du, a.dv}; }
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator-(const K& k, const Dual<S>& a) { return {k - a.v, -a.du, -a.dv}; }
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator*(const Dual<S>& a, const K& k) { return {a.v * k, a.du * k, a.dv * k}; }
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator*(const K& k, const Dual<S>& a) { return {k * a.v, k * a.du, k * a.dv}; }
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator/(const Dual<S>& a, const K& k) {
  return {a.v / k, a.du / k, a.dv / k};
}
template <class S, class K>
  requires(std::is_same_v<K, double> || std::is_same_v<K, S>)
Dual<S> operator/(const K& k, const Dual<S>& b) {
  S inv = 1.0 / b.v;
  S q = k * inv;
  S dq = -(q * inv);
  return {q, dq * b.du, dq * b.dv};
}
// clang-format on
// Compound assignment: the plain operator followed by assignment.
template <class S, class B>
Dual<S>& operator+=(Dual<S>& a, const B& b) {
  return a = a + b;
}
template <class S, class B>
Dual<S>& operator-=(Dual<S>& a, const B& b) {
  return a = a - b;
}
template <class S, class B>
Dual<S>& operator*=(Dual<S>& a, const B& b) {
  return a = a * b;
}
// Comparisons look at the value only.
template <class S, class K>
auto operator<(const Dual<S>& a, const K& k) {
  return a.v < value_of(k);
}
template <class S, class K>
auto operator>(const Dual<S>& a, const K& k) {
  return a.v > value_of(k);
}
template <class S, class K>
auto operator<=(const Dual<S>& a, const K& k) {
  return a.v <= value_of(k);
}
template <class S, class K>
auto operator>=(const Dual<S>& a, const K& k) {
  return a.v >= value_of(k);
}

template <class S>
Dual<S> sqr(const Dual<S>& a) {
  using namespace aa;
  S two_v = 2.0 * a.v;
  return {sqr(a.v), two_v * a.du, two_v * a.dv};
}
template <class S>
Dual<S> sqrt(const Dual<S>& a) {
  using namespace aa;
  S r = sqrt(a.v);
  S k = 0.5 / r;
  return {r, k * a.du, k * a.dv};
}
template <class S>
Dual<S> sin(const Dual<S>& a) {
  using namespace aa;
  S c = cos(a.v);
  return {sin(a.v), c * a.du, c * a.dv};
}
template <class S>
Dual<S> cos(const Dual<S>& a) {
  using namespace aa;
  S ms = -sin(a.v);
  return {cos(a.v), ms * a.du, ms * a.dv};
}
template <class S>
Dual<S> pow(const Dual<S>& a, int n) {
  using namespace aa;
  if (n == 0) return Dual<S>(1.0);
  S pm1 = n == 1 ? S(1.0) : pow(a.v, n - 1);
  S k = pm1 * double(n);
  return {pm1 * a.v, k * a.du, k * a.dv};
}
template <class C, class S>
Dual<S> select(const C& cond, const Dual<S>& a, const Dual<S>& b) {
  using namespace aa;
  return {select(cond, a.v, b.v), select(cond, a.du, b.du), select(cond, a.dv, b.dv)};
}
// abs: the value through S's own abs (tight over ranges that straddle 0), the derivative's sign
// from the value (joined where it is uncertain).
template <class S>
Dual<S> abs(const Dual<S>& a) {
  using namespace aa;
  auto negative = a.v < 0.0;
  return {abs(a.v), select(negative, -a.du, a.du), select(negative, -a.dv, a.dv)};
}
template <class S>
Dual<S> floor(const Dual<S>& a) {
  using namespace aa;
  return Dual<S>(floor(a.v));
}

// Vectors of duals: split into value and the two partial-derivative vectors.
template <class S>
Vec3<Dual<S>> make_dual(const Vec3<S>& p, const Vec3<S>& dpdu, const Vec3<S>& dpdv) {
  return {Dual<S>(p.x, dpdu.x, dpdv.x), Dual<S>(p.y, dpdu.y, dpdv.y), Dual<S>(p.z, dpdu.z, dpdv.z)};
}
template <class S>
Vec3<S> Du(const Vec3<Dual<S>>& p) {
  return {p.x.du, p.y.du, p.z.du};
}
template <class S>
Vec3<S> Dv(const Vec3<Dual<S>>& p) {
  return {p.x.dv, p.y.dv, p.z.dv};
}
template <class S>
S Du(const Dual<S>& x) {
  return x.du;
}
template <class S>
S Dv(const Dual<S>& x) {
  return x.dv;
}

// calculatenormal(p) = Du(p) x Dv(p): oriented like N when p is the surface position, since the
// surfaces define N along dPdu x dPdv.
template <class S>
Vec3<S> calculatenormal(const Vec3<Dual<S>>& p) {
  return cross(Du(p), Dv(p));
}

// area(p) = |Du(p) du x Dv(p) dv|, with du, dv the size of the area being sampled.
template <class S>
S area(const Vec3<Dual<S>>& p, const S& du, const S& dv) {
  return length(cross(Du(p) * du, Dv(p) * dv));
}

}  // namespace shading
