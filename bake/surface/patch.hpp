#pragma once
// Parametric patches over (u, v) in [0, 1]^2 and the built-in surfaces: plane, sphere,
// cylinder, torus and bicubic Bezier patches. Each gives P(u, v) (and its own exact N where a
// closed form exists, else N = dPdu x dPdv oriented outward) as templates over the scalar type,
// so a dual-number evaluation yields dPdu, dPdv and the derivatives of N exactly.
//
// Conventions: +Y up. Parametrisations follow the image: u to the right and v downwards as seen
// from outside, so dPdu x dPdv points inward for sphere/cylinder/torus (orientation -1).
#include <array>
#include <memory>
#include <type_traits>

#include "shading/dual.hpp"
#include "shading/number_types.hpp"
#include "shading/vec.hpp"
#include "surface/texture_surface.hpp"

namespace surface {

using shading::Dual;
using shading::Vec3;

template <class S>
struct PatchPoint {
  Vec3<Dual<S>> P;  // with dPdu, dPdv
  Vec3<Dual<S>> N;  // outward normal with its derivatives
};

class Patch {
 public:
  virtual ~Patch() = default;
#define SHADEBAKE_PATCH_VIRTUAL(S) \
  virtual PatchPoint<S> eval(const S& u, const S& v, Derivatives need = Derivatives::Normal) const = 0;
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_PATCH_VIRTUAL)
#undef SHADEBAKE_PATCH_VIRTUAL
  // Sign of (dPdu x dPdv) . N (constant over a patch).
  virtual double orientation() const = 0;
};

inline constexpr double kTwoPi = 6.283185307179586;
inline constexpr double kPi = 3.141592653589793;

// Shapes: position<T>(u, v) and normal<T>(u, v) over any scalar T.
struct PlaneShape {  // size_x by size_z in the y = 0 plane, centred at the origin, facing +Y
  double size_x = 2.0, size_z = 2.0;
  template <class T>
  Vec3<T> position(const T& u, const T& v) const {
    return Vec3<T>((u - 0.5) * size_x, T(0.0), (v - 0.5) * size_z);
  }
  template <class T>
  Vec3<T> normal(const T&, const T&) const {
    return Vec3<T>(T(0.0), T(1.0), T(0.0));
  }
};

struct SphereShape {  // radius r at the origin; u = longitude 2 pi u, v = polar angle pi v from +Y
  double radius = 1.0;
  template <class T>
  Vec3<T> unit(const T& u, const T& v) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi, theta = v * kPi;
    T st = sin(theta);
    return Vec3<T>(st * sin(phi), cos(theta), st * cos(phi));
  }
  template <class T>
  Vec3<T> position(const T& u, const T& v) const {
    return unit(u, v) * radius;
  }
  template <class T>
  Vec3<T> normal(const T& u, const T& v) const {
    return unit(u, v);
  }
};

struct CylinderShape {  // radius r around +Y, height h centred at the origin, no caps
  double radius = 1.0, height = 2.0;
  template <class T>
  Vec3<T> normal(const T& u, const T&) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi;
    return Vec3<T>(sin(phi), T(0.0), cos(phi));
  }
  template <class T>
  Vec3<T> position(const T& u, const T& v) const {
    Vec3<T> n = normal(u, v);
    return Vec3<T>(n.x * radius, (0.5 - v) * height, n.z * radius);
  }
};

struct TorusShape {  // around +Y: major radius R, minor radius r; v runs round the tube from outside
  double major = 1.0, minor = 0.35;
  template <class T>
  Vec3<T> normal(const T& u, const T& v) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi, theta = v * kTwoPi;
    T ct = cos(theta);
    return Vec3<T>(ct * sin(phi), -sin(theta), ct * cos(phi));
  }
  template <class T>
  Vec3<T> position(const T& u, const T& v) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi, theta = v * kTwoPi;
    T ring = major + minor * cos(theta);
    return Vec3<T>(ring * sin(phi), -(minor * sin(theta)), ring * cos(phi));
  }
};

// Bicubic Bezier patch: control points cp[row][col], u along columns, v along rows,
// P = sum_ij B_i(v) B_j(u) cp[i][j] (Bernstein B_0..B_3), evaluated in the power basis
// P = sum_ij a[i][j] v^i u^j (a = M cp M^T with the Bernstein-to-power matrix M, computed once in
// double: those coefficients define the patch), from shared monomials. dPdu and dPdv use the
// differentiated coefficients; N = flip * dPdu x dPdv.
struct BezierShape {
  std::array<std::array<Vec3<double>, 4>, 4> a{};   // P
  std::array<std::array<Vec3<double>, 4>, 4> au{};  // dPdu: au[i][j] = (j+1) a[i][j+1]
  std::array<std::array<Vec3<double>, 4>, 4> av{};  // dPdv: av[i][j] = (i+1) a[i+1][j]
  std::array<std::array<Vec3<double>, 4>, 4> aq{};  // dPdu / v where the v = 0 row is one point
  bool apex_v0 = false;  // the first row of control points is a single point (the teapot's lid tip
                         // and base centre): dPdu = v Q, and N uses Q x dPdv, which has N's
                         // direction for v > 0 and stays non-zero at v = 0
  double flip = 1.0;

  BezierShape() = default;
  BezierShape(const std::array<std::array<Vec3<double>, 4>, 4>& cp, double flip_) : flip(flip_) {
    static constexpr double M[4][4] = {{1, 0, 0, 0}, {-3, 3, 0, 0}, {3, -6, 3, 0}, {-1, 3, -3, 1}};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        Vec3<double> sum(0.0, 0.0, 0.0);
        for (int k = 0; k < 4; ++k)
          for (int l = 0; l < 4; ++l) sum = sum + cp[k][l] * (M[i][k] * M[j][l]);
        a[i][j] = sum;
      }
    apex_v0 = true;
    for (int j = 1; j < 4; ++j)
      for (int k = 0; k < 3; ++k) apex_v0 = apex_v0 && cp[0][j][k] == cp[0][0][k];
    if (apex_v0) {
      // A constant first row: P(u, 0) = cp[0][0] exactly, so a[0][0] = cp[0][0] and a[0][j] = 0
      // for j > 0 (set exactly rather than left to rounding).
      a[0][0] = cp[0][0];
      for (int j = 1; j < 4; ++j) a[0][j] = Vec3<double>(0.0, 0.0, 0.0);
    }
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        au[i][j] = j < 3 ? a[i][j + 1] * double(j + 1) : Vec3<double>(0.0, 0.0, 0.0);
        av[i][j] = i < 3 ? a[i + 1][j] * double(i + 1) : Vec3<double>(0.0, 0.0, 0.0);
      }
    if (apex_v0) {
      // au[0][*] = 0, so dPdu = v Q with Q's coefficients au[i+1][j].
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) aq[i][j] = i < 3 ? au[i + 1][j] : Vec3<double>(0.0, 0.0, 0.0);
    }
  }
  // The monomials v^i u^j, i, j <= 3: 13 products, shared by every coordinate and derivative
  // (each polynomial is then a linear combination, cheap and exact for affine forms).
  template <class T>
  struct Monomials {
    std::array<std::array<T, 4>, 4> m;
    Monomials(const T& u, const T& v) {
      const T U[4] = {T(1.0), u, u * u, u * u * u};
      const T V[4] = {T(1.0), v, v * v, v * v * v};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] = i == 0 ? U[j] : (j == 0 ? V[i] : V[i] * U[j]);
    }
  };
  template <class T>
  static Vec3<T> combine(const std::array<std::array<Vec3<double>, 4>, 4>& c, const Monomials<T>& m, int nu, int nv) {
    Vec3<T> out;
    for (int k = 0; k < 3; ++k) {
      T acc = T(c[0][0][k]);
      for (int i = 0; i <= nv; ++i)
        for (int j = 0; j <= nu; ++j)
          if (i + j > 0) acc = acc + m.m[i][j] * c[i][j][k];
      out[k] = acc;
    }
    return out;
  }
  template <class T>
  Vec3<T> position(const T& u, const T& v) const {
    return combine(a, Monomials<T>(u, v), 3, 3);
  }
  template <class T>
  Vec3<T> dpdu(const T& u, const T& v) const {
    return combine(au, Monomials<T>(u, v), 2, 3);
  }
  template <class T>
  Vec3<T> dpdv(const T& u, const T& v) const {
    return combine(av, Monomials<T>(u, v), 3, 2);
  }
  template <class T>
  Vec3<T> normal(const T& u, const T& v) const {
    Monomials<T> m(u, v);
    if (apex_v0) return shading::cross(combine(aq, m, 2, 2), combine(av, m, 3, 2)) * flip;
    return shading::cross(combine(au, m, 2, 3), combine(av, m, 3, 2)) * flip;
  }
};

// A Bezier patch over affine forms or intervals as a block approximation (bezier_block.cpp):
// every output polynomial is shifted to the centre of (u, v) exactly in floating point and
// becomes one form with the input symbols and one new symbol (or an interval), instead of some
// hundred operations. (u, v) must be bounded.
PatchPoint<aa::Affine> bezier_block(const BezierShape& shape, const aa::Affine& u, const aa::Affine& v,
                                    Derivatives need);
PatchPoint<aa::Interval> bezier_block(const BezierShape& shape, const aa::Interval& u, const aa::Interval& v,
                                      Derivatives need);

// A shape as a Patch, evaluated with dual numbers.
template <class Shape>
class ShapePatch final : public Patch {
 public:
  explicit ShapePatch(const Shape& shape);
#define SHADEBAKE_PATCH_OVERRIDE(S) \
  PatchPoint<S> eval(const S& u, const S& v, Derivatives need = Derivatives::Normal) const override;
  SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_PATCH_OVERRIDE)
#undef SHADEBAKE_PATCH_OVERRIDE
  double orientation() const override { return orientation_; }
  const Shape& shape() const { return shape_; }

  // The evaluation for any number type (used by the overrides, and by tests with MPFR floats):
  // Bezier patches over bounded affine forms or intervals go through bezier_block, everything
  // else through evaluate_operations.
  template <class S>
  PatchPoint<S> evaluate(const S& u, const S& v, Derivatives need = Derivatives::Normal) const {
    if constexpr (std::is_same_v<Shape, BezierShape> &&
                  (std::is_same_v<S, aa::Affine> || std::is_same_v<S, aa::Interval>)) {
      if (need != Derivatives::TexcoordsOnly && aa::to_interval(u).is_bounded() && aa::to_interval(v).is_bounded())
        return bezier_block(shape_, u, v, need);
    }
    return evaluate_operations(u, v, need);
  }
  // The shape's formulas followed operation by operation in S (the reference for the blocks).
  template <class S>
  PatchPoint<S> evaluate_operations(const S& u, const S& v, Derivatives need = Derivatives::Normal) const {
    auto lift = [](const Vec3<S>& x) { return Vec3<Dual<S>>(Dual<S>(x.x), Dual<S>(x.y), Dual<S>(x.z)); };
    if (need == Derivatives::TexcoordsOnly) return {};
    if (need == Derivatives::None) return {lift(shape_.position(u, v)), lift(shape_.normal(u, v))};
    Dual<S> du = Dual<S>::variable_u(u), dv = Dual<S>::variable_v(v);
    if (need == Derivatives::Position) return {shape_.position(du, dv), lift(shape_.normal(u, v))};
    return {shape_.position(du, dv), shape_.normal(du, dv)};
  }

 private:
  Shape shape_;
  double orientation_ = 1.0;
};

std::shared_ptr<const Patch> make_plane(double size_x = 2.0, double size_z = 2.0);
std::shared_ptr<const Patch> make_sphere(double radius = 1.0);
std::shared_ptr<const Patch> make_cylinder(double radius = 1.0, double height = 2.0);
std::shared_ptr<const Patch> make_torus(double major = 1.0, double minor = 0.35);
std::shared_ptr<const Patch> make_bezier(const std::array<std::array<Vec3<double>, 4>, 4>& cp, double flip = 1.0);

#define SHADEBAKE_X(S)                                                                                         \
  extern template PatchPoint<S> ShapePatch<PlaneShape>::evaluate<S>(const S&, const S&, Derivatives) const;    \
  extern template PatchPoint<S> ShapePatch<SphereShape>::evaluate<S>(const S&, const S&, Derivatives) const;   \
  extern template PatchPoint<S> ShapePatch<CylinderShape>::evaluate<S>(const S&, const S&, Derivatives) const; \
  extern template PatchPoint<S> ShapePatch<TorusShape>::evaluate<S>(const S&, const S&, Derivatives) const;    \
  extern template PatchPoint<S> ShapePatch<BezierShape>::evaluate<S>(const S&, const S&, Derivatives) const;
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace surface
