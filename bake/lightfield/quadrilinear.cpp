#include "lightfield/quadrilinear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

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

float depth_tolerance(const Slab& slab, const SlabGrid& g, const Box3& bounds) {
  const double spacing =
      std::max(glm::length(slab.image.edge_a) / (g.nu - 1), glm::length(slab.image.edge_b) / (g.nv - 1));
  const int axis = slab.id.axis;
  return float(kDepthToleranceSpacings * spacing / (bounds.max[axis] - bounds.min[axis]));
}

RayLookup lookup_surface_point(const LightField& field, const glm::dvec3& eye_d, const glm::dvec3& point_d) {
  RayLookup r;
  const glm::vec3 eye(eye_d), point(point_d), direction = point - eye;
  r.slab = field.find_slab(slab_for_direction(glm::dvec3(direction)));
  if (r.slab < 0) return r;
  const SlabGrid& g = field.grid;
  const SlabSamples& slab = field.slabs[std::size_t(r.slab)];
  const int axis = slab.geometry.id.axis;
  // The slab table's float values, as the shader reads them.
  const glm::vec3 cam_o(slab.geometry.camera.origin), edge_s(slab.geometry.camera.edge_a),
      edge_t(slab.geometry.camera.edge_b), img_o(slab.geometry.image.origin), edge_u(slab.geometry.image.edge_a),
      edge_v(slab.geometry.image.edge_b);
  auto inv2 = [](const glm::dvec3& e) { return float(1.0 / glm::dot(e, e)); };
  const float is = inv2(slab.geometry.camera.edge_a), it = inv2(slab.geometry.camera.edge_b),
              iu = inv2(slab.geometry.image.edge_a), iv = inv2(slab.geometry.image.edge_b);
  const float depth_origin = float(field.bounds.min[axis]);
  const float depth_scale = float(1.0 / (field.bounds.max[axis] - field.bounds.min[axis]));
  const float tolerance = depth_tolerance(slab.geometry, g, field.bounds);

  const glm::vec3 pc = eye + ((cam_o[axis] - eye[axis]) / direction[axis]) * direction;
  const glm::vec3 pi = eye + ((img_o[axis] - eye[axis]) / direction[axis]) * direction;
  const float s = glm::dot(pc - cam_o, edge_s) * is, t = glm::dot(pc - cam_o, edge_t) * it;
  const float u = glm::dot(pi - img_o, edge_u) * iu, v = glm::dot(pi - img_o, edge_v) * iv;
  r.coord = SlabCoord{s, t, u, v};
  if (!(u >= 0.0f && u <= 1.0f && v >= 0.0f && v <= 1.0f)) return r;
  r.covered = true;
  const float point_depth = (point[axis] - depth_origin) * depth_scale;
  const AxisTap ts = axis_tap(s, g.ns), tt = axis_tap(t, g.nt);
  // Pass 1: each camera sample's ray towards the point, its image-plane taps, and, of the samples
  // with a weight, the one whose depth comes closest to the point's.
  struct Layer {
    std::size_t layer = 0;
    float w_st = 0;
    AxisTap tu, tv;
  };
  Layer layers[4];
  float closest = std::numeric_limits<float>::infinity();
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      Layer& L = layers[2 * dj + di];
      L.layer = std::size_t(tt.i0 + dj) * g.ns + std::size_t(ts.i0 + di);
      L.w_st = (di ? ts.w : 1.0f - ts.w) * (dj ? tt.w : 1.0f - tt.w);
      const glm::vec3 c =
          cam_o + (float(ts.i0 + di) / float(g.ns - 1)) * edge_s + (float(tt.i0 + dj) / float(g.nt - 1)) * edge_t;
      const glm::vec3 q = c + ((img_o[axis] - c[axis]) / (point[axis] - c[axis])) * (point - c);
      L.tu = axis_tap(glm::dot(q - img_o, edge_u) * iu, g.nu);
      L.tv = axis_tap(glm::dot(q - img_o, edge_v) * iv, g.nv);
      for (int dl = 0; dl < 2; ++dl)
        for (int dk = 0; dk < 2; ++dk) {
          const float w = L.w_st * ((dk ? L.tu.w : 1.0f - L.tu.w) * (dl ? L.tv.w : 1.0f - L.tv.w));
          const std::size_t n = (L.layer * g.nv + std::size_t(L.tv.i0 + dl)) * g.nu + std::size_t(L.tu.i0 + dk);
          if (w > 0.0f) closest = std::min(closest, std::abs(slab.depth[n] - point_depth));
        }
    }
  // Pass 2: the samples within the tolerance of the closest one count.
  const float limit = closest + tolerance;
  glm::vec4 seen(0.0f);
  float seen_weight = 0.0f;
  for (const Layer& L : layers)
    for (int dl = 0; dl < 2; ++dl)
      for (int dk = 0; dk < 2; ++dk) {
        const float w = L.w_st * ((dk ? L.tu.w : 1.0f - L.tu.w) * (dl ? L.tv.w : 1.0f - L.tv.w));
        const std::size_t n = (L.layer * g.nv + std::size_t(L.tv.i0 + dl)) * g.nu + std::size_t(L.tu.i0 + dk);
        if (std::abs(slab.depth[n] - point_depth) <= limit) {
          seen += w * glm::vec4(slab.value[4 * n], slab.value[4 * n + 1], slab.value[4 * n + 2], slab.value[4 * n + 3]);
          seen_weight += w;
        }
        r.error = std::max(r.error, slab.acquisition(n) + slab.interpolation(n));
      }
  r.value = seen_weight > 0.0f ? seen / seen_weight : glm::vec4(0.0f);
  return r;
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
