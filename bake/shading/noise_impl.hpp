#pragma once
// Definitions of the noise templates declared in noise.hpp. Include this only where a new number
// type is instantiated (noise.cpp, and tests with MPFR floats).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "shading/noise.hpp"
#include "shading/noise_block.hpp"

namespace shading {
namespace detail {

// Restrict a fractional coordinate to [0, 1]. For duals the derivative is kept: inside the cell
// being evaluated the restriction is the identity, and outside it the value is not used.
template <class T>
T restrict_unit(const T& f) {
  using namespace aa;
  if constexpr (is_dual<T>::value) {
    return T(clamp_range(f.v, 0.0, 1.0), f.du, f.dv);
  } else {
    return clamp_range(f, 0.0, 1.0);
  }
}

template <class T>
T join_any(const T& a, const T& b) {
  if constexpr (is_dual<T>::value)
    return T(join(a.v, b.v), join(a.du, b.du), join(a.dv, b.dv));
  else
    return join(a, b);
}

// The cells [first, last] that a coordinate can lie in; `ok` false when there are too many or the
// bounds are not finite (then the caller uses the certified range).
struct CellSpan {
  int64_t first = 0, last = 0;
  bool ok = true;
  int64_t count() const { return last - first + 1; }
};

template <class T>
CellSpan cell_span(const T& x) {
  using namespace aa;
  const auto& xv = value_of(x);
  CellSpan c;
  if constexpr (!is_range_v<std::remove_cvref_t<decltype(xv)>>) {
    double fl = double(floor(xv));
    if (!std::isfinite(fl) || std::abs(fl) > 0x1p52) {
      c.ok = false;
      return c;
    }
    c.first = c.last = int64_t(fl);
  } else {
    double lo = lower_of(xv), hi = upper_of(xv);
    if (!std::isfinite(lo) || !std::isfinite(hi) || std::abs(lo) > 0x1p52 || std::abs(hi) > 0x1p52 ||
        hi - lo > double(kNoiseCellCap)) {
      c.ok = false;
      return c;
    }
    c.first = int64_t(std::floor(lo));
    double fh = std::floor(hi);
    // A range ending exactly on a lattice plane needs no cell beyond it: the left cell at f = 1
    // gives the same value (the noise is continuous).
    if (fh == hi && fh > lo) fh -= 1.0;
    c.last = int64_t(fh);
  }
  return c;
}

// Hermite pieces of one fractional coordinate.
template <class T>
struct HermiteAxis {
  T A, B, w;  // slope bases A (corner 0), B (corner 1) and value weight w of corner 1
  explicit HermiteAxis(const T& f) {
    T g = 1.0 - f;
    T ff = f * f;
    A = f * g * g;
    B = -(ff * g);
    w = ff * (3.0 - 2.0 * f);
  }
};

template <class T>
T lerp_w(const T& a, const T& b, const T& w) {
  return a + w * (b - a);
}

template <class T>
T noise1_cell(const T& f, int64_t i, uint32_t channel) {
  double g0 = noise_gradient(i, 0, 0, 0, channel);
  double g1 = noise_gradient(i + 1, 0, 0, 0, channel);
  T g = 1.0 - f;
  T n1 = f * g * (g0 * g - g1 * f);
  return 0.5 + 2.0 * n1;
}

template <class T>
T noise3_cell(const Vec3<T>& f, int64_t i, int64_t j, int64_t k, uint32_t channel) {
  HermiteAxis<T> hx(f.x), hy(f.y), hz(f.z);
  // Gradients of the 8 corners: grad[cx][cy][cz][axis].
  double grad[2][2][2][3];
  noise_cell_gradients(i, j, k, channel, grad);
  T ex[2][2], ey[2][2], ez[2][2];
  for (int c1 = 0; c1 < 2; ++c1)
    for (int c2 = 0; c2 < 2; ++c2) {
      ex[c1][c2] = grad[0][c1][c2][0] * hx.A + grad[1][c1][c2][0] * hx.B;  // blend y (c1), z (c2)
      ey[c1][c2] = grad[c1][0][c2][1] * hy.A + grad[c1][1][c2][1] * hy.B;  // blend x (c1), z (c2)
      ez[c1][c2] = grad[c1][c2][0][2] * hz.A + grad[c1][c2][1][2] * hz.B;  // blend x (c1), y (c2)
    }
  T tx = lerp_w(lerp_w(ex[0][0], ex[1][0], hy.w), lerp_w(ex[0][1], ex[1][1], hy.w), hz.w);
  T ty = lerp_w(lerp_w(ey[0][0], ey[1][0], hx.w), lerp_w(ey[0][1], ey[1][1], hx.w), hz.w);
  T tz = lerp_w(lerp_w(ez[0][0], ez[1][0], hx.w), lerp_w(ez[0][1], ez[1][1], hx.w), hy.w);
  return 0.5 + kNoise3Scale * (tx + ty + tz);
}

// The certified range of the noise, with derivative bounds for duals.
template <class T>
T noise1_global(const T& x) {
  if constexpr (is_dual<T>::value) {
    using S = decltype(x.v);
    S slope = certified_range<S>(-kNoise1SlopeBound, kNoise1SlopeBound);
    return T(certified_range<S>(0.0, 1.0), slope * x.du, slope * x.dv);
  } else {
    return certified_range<T>(0.0, 1.0);
  }
}
template <class T>
T noise3_global(const Vec3<T>& p) {
  if constexpr (is_dual<T>::value) {
    using S = decltype(p.x.v);
    S sx = certified_range<S>(-kNoise3SlopeBound, kNoise3SlopeBound);
    S sy = certified_range<S>(-kNoise3SlopeBound, kNoise3SlopeBound);
    S sz = certified_range<S>(-kNoise3SlopeBound, kNoise3SlopeBound);
    return T(certified_range<S>(0.0, 1.0), sx * p.x.du + sy * p.y.du + sz * p.z.du,
             sx * p.x.dv + sy * p.y.dv + sz * p.z.dv);
  } else {
    return certified_range<T>(0.0, 1.0);  // contains [1/2 - 3K/4, 1/2 + 3K/4]
  }
}

// Width of a value (0 for point types).
template <class S>
double width_of(const S& x) {
  if constexpr (is_range_v<S>)
    return upper_of(x) - lower_of(x);
  else
    return 0.0;
}
template <class S>
const S& narrower(const S& a, const S& b) {
  return width_of(a) <= width_of(b) ? a : b;
}

// A range-type result is never wider than the certified range: the value part is clamped to
// [0, 1] (the noise lies there, so clamping every enclosed value keeps the true one) or replaced
// by the certified range where that is narrower; a derivative part wider than the slope bound's
// is replaced by it. global_of() gives the certified form (noise*_global).
template <class T, class Global>
T within_certified(const T& r, Global&& global_of) {
  using namespace aa;
  if constexpr (is_dual<T>::value) {
    using S = decltype(r.v);
    if constexpr (is_range_v<S>) {
      T global = global_of();
      S clamped = clamp(r.v, S(0.0), S(1.0));
      return T(narrower(clamped, global.v), narrower(r.du, global.du), narrower(r.dv, global.dv));
    } else {
      return r;
    }
  } else if constexpr (is_range_v<T>) {
    if (lower_of(r) >= 0.0 && upper_of(r) <= 1.0) return r;
    T clamped = clamp(r, T(0.0), T(1.0));
    if (width_of(clamped) <= 1.0) return clamped;
    return global_of();
  } else {
    return r;
  }
}

template <class T>
constexpr bool is_affine_based() {
  if constexpr (is_dual<T>::value)
    return std::is_same_v<decltype(std::declval<T>().v), aa::Affine>;
  else
    return std::is_same_v<T, aa::Affine>;
}

// One cell of affine-based T through the block approximation (noise_block.hpp): the cell's
// polynomial as one first-order form over the cell part of the range, and for duals its
// gradient forms for the chain rule. f holds the unrestricted fractional coordinates.
template <class T>
T noise3_cell_affine(const Vec3<T>& f, int64_t i, int64_t j, int64_t k, uint32_t channel) {
  const Vec3<aa::Affine> fv(value_of(f.x), value_of(f.y), value_of(f.z));
  const aa::Interval box[3] = {cell_part(fv.x.range()), cell_part(fv.y.range()), cell_part(fv.z.range())};
  if constexpr (is_dual<T>::value) {
    Vec3<aa::Affine> grad;
    aa::Affine v = noise3_cell_block(fv, box, i, j, k, channel, &grad);
    aa::Affine du = grad.x * f.x.du + grad.y * f.y.du + grad.z * f.z.du;
    aa::Affine dv = grad.x * f.x.dv + grad.y * f.y.dv + grad.z * f.z.dv;
    return T(std::move(v), std::move(du), std::move(dv));
  } else {
    return noise3_cell_block(fv, box, i, j, k, channel, nullptr);
  }
}
template <class T>
T noise1_cell_affine(const T& f, int64_t i, uint32_t channel) {
  const aa::Affine& fv = value_of(f);
  const aa::Interval box = cell_part(fv.range());
  if constexpr (is_dual<T>::value) {
    aa::Affine slope;
    aa::Affine v = noise1_cell_block(fv, box, i, channel, &slope);
    return T(std::move(v), slope * f.du, slope * f.dv);
  } else {
    return noise1_cell_block(fv, box, i, channel, nullptr);
  }
}

// The same for interval-based T: the range of the expansion (noise3_cell_range), which is
// tighter than interval arithmetic on the Hermite polynomials on all but cell-sized boxes.
template <class T>
constexpr bool is_interval_based() {
  if constexpr (is_dual<T>::value)
    return std::is_same_v<decltype(std::declval<T>().v), aa::Interval>;
  else
    return std::is_same_v<T, aa::Interval>;
}
template <class T>
T noise3_cell_interval(const Vec3<T>& f, int64_t i, int64_t j, int64_t k, uint32_t channel) {
  const aa::Interval box[3] = {cell_part(value_of(f.x)), cell_part(value_of(f.y)), cell_part(value_of(f.z))};
  if constexpr (is_dual<T>::value) {
    Vec3<aa::Interval> grad;
    aa::Interval v = noise3_cell_range(box, i, j, k, channel, &grad);
    return T(v, grad.x * f.x.du + grad.y * f.y.du + grad.z * f.z.du,
             grad.x * f.x.dv + grad.y * f.y.dv + grad.z * f.z.dv);
  } else {
    return noise3_cell_range(box, i, j, k, channel, nullptr);
  }
}
template <class T>
T noise1_cell_interval(const T& f, int64_t i, uint32_t channel) {
  const aa::Interval box = cell_part(value_of(f));
  if constexpr (is_dual<T>::value) {
    aa::Interval slope;
    aa::Interval v = noise1_cell_range(box, i, channel, &slope);
    return T(v, slope * f.du, slope * f.dv);
  } else {
    return noise1_cell_range(box, i, channel, nullptr);
  }
}

// One cell of the 3-D noise from the unrestricted fractional coordinates f of that cell, for
// every number type: the blocks for affine and interval types, the Hermite polynomial on the
// coordinates restricted to the cell otherwise (point types need no restriction).
template <class T>
T noise3_cell_any(const Vec3<T>& f, int64_t i, int64_t j, int64_t k, uint32_t channel, bool restrict) {
  if constexpr (is_affine_based<T>())
    return noise3_cell_affine(f, i, j, k, channel);
  else if constexpr (is_interval_based<T>())
    return noise3_cell_interval(f, i, j, k, channel);
  else if (!restrict)
    return noise3_cell(f, i, j, k, channel);
  else
    return noise3_cell(Vec3<T>(restrict_unit(f.x), restrict_unit(f.y), restrict_unit(f.z)), i, j, k, channel);
}
template <class T>
T noise1_cell_any(const T& f, int64_t i, uint32_t channel, bool restrict) {
  if constexpr (is_affine_based<T>())
    return noise1_cell_affine(f, i, channel);
  else if constexpr (is_interval_based<T>())
    return noise1_cell_interval(f, i, channel);
  else
    return noise1_cell(restrict ? restrict_unit(f) : f, i, channel);
}

template <class T>
T noise1_channel(const T& x, uint32_t channel, int64_t offset) {
  CellSpan c = cell_span(x);
  if (!c.ok) return noise1_global(x);
  if (c.count() == 1)
    return within_certified(noise1_cell_any(T(x - double(c.first)), c.first + offset, channel, false),
                            [&] { return noise1_global(x); });
  if constexpr (is_affine_based<T>()) {
    // one linear part across the cells instead of a join (noise_block.hpp)
    if constexpr (is_dual<T>::value) {
      aa::Affine slope;
      aa::Affine v = noise1_cells_block(x.v, c.first, c.last, offset, channel, &slope);
      return within_certified(T(std::move(v), slope * x.du, slope * x.dv), [&] { return noise1_global(x); });
    } else {
      return within_certified(noise1_cells_block(x, c.first, c.last, offset, channel, nullptr),
                              [&] { return noise1_global(x); });
    }
  }
  T result{};
  for (int64_t i = c.first; i <= c.last; ++i) {
    T part = noise1_cell_any(T(x - double(i)), i + offset, channel, true);
    result = i == c.first ? part : join_any(result, part);
  }
  return within_certified(result, [&] { return noise1_global(x); });
}

template <class T>
T noise3_channel(const Vec3<T>& p, uint32_t channel, const int64_t* offset) {
  CellSpan cx = cell_span(p.x), cy = cell_span(p.y), cz = cell_span(p.z);
  if (!cx.ok || !cy.ok || !cz.ok || cx.count() * cy.count() * cz.count() > kNoiseCellCap) return noise3_global(p);
  if (cx.count() == 1 && cy.count() == 1 && cz.count() == 1) {
    Vec3<T> f(T(p.x - double(cx.first)), T(p.y - double(cy.first)), T(p.z - double(cz.first)));
    return within_certified(
        noise3_cell_any(f, cx.first + offset[0], cy.first + offset[1], cz.first + offset[2], channel, false),
        [&] { return noise3_global(p); });
  }
  if constexpr (is_affine_based<T>()) {
    // one linear part across the cells instead of a join of per-cell forms (noise_block.hpp)
    const int64_t first[3] = {cx.first, cy.first, cz.first}, last[3] = {cx.last, cy.last, cz.last};
    const Vec3<aa::Affine> pv(value_of(p.x), value_of(p.y), value_of(p.z));
    if constexpr (is_dual<T>::value) {
      Vec3<aa::Affine> grad;
      aa::Affine v = noise3_cells_block(pv, first, last, offset, channel, &grad);
      aa::Affine du = grad.x * p.x.du + grad.y * p.y.du + grad.z * p.z.du;
      aa::Affine dv = grad.x * p.x.dv + grad.y * p.y.dv + grad.z * p.z.dv;
      return within_certified(T(std::move(v), std::move(du), std::move(dv)), [&] { return noise3_global(p); });
    } else {
      return within_certified(noise3_cells_block(pv, first, last, offset, channel, nullptr),
                              [&] { return noise3_global(p); });
    }
  }
  T result{};
  bool first = true;
  for (int64_t i = cx.first; i <= cx.last; ++i)
    for (int64_t j = cy.first; j <= cy.last; ++j)
      for (int64_t k = cz.first; k <= cz.last; ++k) {
        // The blocks clip each coordinate's box to the cell; the Hermite polynomial needs the
        // coordinates restricted to it (correct for every point of that cell).
        Vec3<T> f(T(p.x - double(i)), T(p.y - double(j)), T(p.z - double(k)));
        T part = noise3_cell_any(f, i + offset[0], j + offset[1], k + offset[2], channel, true);
        result = first ? part : join_any(result, part);
        first = false;
      }
  return within_certified(result, [&] { return noise3_global(p); });
}

}  // namespace detail

template <class T>
T noise(const T& x) {
  return detail::noise1_channel(x, 0, 0);
}

template <class T>
T noise(const Vec3<T>& p) {
  static constexpr int64_t zero[3] = {0, 0, 0};
  return detail::noise3_channel(p, 0, zero);
}

template <class T>
Vec3<T> point_noise(const T& x) {
  return Vec3<T>(detail::noise1_channel(x, 0, kPointNoiseOffsets[0][0]),
                 detail::noise1_channel(x, 0, kPointNoiseOffsets[1][0]),
                 detail::noise1_channel(x, 0, kPointNoiseOffsets[2][0]));
}

template <class T>
Vec3<T> point_noise(const Vec3<T>& p) {
  return Vec3<T>(detail::noise3_channel(p, 0, kPointNoiseOffsets[0]),
                 detail::noise3_channel(p, 0, kPointNoiseOffsets[1]),
                 detail::noise3_channel(p, 0, kPointNoiseOffsets[2]));
}

}  // namespace shading
