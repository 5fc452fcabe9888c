#pragma once
// Parametric patches over (u, v) in [0, 1]^2 and the surfaces of DESIGN.md: plane, sphere,
// cylinder, torus and bicubic Bezier patches. Each gives P(u, v) (and its own exact N where a
// closed form exists, else N = dPdu x dPdv oriented outward) as templates over the scalar type,
// so a dual-number evaluation yields dPdu, dPdv and the derivatives of N exactly.
//
// Conventions: +Y up. Parametrisations follow the image: u to the right and v downwards as seen
// from outside, so dPdu x dPdv points inward for sphere/cylinder/torus (orientation -1).
#include <array>
#include <memory>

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
  template <class T> Vec3<T> position(const T& u, const T& v) const {
    return Vec3<T>((u - 0.5) * size_x, T(0.0), (v - 0.5) * size_z);
  }
  template <class T> Vec3<T> normal(const T&, const T&) const { return Vec3<T>(T(0.0), T(1.0), T(0.0)); }
};

struct SphereShape {  // radius r at the origin; u = longitude 2 pi u, v = polar angle pi v from +Y
  double radius = 1.0;
  template <class T> Vec3<T> unit(const T& u, const T& v) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi, theta = v * kPi;
    T st = sin(theta);
    return Vec3<T>(st * sin(phi), cos(theta), st * cos(phi));
  }
  template <class T> Vec3<T> position(const T& u, const T& v) const { return unit(u, v) * radius; }
  template <class T> Vec3<T> normal(const T& u, const T& v) const { return unit(u, v); }
};

struct CylinderShape {  // radius r around +Y, height h centred at the origin, no caps
  double radius = 1.0, height = 2.0;
  template <class T> Vec3<T> normal(const T& u, const T&) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi;
    return Vec3<T>(sin(phi), T(0.0), cos(phi));
  }
  template <class T> Vec3<T> position(const T& u, const T& v) const {
    Vec3<T> n = normal(u, v);
    return Vec3<T>(n.x * radius, (0.5 - v) * height, n.z * radius);
  }
};

struct TorusShape {  // around +Y: major radius R, minor radius r; v runs round the tube from outside
  double major = 1.0, minor = 0.35;
  template <class T> Vec3<T> normal(const T& u, const T& v) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi, theta = v * kTwoPi;
    T ct = cos(theta);
    return Vec3<T>(ct * sin(phi), -sin(theta), ct * cos(phi));
  }
  template <class T> Vec3<T> position(const T& u, const T& v) const {
    using namespace aa;
    using namespace shading;
    T phi = u * kTwoPi, theta = v * kTwoPi;
    T ring = major + minor * cos(theta);
    return Vec3<T>(ring * sin(phi), -(minor * sin(theta)), ring * cos(phi));
  }
};

// Bicubic Bezier patch: control points cp[row][col], u along columns, v along rows,
// P = sum_ij B_i(v) B_j(u) cp[i][j] (Bernstein B_0..B_3), evaluated in the power basis
// P = sum_ij a[i][j] v^i u^j by Horner's rule (a = M cp M^T with the Bernstein-to-power matrix M,
// computed once in double: those coefficients define the patch). dPdu and dPdv use the
// differentiated coefficients; N = flip * dPdu x dPdv.
struct BezierShape {
  std::array<std::array<Vec3<double>, 4>, 4> a{};   // P
  std::array<std::array<Vec3<double>, 4>, 4> au{};  // dPdu: au[i][j] = (j+1) a[i][j+1]
  std::array<std::array<Vec3<double>, 4>, 4> av{};  // dPdv: av[i][j] = (i+1) a[i+1][j]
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
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        au[i][j] = j < 3 ? a[i][j + 1] * double(j + 1) : Vec3<double>(0.0, 0.0, 0.0);
        av[i][j] = i < 3 ? a[i + 1][j] * double(i + 1) : Vec3<double>(0.0, 0.0, 0.0);
      }
  }
  // sum_ij c[i][j] v^i u^j, with degrees du_max in u and dv_max in v.
  template <class T>
  static Vec3<T> horner(const std::array<std::array<Vec3<double>, 4>, 4>& c, const T& u, const T& v, int nu, int nv) {
    Vec3<T> out;
    for (int k = 0; k < 3; ++k) {
      T acc_v{};
      for (int i = nv; i >= 0; --i) {
        T acc_u = T(c[i][nu][k]);
        for (int j = nu - 1; j >= 0; --j) acc_u = acc_u * u + c[i][j][k];
        acc_v = i == nv ? acc_u : acc_v * v + acc_u;
      }
      out[k] = acc_v;
    }
    return out;
  }
  template <class T> Vec3<T> position(const T& u, const T& v) const { return horner(a, u, v, 3, 3); }
  template <class T> Vec3<T> dpdu(const T& u, const T& v) const { return horner(au, u, v, 2, 3); }
  template <class T> Vec3<T> dpdv(const T& u, const T& v) const { return horner(av, u, v, 3, 2); }
  template <class T> Vec3<T> normal(const T& u, const T& v) const {
    return shading::cross(dpdu(u, v), dpdv(u, v)) * flip;
  }
};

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

  // The evaluation for any number type (used by the overrides, and by tests with MPFR floats).
  template <class S>
  PatchPoint<S> evaluate(const S& u, const S& v, Derivatives need = Derivatives::Normal) const {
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
std::shared_ptr<const Patch> make_bezier(const std::array<std::array<Vec3<double>, 4>, 4>& cp,
                                         double flip = 1.0);

#define SHADEBAKE_X(S)                                                                   \
  extern template PatchPoint<S> ShapePatch<PlaneShape>::evaluate<S>(const S&, const S&, Derivatives) const;    \
  extern template PatchPoint<S> ShapePatch<SphereShape>::evaluate<S>(const S&, const S&, Derivatives) const;   \
  extern template PatchPoint<S> ShapePatch<CylinderShape>::evaluate<S>(const S&, const S&, Derivatives) const; \
  extern template PatchPoint<S> ShapePatch<TorusShape>::evaluate<S>(const S&, const S&, Derivatives) const;    \
  extern template PatchPoint<S> ShapePatch<BezierShape>::evaluate<S>(const S&, const S&, Derivatives) const;
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace surface
