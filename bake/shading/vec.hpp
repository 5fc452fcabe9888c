#pragma once
// RenderMan's point/vector/normal and colour types over any scalar T (a number type S, or a dual
// number over S), with the built-ins dot, cross, length, normalize, faceforward and reflect.
// Points, vectors and normals share one type: RenderMan distinguishes them only by how transforms
// act on them, and the transform helpers below say which they apply.

#include <array>
#include <type_traits>

#include "shading/number.hpp"

namespace shading {

template <class T>
struct Vec3 {
  T x{}, y{}, z{};
  constexpr Vec3() = default;
  constexpr Vec3(T x_, T y_, T z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}
  // Widening from another scalar type (double -> S, S -> Dual<S>).
  // clang-format off
  // clang-format 14 mangles requires clauses: kept as written
  template <class U>
    requires(!std::is_same_v<U, T> && std::is_constructible_v<T, const U&>)
  explicit Vec3(const Vec3<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}
  // clang-format on
  const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

template <class T>
struct Color {
  T r{}, g{}, b{};
  constexpr Color() = default;
  constexpr Color(T r_, T g_, T b_) : r(std::move(r_)), g(std::move(g_)), b(std::move(b_)) {}
  constexpr explicit Color(const T& grey) : r(grey), g(grey), b(grey) {}
  // clang-format off
  // clang-format 14 mangles requires clauses: kept as written
  template <class U>
    requires(!std::is_same_v<U, T> && std::is_constructible_v<T, const U&>)
  explicit Color(const Color<U>& o) : r(T(o.r)), g(T(o.g)), b(T(o.b)) {}
  // clang-format on
  const T& operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
  T& operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
};

template <class T>
struct is_triple : std::false_type {};
template <class T>
struct is_triple<Vec3<T>> : std::true_type {};
template <class T>
struct is_triple<Color<T>> : std::true_type {};
template <class K>
concept Scalarish = !is_triple<std::remove_cvref_t<K>>::value;

// --- Vec3 arithmetic ------------------------------------------------------------------------------
template <class A, class B>
auto operator+(const Vec3<A>& a, const Vec3<B>& b) {
  using R = decltype(a.x + b.x);
  return Vec3<R>(a.x + b.x, a.y + b.y, a.z + b.z);
}
template <class A, class B>
auto operator-(const Vec3<A>& a, const Vec3<B>& b) {
  using R = decltype(a.x - b.x);
  return Vec3<R>(a.x - b.x, a.y - b.y, a.z - b.z);
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a) {
  return Vec3<T>(-a.x, -a.y, -a.z);
}
template <class T, Scalarish K>
auto operator*(const Vec3<T>& a, const K& k) {
  using R = decltype(a.x * k);
  return Vec3<R>(a.x * k, a.y * k, a.z * k);
}
template <class T, Scalarish K>
auto operator*(const K& k, const Vec3<T>& a) {
  using R = decltype(k * a.x);
  return Vec3<R>(k * a.x, k * a.y, k * a.z);
}
template <class T, Scalarish K>
auto operator/(const Vec3<T>& a, const K& k) {
  using R = decltype(a.x / k);
  return Vec3<R>(a.x / k, a.y / k, a.z / k);
}

// --- Color arithmetic (componentwise, as in RenderMan) ---------------------------------------------
template <class A, class B>
auto operator+(const Color<A>& a, const Color<B>& b) {
  using R = decltype(a.r + b.r);
  return Color<R>(a.r + b.r, a.g + b.g, a.b + b.b);
}
template <class A, class B>
auto operator-(const Color<A>& a, const Color<B>& b) {
  using R = decltype(a.r - b.r);
  return Color<R>(a.r - b.r, a.g - b.g, a.b - b.b);
}
template <class A, class B>
auto operator*(const Color<A>& a, const Color<B>& b) {
  using R = decltype(a.r * b.r);
  return Color<R>(a.r * b.r, a.g * b.g, a.b * b.b);
}
template <class T, Scalarish K>
auto operator*(const Color<T>& a, const K& k) {
  using R = decltype(a.r * k);
  return Color<R>(a.r * k, a.g * k, a.b * k);
}
template <class T, Scalarish K>
auto operator*(const K& k, const Color<T>& a) {
  using R = decltype(k * a.r);
  return Color<R>(k * a.r, k * a.g, k * a.b);
}

// --- Compound assignment, so that shaders read like their .sl (Ci *= Oi; Ci += ...) -------------------
// Each is the plain operator followed by assignment, so it rounds exactly as `a = a op b` does.
template <class T, class B>
Vec3<T>& operator+=(Vec3<T>& a, const Vec3<B>& b) {
  return a = a + b;
}
template <class T, class B>
Vec3<T>& operator-=(Vec3<T>& a, const Vec3<B>& b) {
  return a = a - b;
}
template <class T, Scalarish K>
Vec3<T>& operator*=(Vec3<T>& a, const K& k) {
  return a = a * k;
}
template <class T, Scalarish K>
Vec3<T>& operator/=(Vec3<T>& a, const K& k) {
  return a = a / k;
}
template <class T, class B>
Color<T>& operator+=(Color<T>& a, const Color<B>& b) {
  return a = a + b;
}
template <class T, class B>
Color<T>& operator-=(Color<T>& a, const Color<B>& b) {
  return a = a - b;
}
template <class T, class B>
Color<T>& operator*=(Color<T>& a, const Color<B>& b) {
  return a = a * b;
}
template <class T, Scalarish K>
Color<T>& operator*=(Color<T>& a, const K& k) {
  return a = a * k;
}

// --- Built-ins -------------------------------------------------------------------------------------
template <class A, class B>
auto dot(const Vec3<A>& a, const Vec3<B>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class A, class B>
auto cross(const Vec3<A>& a, const Vec3<B>& b) {
  using R = decltype(a.x * b.x);
  return Vec3<R>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

// Affine vectors: each dot product (and each component of a cross product) is one operation
// (aa::sum_of_products): the same linear part and errors as the products and sums one by one, one
// new symbol for all the quadratic terms instead of one per product, and a vector dotted with
// itself is a sum of squares (its quadratic part in [0, R^2]).
// Symbol-free vectors go through intervals (symbol_free_vectors.cpp).
bool symbol_free(const Vec3<aa::Affine>& v);
aa::Affine dot_symbol_free(const Vec3<aa::Affine>& a, const Vec3<aa::Affine>& b);
Vec3<aa::Affine> normalize_symbol_free(const Vec3<aa::Affine>& v);
inline aa::Affine dot(const Vec3<aa::Affine>& a, const Vec3<aa::Affine>& b) {
  if (symbol_free(a) && symbol_free(b)) return dot_symbol_free(a, b);
  const aa::Affine* const x[3] = {&a.x, &a.y, &a.z};
  const aa::Affine* const y[3] = {&b.x, &b.y, &b.z};
  const double w[3] = {1.0, 1.0, 1.0};
  return aa::sum_of_products(x, y, w);
}
inline Vec3<aa::Affine> cross(const Vec3<aa::Affine>& a, const Vec3<aa::Affine>& b) {
  auto two = [](const aa::Affine& p, const aa::Affine& q, const aa::Affine& r, const aa::Affine& s) {  // p q - r s
    const aa::Affine* const x[2] = {&p, &r};
    const aa::Affine* const y[2] = {&q, &s};
    const double w[2] = {1.0, -1.0};
    return aa::sum_of_products(x, y, w);
  };
  return Vec3<aa::Affine>(two(a.y, b.z, a.z, b.y), two(a.z, b.x, a.x, b.z), two(a.x, b.y, a.y, b.x));
}

template <class T>
T length(const Vec3<T>& a) {
  using namespace aa;
  return sqrt(dot(a, a));
}

// A unit vector's components, and the dot product of two unit vectors, lie in [-1, 1]: over a
// range the bound is narrowed to it (affine forms keep their terms). Where |v| may be 0 over a
// range (a degenerate normal at a patch's apex), the division by the norm is unbounded; the
// component is then [-1, 1], which contains v / |v| at every true v != 0 and keeps the flag
// (DivisionByZero) that says the direction is undefined somewhere. Points (double, MPFR) pass
// through.
template <class T>
T unit_component(const T& x) {
  return x;
}
inline aa::Interval unit_component(const aa::Interval& x) {
  const double lo = x.lo() >= -1.0 ? x.lo() : -1.0, hi = x.hi() <= 1.0 ? x.hi() : 1.0;  // NaN -> [-1, 1]
  return lo <= hi ? aa::Interval::raw(lo, hi, x.flags()) : aa::Interval::raw(-1.0, 1.0, x.flags());
}
aa::Affine unit_component(const aa::Affine& x);  // normalize_block.cpp

// normalize(v) = v / |v|; one reciprocal and three products.
template <class T>
Vec3<T> normalize(const Vec3<T>& a) {
  using namespace aa;
  T inv = 1.0 / sqrt(dot(a, a));
  return Vec3<T>(unit_component(a.x * inv), unit_component(a.y * inv), unit_component(a.z * inv));
}

// Affine vectors: one block (normalize_block.cpp): the second-order Taylor expansion of v / |v|
// at the centre with a rigorous third-order remainder, the quadratic part bounded over the input
// symbols; one new symbol per component. Near the origin, the division by the norm.
Vec3<aa::Affine> normalize(const Vec3<aa::Affine>& a);

// Componentwise select for triples (the same three-valued or plain condition for all three).
template <class C, class T>
Vec3<T> select(const C& cond, const Vec3<T>& a, const Vec3<T>& b) {
  using namespace aa;
  return Vec3<T>(select(cond, a.x, b.x), select(cond, a.y, b.y), select(cond, a.z, b.z));
}
template <class C, class T>
Color<T> select(const C& cond, const Color<T>& a, const Color<T>& b) {
  using namespace aa;
  return Color<T>(select(cond, a.r, b.r), select(cond, a.g, b.g), select(cond, a.b, b.b));
}

// faceforward(N, I, Nref): N turned to face against I, judged by the reference (geometric) normal:
// N where dot(I, Nref) <= 0, else -N. Where the sign is uncertain over a range, both are joined.
template <class T, class U, class W>
Vec3<T> faceforward(const Vec3<T>& N, const Vec3<U>& I, const Vec3<W>& Nref) {
  return select(dot(I, Nref) > 0.0, -N, N);
}

// reflect(I, N) = I - 2 (I . N) N  (N unit length).
template <class T>
Vec3<T> reflect(const Vec3<T>& I, const Vec3<T>& N) {
  T k = 2.0 * dot(I, N);
  return I - N * k;
}

template <class T>
Color<T> mix(const Color<T>& a, const Color<T>& b, const T& t) {
  T omt = 1.0 - t;
  return a * omt + b * t;
}
// Constant colours (a shader's parameters) mixed by a varying t, as in mix(lightwood, darkwood, r).
// clang-format off
// clang-format 14 mangles requires clauses: kept as written
template <class T>
  requires(!std::is_same_v<T, double>)
Color<T> mix(const Color<double>& a, const Color<double>& b, const T& t) { return mix(Color<T>(a), Color<T>(b), t); }
// clang-format on

// --- Affine transforms (double coefficients) --------------------------------------------------------
// y = M x + c, row-major 3x4. Used for the per-material shader-space transform.
struct Transform {
  std::array<std::array<double, 4>, 3> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  static Transform identity() { return {}; }
  bool is_identity() const {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        if (m[i][j] != (i == j ? 1.0 : 0.0)) return false;
    return true;
  }
  template <class T>
  Vec3<T> point(const Vec3<T>& p) const {
    if (is_identity()) return p;
    return Vec3<T>(p.x * m[0][0] + p.y * m[0][1] + p.z * m[0][2] + m[0][3],
                   p.x * m[1][0] + p.y * m[1][1] + p.z * m[1][2] + m[1][3],
                   p.x * m[2][0] + p.y * m[2][1] + p.z * m[2][2] + m[2][3]);
  }
  template <class T>
  Vec3<T> vector(const Vec3<T>& p) const {
    if (is_identity()) return p;
    return Vec3<T>(p.x * m[0][0] + p.y * m[0][1] + p.z * m[0][2], p.x * m[1][0] + p.y * m[1][1] + p.z * m[1][2],
                   p.x * m[2][0] + p.y * m[2][1] + p.z * m[2][2]);
  }
};

}  // namespace shading
