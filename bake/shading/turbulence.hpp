#pragma once
// Turbulence as the blue marble shader uses it (SHADERS.md): the sum of scale * noise(PP / scale)
// for scale = 1, 1/2, 1/4, ... while scale > 2 pixelsize, plus, if the loop stopped with
// scale > pixelsize, one more octave weighted by clamp(scale / pixelsize - 1, 0, 1); at most
// kTurbulenceOctaves octaves.
//
// Branch-free form used here (identical for point samples): octave k (scale 2^-k) has weight
//   w_k = clamp(2^-k / pixelsize - 1, 0, 1),
// which is 1 while 2^-k >= 2 pixelsize, the loop's final weight for the first octave below that,
// and 0 for every later one (their scale is <= pixelsize). pixelsize = 0 gives weight 1 for all
// 16 octaves. Octaves whose weight is certainly 0 over the whole range are not evaluated.

#include "shading/noise.hpp"

namespace shading {

inline constexpr int kTurbulenceOctaves = 16;

template <class S>
S turbulence(const Vec3<S>& PP, const S& pixelsize) {
  using namespace aa;
  S sum(0.0);
  S inv_pixel = 1.0 / pixelsize;
  double scale = 1.0;
  for (int k = 0; k < kTurbulenceOctaves; ++k, scale *= 0.5) {
    S w = clamp_range(scale * inv_pixel - 1.0, 0.0, 1.0);
    if (upper_of(w) <= 0.0) break;  // this and every smaller octave weigh exactly 0
    double freq = 1.0 / scale;      // a power of two: PP * freq is exact
    S n = noise(Vec3<S>(PP.x * freq, PP.y * freq, PP.z * freq));
    sum = sum + w * (scale * n);
  }
  return sum;
}

}  // namespace shading
