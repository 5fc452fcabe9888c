// The lattice hash and the explicit instantiations of noise for the project's number types.
#include "shading/noise_impl.hpp"

namespace shading {

namespace {
inline uint32_t mix32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}
}  // namespace

uint32_t noise_hash(int64_t i, int64_t j, int64_t k, uint32_t axis, uint32_t channel) {
  uint32_t h = mix32(channel * 0x9E3779B9u + 0x632BE5ABu);
  h = mix32(h ^ uint32_t(uint64_t(i)));
  h = mix32(h + uint32_t(uint64_t(j)));
  h = mix32(h ^ uint32_t(uint64_t(k)));
  h = mix32(h + 0x85EBCA6Bu * (axis + 1u));
  return h;
}

double noise_gradient(int64_t i, int64_t j, int64_t k, uint32_t axis, uint32_t channel) {
  return double(noise_hash(i, j, k, axis, channel)) * 0x1p-31 - 1.0;
}

void noise_cell_gradients(int64_t i, int64_t j, int64_t k, uint32_t channel, double g[2][2][2][3]) {
  const uint32_t h0 = mix32(channel * 0x9E3779B9u + 0x632BE5ABu);
  for (int cx = 0; cx < 2; ++cx) {
    const uint32_t hi = mix32(h0 ^ uint32_t(uint64_t(i + cx)));
    for (int cy = 0; cy < 2; ++cy) {
      const uint32_t hj = mix32(hi + uint32_t(uint64_t(j + cy)));
      for (int cz = 0; cz < 2; ++cz) {
        const uint32_t hk = mix32(hj ^ uint32_t(uint64_t(k + cz)));
        for (uint32_t a = 0; a < 3; ++a) g[cx][cy][cz][a] = double(mix32(hk + 0x85EBCA6Bu * (a + 1u))) * 0x1p-31 - 1.0;
      }
    }
  }
}

#define SHADEBAKE_NOISE_INSTANTIATE(T)       \
  template T noise<T>(const T&);             \
  template T noise<T>(const Vec3<T>&);       \
  template Vec3<T> point_noise<T>(const T&); \
  template Vec3<T> point_noise<T>(const Vec3<T>&);
SHADEBAKE_NOISE_INSTANTIATE(double)
SHADEBAKE_NOISE_INSTANTIATE(Dual<double>)
SHADEBAKE_NOISE_INSTANTIATE(aa::Interval)
SHADEBAKE_NOISE_INSTANTIATE(Dual<aa::Interval>)
SHADEBAKE_NOISE_INSTANTIATE(aa::Affine)
SHADEBAKE_NOISE_INSTANTIATE(Dual<aa::Affine>)

}  // namespace shading
