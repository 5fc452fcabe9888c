#include "lightfield/quadrilinear.hpp"

#include <algorithm>
#include <cmath>

namespace lightfield {

namespace {

// GLSL's mix: x * (1 - a) + y * a.
glm::vec4 mix(const glm::vec4& x, const glm::vec4& y, float a) { return x * (1.0f - a) + y * a; }

glm::vec4 texel(const SlabSamples& slab, const SlabGrid& g, std::size_t layer, int k, int l) {
  const std::size_t i = (layer * g.nv + std::size_t(l)) * g.nu + std::size_t(k);
  return {slab.value[4 * i], slab.value[4 * i + 1], slab.value[4 * i + 2], slab.value[4 * i + 3]};
}

glm::vec4 bilinear(const SlabSamples& slab, const SlabGrid& g, std::size_t layer, AxisTap tu, AxisTap tv) {
  const glm::vec4 c00 = texel(slab, g, layer, tu.i0, tv.i0);
  const glm::vec4 c10 = texel(slab, g, layer, tu.i0 + 1, tv.i0);
  const glm::vec4 c01 = texel(slab, g, layer, tu.i0, tv.i0 + 1);
  const glm::vec4 c11 = texel(slab, g, layer, tu.i0 + 1, tv.i0 + 1);
  return mix(mix(c00, c10, tu.w), mix(c01, c11, tu.w), tv.w);
}

}  // namespace

AxisTap axis_tap(float x, int n) {
  const float c = x >= 0.0f ? std::min(x, 1.0f) : 0.0f;  // also maps NaN to 0
  const float f = c * float(n - 1);
  const int i0 = std::min(static_cast<int>(std::floor(f)), n - 2);
  return {i0, f - float(i0)};
}

glm::vec4 slab_texel(const LightField& field, int slab, int i, int j, int k, int l) {
  const SlabGrid& g = field.grid;
  return texel(field.slabs[slab], g, std::size_t(j) * g.ns + i, k, l);
}

glm::vec4 lookup_slab(const LightField& field, int slab_index, float s, float t, float u, float v) {
  const SlabGrid& g = field.grid;
  const SlabSamples& slab = field.slabs[slab_index];
  const AxisTap ts = axis_tap(s, g.ns), tt = axis_tap(t, g.nt);
  const AxisTap tu = axis_tap(u, g.nu), tv = axis_tap(v, g.nv);
  const std::size_t l00 = std::size_t(tt.i0) * g.ns + std::size_t(ts.i0);
  const std::size_t l10 = l00 + 1, l01 = l00 + std::size_t(g.ns), l11 = l01 + 1;
  return mix(mix(bilinear(slab, g, l00, tu, tv), bilinear(slab, g, l10, tu, tv), ts.w),
             mix(bilinear(slab, g, l01, tu, tv), bilinear(slab, g, l11, tu, tv), ts.w), tt.w);
}

float lookup_error(const LightField& field, int slab_index, float s, float t, float u, float v) {
  const SlabGrid& g = field.grid;
  const SlabSamples& slab = field.slabs[slab_index];
  const AxisTap ts = axis_tap(s, g.ns), tt = axis_tap(t, g.nt);
  const AxisTap tu = axis_tap(u, g.nu), tv = axis_tap(v, g.nv);
  float e = 0.0f;
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di)
      for (int dl = 0; dl < 2; ++dl)
        for (int dk = 0; dk < 2; ++dk) {
          const std::size_t n = g.index(ts.i0 + di, tt.i0 + dj, tu.i0 + dk, tv.i0 + dl);
          e = std::max(e, slab.acquisition(n) + slab.interpolation(n));
        }
  return e;
}

RayLookup lookup_ray(const LightField& field, const Ray& ray) {
  RayLookup r;
  r.slab = field.find_slab(slab_for_direction(ray.direction));
  if (r.slab < 0) return r;
  const auto coord = ray_to_slab(field.slabs[r.slab].geometry, ray);
  if (!coord) return r;
  r.coord = *coord;
  if (!(coord->u >= 0.0 && coord->u <= 1.0 && coord->v >= 0.0 && coord->v <= 1.0)) return r;
  r.covered = true;
  const auto s = float(coord->s), t = float(coord->t), u = float(coord->u), v = float(coord->v);
  r.value = lookup_slab(field, r.slab, s, t, u, v);
  r.error = lookup_error(field, r.slab, s, t, u, v);
  return r;
}

}  // namespace lightfield
