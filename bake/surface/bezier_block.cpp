// Bicubic Bezier patches over affine forms and intervals as block approximations.
//
// Following the power-basis polynomials operation by operation costs 13 monomial products (each
// with a new symbol) and some 90 linear operations per evaluation, and hands the shader forms
// with 15 symbols. Instead, each polynomial (P from the coefficients a, and the factors of the
// normal from au or aq and av) is shifted to the centre of (u, v) exactly in floating point
// (aa/taylor_model.hpp: Taylor coefficients with rounding bounds), turned into a second-
// order Taylor model, and the normal and its derivatives are built from those models by the
// product rule (cross products of models). Each output then becomes one form with the two
// input symbols and one new symbol: its Taylor polynomial of degree 2, the quadratic part
// bounded over the input symbols, the rest bounded over the box. Intervals take each
// polynomial's range from its expansion and build the normal by interval arithmetic.
//
// The functions are the ones BezierShape defines: P = sum a v^i u^j, dPdu and dPdv its exact
// partial derivatives, N = flip (Pu' x Pv') with Pu' = sum au v^i u^j (or, at an apex row,
// Q = sum aq v^i u^j) and Pv' = sum av v^i u^j, and for Derivatives::Normal the partial
// derivatives of that N.
#include "aa/taylor_model.hpp"
#include "surface/patch.hpp"

namespace surface {

namespace {

namespace tm = aa::taylor;

using Coefs = std::array<std::array<Vec3<double>, 4>, 4>;

// The Taylor coefficients of one coordinate of a coefficient array at (cu, cv).
struct Shifted {
  double coef[4][4][4], err[4][4][4];
};
void shift(const Coefs& c, int k, double cu, double cv, Shifted& out) {
  double a[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a[i][j] = c[i][j][k];
  tm::taylor_shift2(a, cu, cv, out.coef, out.err);
}

using ModelVec = std::array<tm::Model, 3>;

ModelVec cross(const ModelVec& x, const ModelVec& y, const tm::Frame& f) {
  return {tm::product(x[1], y[2], f) - tm::product(x[2], y[1], f),
          tm::product(x[2], y[0], f) - tm::product(x[0], y[2], f),
          tm::product(x[0], y[1], f) - tm::product(x[1], y[0], f)};
}
ModelVec operator+(const ModelVec& x, const ModelVec& y) { return {x[0] + y[0], x[1] + y[1], x[2] + y[2]}; }
ModelVec scaled(const ModelVec& x, double k) { return {x[0] * k, x[1] * k, x[2] * k}; }

// A polynomial's model and, when asked, the models of its two partial derivatives.
struct PolyModels {
  ModelVec value, du, dv;
};
PolyModels models_of(const Coefs& c, const tm::Frame& f, bool derivatives) {
  PolyModels m;
  for (int k = 0; k < 3; ++k) {
    Shifted s;
    shift(c, k, f.c[0], f.c[1], s);
    m.value[k] = tm::from_coefficients(s.coef, s.err, f);
    if (derivatives) {
      m.du[k] = tm::partial_from_coefficients(s.coef, s.err, f, 0);
      m.dv[k] = tm::partial_from_coefficients(s.coef, s.err, f, 1);
    }
  }
  return m;
}

PatchPoint<aa::Affine> block(const BezierShape& shape, const aa::Affine& u, const aa::Affine& v, Derivatives need) {
  const aa::Affine* const x[2] = {&u, &v};
  const aa::Interval box[2] = {u.range(), v.range()};
  const tm::Frame f = tm::frame_of(x, box, 2);
  auto out = [&](const tm::Model& m) { return tm::to_form(m, f, x, 1.0, 0.0, aa::Interval::entire()); };
  const bool position_derivatives = need >= Derivatives::Position;
  const bool normal_derivatives = need == Derivatives::Normal;
  const PolyModels P = models_of(shape.a, f, position_derivatives);
  const PolyModels A = models_of(shape.apex_v0 ? shape.aq : shape.au, f, normal_derivatives);
  const PolyModels B = models_of(shape.av, f, normal_derivatives);
  const ModelVec N = scaled(cross(A.value, B.value, f), shape.flip);
  PatchPoint<aa::Affine> r;
  for (int k = 0; k < 3; ++k)
    r.P[k] = position_derivatives ? Dual<aa::Affine>(out(P.value[k]), out(P.du[k]), out(P.dv[k]))
                                  : Dual<aa::Affine>(out(P.value[k]));
  if (normal_derivatives) {
    const ModelVec Nu = scaled(cross(A.du, B.value, f) + cross(A.value, B.du, f), shape.flip);
    const ModelVec Nv = scaled(cross(A.dv, B.value, f) + cross(A.value, B.dv, f), shape.flip);
    for (int k = 0; k < 3; ++k) r.N[k] = Dual<aa::Affine>(out(N[k]), out(Nu[k]), out(Nv[k]));
  } else {
    for (int k = 0; k < 3; ++k) r.N[k] = Dual<aa::Affine>(out(N[k]));
  }
  return r;
}

// Intervals: each polynomial's range from its expansion (tight: the centred form), the normal
// and its derivatives from those ranges by interval arithmetic (products of models would be
// tighter still but cost more than the whole interval shader).
PatchPoint<aa::Interval> block(const BezierShape& shape, const aa::Interval& u, const aa::Interval& v,
                               Derivatives need) {
  using I = aa::Interval;
  const I box[2] = {u, v};
  const tm::Frame f = tm::frame_of(box, 2);
  auto range = [&](const tm::Model& m) { return tm::to_range(m, f, 1.0, 0.0, I::entire()); };
  auto ranges = [&](const ModelVec& m) { return Vec3<I>(range(m[0]), range(m[1]), range(m[2])); };
  const bool position_derivatives = need >= Derivatives::Position;
  const bool normal_derivatives = need == Derivatives::Normal;
  const PolyModels P = models_of(shape.a, f, position_derivatives);
  const PolyModels A = models_of(shape.apex_v0 ? shape.aq : shape.au, f, normal_derivatives);
  const PolyModels B = models_of(shape.av, f, normal_derivatives);
  const Vec3<I> a = ranges(A.value), b = ranges(B.value);
  const Vec3<I> N = shading::cross(a, b) * shape.flip;
  PatchPoint<I> r;
  for (int k = 0; k < 3; ++k)
    r.P[k] =
        position_derivatives ? Dual<I>(range(P.value[k]), range(P.du[k]), range(P.dv[k])) : Dual<I>(range(P.value[k]));
  if (normal_derivatives) {
    const Vec3<I> au = ranges(A.du), av = ranges(A.dv), bu = ranges(B.du), bv = ranges(B.dv);
    const Vec3<I> Nu = (shading::cross(au, b) + shading::cross(a, bu)) * shape.flip;
    const Vec3<I> Nv = (shading::cross(av, b) + shading::cross(a, bv)) * shape.flip;
    for (int k = 0; k < 3; ++k) r.N[k] = Dual<I>(N[k], Nu[k], Nv[k]);
  } else {
    for (int k = 0; k < 3; ++k) r.N[k] = Dual<I>(N[k]);
  }
  return r;
}

}  // namespace

PatchPoint<aa::Affine> bezier_block(const BezierShape& shape, const aa::Affine& u, const aa::Affine& v,
                                    Derivatives need) {
  return block(shape, u, v, need);
}
PatchPoint<aa::Interval> bezier_block(const BezierShape& shape, const aa::Interval& u, const aa::Interval& v,
                                      Derivatives need) {
  return block(shape, u, v, need);
}

}  // namespace surface
