#include "lightfield/bvh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace lightfield {

namespace {

constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();
constexpr int kBins = 16;
constexpr std::size_t kMaxLeafSize = 4;      // a leaf holds at most this many triangles unless they cannot be split
constexpr std::size_t kMaxSahLeafSize = 16;  // SAH may keep up to this many in a leaf when splitting does not pay
constexpr int kMaxSahDepth = 64;             // beyond this depth, split in halves so the stack stays bounded
constexpr int kStackSize = 128;              // >= kMaxSahDepth + log2(2^32 triangles)

// Relative bound on the rounding of a few double operations (pbrt's gamma(n) = n eps / (1 - n eps)).
constexpr double gamma(int n) {
  constexpr double eps = std::numeric_limits<double>::epsilon() * 0.5;
  return (n * eps) / (1 - n * eps);
}

struct Bounds {
  glm::dvec3 min{std::numeric_limits<double>::infinity()};
  glm::dvec3 max{-std::numeric_limits<double>::infinity()};
  void grow(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void grow(const Bounds& b) {
    min = glm::min(min, b.min);
    max = glm::max(max, b.max);
  }
  double area() const {
    if (min.x > max.x) return 0.0;
    const glm::dvec3 e = max - min;
    return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
  }
};

// Slab test against the node's box, conservative under rounding: the far distance is enlarged by
// 2 gamma(3) as in pbrt-v4, so a triangle inside the box is never culled. A zero direction component
// is decided exactly (inside the slab or not): the infinities of 1/0 would give NaN for a ray that
// runs in the plane of a face, and such rays (through a shared edge on a coordinate plane) must not
// slip past both boxes that touch the plane.
bool hit_box(const glm::dvec3& bmin, const glm::dvec3& bmax, const Ray& ray, const glm::dvec3& inv_dir, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int i = 0; i < 3; ++i) {
    if (ray.direction[i] == 0.0) {
      if (ray.origin[i] < bmin[i] || ray.origin[i] > bmax[i]) return false;
      continue;
    }
    double t_near = (bmin[i] - ray.origin[i]) * inv_dir[i];
    double t_far = (bmax[i] - ray.origin[i]) * inv_dir[i];
    if (t_near > t_far) std::swap(t_near, t_far);
    t_far *= 1.0 + 2.0 * gamma(3);
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
    if (t0 > t1) return false;
  }
  return true;
}

// The tie rule shared by the BVH and brute force: the nearer hit wins, equal distances go to the
// lower triangle index. `hit.t <= best_t` holds already (the triangle test enforces it).
bool better(const TriangleHit& hit, std::uint32_t index, double best_t, std::uint32_t best_index) {
  return best_index == kNoTriangle || hit.t < best_t || index < best_index;
}

}  // namespace

std::optional<TriangleHit> intersect_triangle(const Ray& ray, const glm::dvec3& p0, const glm::dvec3& p1,
                                              const glm::dvec3& p2, double t_max) {
  const glm::dvec3& d = ray.direction;
  // Permute so that z is the largest direction component, keeping the winding.
  int kz = 0;
  if (std::abs(d.y) > std::abs(d[kz])) kz = 1;
  if (std::abs(d.z) > std::abs(d[kz])) kz = 2;
  if (d[kz] == 0.0) return std::nullopt;
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0.0) std::swap(kx, ky);
  // Shear so that the ray runs along +z through the origin.
  const double sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0 / d[kz];
  const glm::dvec3 a = p0 - ray.origin, b = p1 - ray.origin, c = p2 - ray.origin;
  const double ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
  const double bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
  const double cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
  // Edge functions: u weights p0 (edge p1 p2), v weights p1, w weights p2.
  const double u = cx * by - cy * bx;
  const double v = ax * cy - ay * cx;
  const double w = bx * ay - by * ax;
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return std::nullopt;
  const double det = u + v + w;
  if (det == 0.0) return std::nullopt;
  const double az = sz * a[kz], bz = sz * b[kz], cz = sz * c[kz];
  const double t_scaled = u * az + v * bz + w * cz;
  if (det < 0.0 && (t_scaled >= 0.0 || t_scaled < t_max * det)) return std::nullopt;
  if (det > 0.0 && (t_scaled <= 0.0 || t_scaled > t_max * det)) return std::nullopt;
  const double inv_det = 1.0 / det;
  TriangleHit hit;
  hit.t = t_scaled * inv_det;
  if (!(hit.t > 0.0) || !(hit.t <= t_max)) return std::nullopt;
  hit.barycentric = {u * inv_det, v * inv_det, w * inv_det};
  return hit;
}

SurfaceHit make_surface_hit(const TriangleMesh& mesh, std::uint32_t triangle, const TriangleHit& hit) {
  const std::uint32_t i0 = mesh.indices[3 * triangle], i1 = mesh.indices[3 * triangle + 1],
                      i2 = mesh.indices[3 * triangle + 2];
  const glm::dvec3 p0 = to_glm(mesh.positions[i0]), p1 = to_glm(mesh.positions[i1]), p2 = to_glm(mesh.positions[i2]);
  const glm::dvec3& b = hit.barycentric;
  SurfaceHit s;
  s.triangle = triangle;
  s.t = hit.t;
  s.barycentric = b;
  s.position = b.x * p0 + b.y * p1 + b.z * p2;
  s.geometric_normal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  s.normal = s.geometric_normal;
  if (!mesh.normals.empty()) {
    const glm::dvec3 n =
        b.x * to_glm(mesh.normals[i0]) + b.y * to_glm(mesh.normals[i1]) + b.z * to_glm(mesh.normals[i2]);
    const double len = glm::length(n);
    if (len > 0.0 && std::isfinite(len)) s.normal = n / len;
  }
  if (!mesh.texcoords.empty()) {
    s.texcoord = b.x * to_glm(mesh.texcoords[i0]) + b.y * to_glm(mesh.texcoords[i1]) + b.z * to_glm(mesh.texcoords[i2]);
  }
  return s;
}

std::optional<SurfaceHit> intersect_brute_force(const TriangleMesh& mesh, const Ray& ray, double t_max) {
  double best_t = t_max;
  std::uint32_t best_index = kNoTriangle;
  TriangleHit best;
  for (std::uint32_t tri = 0; tri < mesh.triangle_count(); ++tri) {
    const glm::dvec3 p0 = to_glm(mesh.positions[mesh.indices[3 * tri]]);
    const glm::dvec3 p1 = to_glm(mesh.positions[mesh.indices[3 * tri + 1]]);
    const glm::dvec3 p2 = to_glm(mesh.positions[mesh.indices[3 * tri + 2]]);
    if (auto hit = intersect_triangle(ray, p0, p1, p2, best_t); hit && better(*hit, tri, best_t, best_index)) {
      best = *hit;
      best_t = hit->t;
      best_index = tri;
    }
  }
  if (best_index == kNoTriangle) return std::nullopt;
  return make_surface_hit(mesh, best_index, best);
}

Bvh::Bvh(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  mesh_.validate();
  const std::size_t n = mesh_.triangle_count();
  std::vector<glm::dvec3> centroids(n);
  for (std::size_t tri = 0; tri < n; ++tri) {
    centroids[tri] =
        (to_glm(mesh_.positions[mesh_.indices[3 * tri]]) + to_glm(mesh_.positions[mesh_.indices[3 * tri + 1]]) +
         to_glm(mesh_.positions[mesh_.indices[3 * tri + 2]])) /
        3.0;
  }
  std::vector<std::uint32_t> tris(n);
  std::iota(tris.begin(), tris.end(), 0u);
  nodes_.reserve(2 * n);
  triangles_.reserve(n);
  build(tris, 0, n, centroids, 1);
}

std::uint32_t Bvh::build(std::vector<std::uint32_t>& tris, std::size_t begin, std::size_t end,
                         const std::vector<glm::dvec3>& centroids, int depth) {
  depth_ = std::max(depth_, depth);
  const auto node_index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();

  auto vertex = [&](std::uint32_t tri, int k) { return to_glm(mesh_.positions[mesh_.indices[3 * tri + k]]); };
  Bounds bounds, centroid_bounds;
  for (std::size_t i = begin; i < end; ++i) {
    for (int k = 0; k < 3; ++k) bounds.grow(vertex(tris[i], k));
    centroid_bounds.grow(centroids[tris[i]]);
  }
  nodes_[node_index].min = bounds.min;
  nodes_[node_index].max = bounds.max;

  const std::size_t count = end - begin;
  auto make_leaf = [&] {
    nodes_[node_index].offset = static_cast<std::uint32_t>(triangles_.size());
    nodes_[node_index].count = static_cast<std::uint32_t>(count);
    for (std::size_t i = begin; i < end; ++i)
      triangles_.push_back(Triangle{vertex(tris[i], 0), vertex(tris[i], 1), vertex(tris[i], 2), tris[i]});
    return node_index;
  };
  if (count <= kMaxLeafSize) return make_leaf();

  // Binned surface-area heuristic over every axis with some centroid extent.
  const glm::dvec3 extent = centroid_bounds.max - centroid_bounds.min;
  int best_axis = -1, best_split = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  auto bin_of = [&](std::uint32_t tri, int axis) {
    const int b = static_cast<int>(kBins * ((centroids[tri][axis] - centroid_bounds.min[axis]) / extent[axis]));
    return std::clamp(b, 0, kBins - 1);
  };
  if (depth < kMaxSahDepth) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0)) continue;
      std::array<Bounds, kBins> bin_bounds;
      std::array<std::size_t, kBins> bin_count{};
      for (std::size_t i = begin; i < end; ++i) {
        const int b = bin_of(tris[i], axis);
        ++bin_count[b];
        for (int k = 0; k < 3; ++k) bin_bounds[b].grow(vertex(tris[i], k));
      }
      // Sweep from the right to get the cost of every split plane between bins.
      std::array<double, kBins> right_cost{};
      Bounds right;
      std::size_t right_count = 0;
      for (int b = kBins - 1; b > 0; --b) {
        right.grow(bin_bounds[b]);
        right_count += bin_count[b];
        right_cost[b] = right.area() * double(right_count);
      }
      Bounds left;
      std::size_t left_count = 0;
      for (int b = 0; b < kBins - 1; ++b) {
        left.grow(bin_bounds[b]);
        left_count += bin_count[b];
        if (left_count == 0 || left_count == count) continue;
        const double cost = left.area() * double(left_count) + right_cost[b + 1];
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = b + 1;
        }
      }
    }
  }

  std::size_t mid = begin;
  int split_axis = 0;
  if (best_axis >= 0) {
    // A leaf is cheaper when splitting does not reduce the expected number of triangle tests.
    const double leaf_cost = bounds.area() * double(count);
    if (count <= kMaxSahLeafSize && best_cost >= leaf_cost) return make_leaf();
    split_axis = best_axis;
    mid = static_cast<std::size_t>(
        std::partition(tris.begin() + begin, tris.begin() + end,
                       [&](std::uint32_t tri) { return bin_of(tri, best_axis) < best_split; }) -
        tris.begin());
  }
  if (mid == begin || mid == end) {
    // No useful plane (coincident centroids, or too deep): split in halves along the widest axis.
    split_axis = 0;
    if (extent.y > extent[split_axis]) split_axis = 1;
    if (extent.z > extent[split_axis]) split_axis = 2;
    mid = begin + count / 2;
    std::nth_element(tris.begin() + begin, tris.begin() + mid, tris.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       if (centroids[a][split_axis] != centroids[b][split_axis])
                         return centroids[a][split_axis] < centroids[b][split_axis];
                       return a < b;
                     });
  }
  build(tris, begin, mid, centroids, depth + 1);
  const std::uint32_t second = build(tris, mid, end, centroids, depth + 1);
  nodes_[node_index].offset = second;
  nodes_[node_index].count = 0;
  nodes_[node_index].axis = split_axis;
  return node_index;
}

std::optional<SurfaceHit> Bvh::intersect(const Ray& ray, double t_max) const {
  const glm::dvec3 inv_dir = 1.0 / ray.direction;
  double best_t = t_max;
  std::uint32_t best_index = kNoTriangle;
  TriangleHit best;

  std::array<std::uint32_t, kStackSize> stack;
  int stack_size = 0;
  std::uint32_t node_index = 0;
  for (;;) {
    const Node& node = nodes_[node_index];
    if (hit_box(node.min, node.max, ray, inv_dir, best_t)) {
      if (node.count > 0) {
        for (std::uint32_t i = node.offset; i < node.offset + node.count; ++i) {
          const Triangle& tri = triangles_[i];
          if (auto hit = intersect_triangle(ray, tri.p0, tri.p1, tri.p2, best_t);
              hit && better(*hit, tri.index, best_t, best_index)) {
            best = *hit;
            best_t = hit->t;
            best_index = tri.index;
          }
        }
      } else {
        // Visit the child on the ray's near side first.
        if (ray.direction[node.axis] < 0.0) {
          stack[stack_size++] = node_index + 1;
          node_index = node.offset;
        } else {
          stack[stack_size++] = node.offset;
          node_index = node_index + 1;
        }
        continue;
      }
    }
    if (stack_size == 0) break;
    node_index = stack[--stack_size];
  }
  if (best_index == kNoTriangle) return std::nullopt;
  return make_surface_hit(mesh_, best_index, best);
}

}  // namespace lightfield
