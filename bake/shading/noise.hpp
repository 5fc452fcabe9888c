#pragma once
// RenderMan noise: a deterministic gradient lattice noise with cubic Hermite blending, after Ward's
// Hermite noise (Graphics Gems II). Exact definition (the point sample computes it in the number
// type; range types bound it rigorously):
//
//   Lattice hash. For integer cell corner (i, j, k), axis a and channel c, with 32-bit unsigned
//   wrap-around arithmetic throughout:
//     h = mix(c * 0x9E3779B9 + 0x632BE5AB); h = mix(h ^ i); h = mix(h + j); h = mix(h ^ k);
//     h = mix(h + 0x85EBCA6B * (a + 1))
//   with mix(x) = x ^= x >> 16; x *= 0x7FEB352D; x ^= x >> 15; x *= 0x846CA68B; x ^= x >> 16.
//   (i, j, k are the corner's coordinates as int64 reduced modulo 2^32.)
//   The gradient component is g_a = h * 2^-31 - 1, an exact double in [-1, 1).
//
//   Hermite bases on the fractional coordinate f in [0, 1] (value 0 and slope 1 at one end):
//     A(f) = f (1-f)^2  (slope at f = 0),   B(f) = -f^2 (1-f)  (slope at f = 1),
//     w(f) = f^2 (3 - 2f),  and the value bases 1 - w(f) (corner 0) and w(f) (corner 1).
//
//   1-D: x in cell i, f = x - i:  n1(x) = g_i A(f) + g_(i+1) B(f) = f (1-f) (g_i (1-f) - g_(i+1) f),
//        noise(x) = 1/2 + 2 n1(x).
//   3-D: p in cell (i,j,k), f = p - (i,j,k): the tensor-product Hermite interpolant with value 0,
//        gradient g_c at each of the 8 corners c and zero cross derivatives:
//          n3 = sum_a sum_c g_c,a  H1(c_a, f_a)  prod_(b != a) H0(c_b, f_b),
//        H1(0, f) = A(f), H1(1, f) = B(f), H0(0, f) = 1 - w(f), H0(1, f) = w(f);
//        noise(p) = 1/2 + K n3(p), K = 0x1.5555555555555p-1 (the double just below 2/3).
//   Point-valued noise: three float noises of the argument offset by whole lattice vectors
//   (noise(p + o_c), o_c in kPointNoiseOffsets); the offset is applied to the cell index, so it is
//   exact in floating point.
//
// Value range (proof): |A| + |B| = f (1-f) <= 1/4 on [0, 1] and the value bases are >= 0 and sum
// to 1 along every axis, so for 1-D |n1| <= 1/4 and for 3-D each axis term is <= 1/4 in magnitude,
// |n3| <= 3/4. Hence noise(x) in [0, 1] (reached at f = 1/2 with opposite-sign unit gradients) and
// noise(p) in [1/2 - 3K/4, 1/2 + 3K/4], inside [0, 1] (the certified range used beyond the cap is
// [0, 1] for both). Hashed gradients rarely align: dense samples of the 3-D noise fill about
// [0.2, 0.8]. At lattice points noise = 1/2.
// The noise is C1 (value and gradient agree across cell faces).
// Slope bound (for derivatives beyond the cell cap): |d noise1/dx| <= 2 and
// |d noise3/dx_a| <= K (1 + 3/4 + 3/4) < 5/3 for each axis a.
//
// Area version (range types): inside one cell the noise is a polynomial in the fractional
// coordinates. Affine forms and intervals evaluate it as one block (noise_block.hpp): its Taylor
// expansion at a point of the cell part of the box, computed in floating point with rounding
// bounds, gives the first-order form (or the range) plus a rigorous remainder; the partial
// derivatives (for dual numbers) come from the same expansion. A range that spans several cells
// (at most kNoiseCellCap in all) is evaluated per cell on the part of the box inside that cell:
// for affine forms as one form with one linear part for all the cells and the hull of their
// rests (noise3_cells_block, noise1_cells_block), for intervals as the hull of the cells' ranges.
// Beyond the cap the certified global range is used. A range result is never wider than the
// certified range: its value is clamped to [0, 1] (the derivative parts to the slope bounds).
// Point types evaluate the Hermite polynomial.
//
// T is a number type S or a dual number Dual<S> (then derivatives follow by the chain rule).

#include <cstdint>

#include "shading/dual.hpp"
#include "shading/vec.hpp"

namespace shading {

inline constexpr double kNoise3Scale = 0x1.5555555555555p-1;
inline constexpr double kNoise1SlopeBound = 2.0;
inline constexpr double kNoise3SlopeBound = 5.0 / 3.0 + 1e-9;  // K * 2.5 < 5/3
inline constexpr int kNoiseCellCap = 8;
// The point-valued noise is (noise(p + o_0), noise(p + o_1), noise(p + o_2)) with these whole
// lattice offsets (1-D: their x components). All noises use channel 0 of the hash.
inline constexpr int64_t kPointNoiseOffsets[3][3] = {{1013, -3217, 577}, {-2311, 797, 4099}, {5519, 2207, -1327}};

uint32_t noise_hash(int64_t i, int64_t j, int64_t k, uint32_t axis, uint32_t channel);
double noise_gradient(int64_t i, int64_t j, int64_t k, uint32_t axis, uint32_t channel);
// The gradients of the 8 corners of cell (i, j, k): g[cx][cy][cz][axis] =
// noise_gradient(i + cx, j + cy, k + cz, axis, channel), with the hash's shared prefixes (channel,
// i, j, k) mixed once instead of once per corner and axis (39 mixing rounds instead of 120).
void noise_cell_gradients(int64_t i, int64_t j, int64_t k, uint32_t channel, double g[2][2][2][3]);

template <class T>
T noise(const T& x);  // 1-D float noise in [0, 1]
template <class T>
T noise(const Vec3<T>& p);  // 3-D float noise in [0, 1]
template <class T>
Vec3<T> point_noise(const T& x);  // 1-D point-valued noise
template <class T>
Vec3<T> point_noise(const Vec3<T>& p);  // 3-D point-valued noise

// Signed variant: 2 noise - 1.
template <class T>
T snoise(const Vec3<T>& p) {
  return 2.0 * noise(p) - 1.0;
}

#define SHADEBAKE_NOISE_EXTERN(T)                   \
  extern template T noise<T>(const T&);             \
  extern template T noise<T>(const Vec3<T>&);       \
  extern template Vec3<T> point_noise<T>(const T&); \
  extern template Vec3<T> point_noise<T>(const Vec3<T>&);
SHADEBAKE_NOISE_EXTERN(double)
SHADEBAKE_NOISE_EXTERN(Dual<double>)
SHADEBAKE_NOISE_EXTERN(aa::Interval)
SHADEBAKE_NOISE_EXTERN(Dual<aa::Interval>)
SHADEBAKE_NOISE_EXTERN(aa::Affine)
SHADEBAKE_NOISE_EXTERN(Dual<aa::Affine>)

}  // namespace shading
