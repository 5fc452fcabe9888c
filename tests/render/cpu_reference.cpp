#include "cpu_reference.hpp"

#include "render/view_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace reftest {
namespace {

// Möller-Trumbore in double precision. Returns t and the barycentrics of p1 and p2.
std::optional<glm::dvec3> intersect(const RefTriangle& tri, const render::Ray& r) {
  const glm::dvec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
  const glm::dvec3 h = glm::cross(r.direction, e2);
  const double det = glm::dot(e1, h);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const double inv = 1.0 / det;
  const glm::dvec3 s = r.origin - tri.p[0];
  const double b1 = inv * glm::dot(s, h);
  if (b1 < 0.0 || b1 > 1.0) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double b2 = inv * glm::dot(r.direction, q);
  if (b2 < 0.0 || b1 + b2 > 1.0) return std::nullopt;
  const double t = inv * glm::dot(e2, q);
  if (t <= 0.0) return std::nullopt;
  return glm::dvec3(t, b1, b2);
}

// The barycentrics where a ray meets the plane of a triangle (extrapolated outside it): how a
// fragment shader evaluates attributes at the pixel centre.
glm::dvec2 plane_barycentrics(const RefTriangle& tri, const render::Ray& r) {
  const glm::dvec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
  const glm::dvec3 n = glm::cross(e1, e2);
  const double t = glm::dot(tri.p[0] - r.origin, n) / glm::dot(r.direction, n);
  const glm::dvec3 x = r.origin + t * r.direction - tri.p[0];
  // Solve x = b1 e1 + b2 e2 in the plane.
  const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
  const double x1 = glm::dot(x, e1), x2 = glm::dot(x, e2);
  const double det = d11 * d22 - d12 * d12;
  return {(x1 * d22 - x2 * d12) / det, (x2 * d11 - x1 * d12) / det};
}

glm::dvec2 uv_at(const RefTriangle& tri, glm::dvec2 b) {
  return (1.0 - b.x - b.y) * tri.uv[0] + b.x * tri.uv[1] + b.y * tri.uv[2];
}

int wrap_index(int i, int n, render::Wrap w) {
  switch (w) {
    case render::Wrap::ClampToEdge:
      return std::clamp(i, 0, n - 1);
    case render::Wrap::MirroredRepeat: {
      const int period = 2 * n;
      int m = ((i % period) + period) % period;
      return m < n ? m : period - 1 - m;
    }
    default:
      return ((i % n) + n) % n;
  }
}

}  // namespace

RayCaster::RayCaster(std::vector<RefTriangle> triangles) : tris_(std::move(triangles)) {
  order_.resize(tris_.size());
  std::iota(order_.begin(), order_.end(), std::size_t(0));
  nodes_.reserve(2 * tris_.size() + 1);
  if (!tris_.empty()) build(0, tris_.size());
}

std::size_t RayCaster::build(std::size_t first, std::size_t count) {
  const std::size_t index = nodes_.size();
  nodes_.push_back({});
  Node node;
  node.lo = glm::dvec3(std::numeric_limits<double>::infinity());
  node.hi = -node.lo;
  for (std::size_t i = first; i < first + count; ++i)
    for (const auto& p : tris_[order_[i]].p) node.lo = glm::min(node.lo, p), node.hi = glm::max(node.hi, p);
  if (count <= 4) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  const glm::dvec3 ext = node.hi - node.lo;
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
  auto centroid = [&](std::size_t t) { return tris_[t].p[0][axis] + tris_[t].p[1][axis] + tris_[t].p[2][axis]; };
  const std::size_t mid = first + count / 2;
  std::nth_element(order_.begin() + std::ptrdiff_t(first), order_.begin() + std::ptrdiff_t(mid),
                   order_.begin() + std::ptrdiff_t(first + count),
                   [&](std::size_t a, std::size_t b) { return centroid(a) < centroid(b); });
  node.left = build(first, mid - first);
  node.right = build(mid, first + count - mid);
  nodes_[index] = node;
  return index;
}

std::vector<Hit> RayCaster::hits(const render::Ray& r) const {
  std::vector<Hit> out;
  if (nodes_.empty()) return out;
  const glm::dvec3 inv = 1.0 / r.direction;
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    // Slab test.
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      double ta = (n.lo[a] - r.origin[a]) * inv[a], tb = (n.hi[a] - r.origin[a]) * inv[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb * (1.0 + 1e-12));
      miss = t0 > t1;
    }
    if (miss) continue;
    if (n.count > 0) {
      for (std::size_t i = n.first; i < n.first + n.count; ++i) {
        const RefTriangle& tri = tris_[order_[i]];
        const auto h = intersect(tri, r);
        if (!h) continue;
        const glm::dvec3 normal = glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
        const bool front = glm::dot(normal, r.direction) < 0.0;
        if (!front && !tri.double_sided) continue;
        out.push_back({h->x, order_[i], front});
      }
    } else {
      stack.push_back(n.left);
      stack.push_back(n.right);
    }
  }
  std::sort(out.begin(), out.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  // A ray through an edge or vertex shared by several triangles of one surface meets it once.
  std::vector<Hit> unique;
  for (const Hit& h : out)
    if (unique.empty() || h.t - unique.back().t > 1e-9 * h.t || h.front != unique.back().front) unique.push_back(h);
  return unique;
}

glm::dvec4 RefTexture::bilinear(std::size_t level, glm::dvec2 uv) const {
  const render::Image& img = levels[level];
  const double x = uv.x * img.width - 0.5, y = uv.y * img.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  const int x0 = int(fx), y0 = int(fy);
  auto texel = [&](int i, int j) {
    const int xi = wrap_index(i, img.width, wrap_s), yj = wrap_index(j, img.height, wrap_t);
    return glm::dvec4(img.at(xi, yj, 0), img.at(xi, yj, 1), img.at(xi, yj, 2), img.at(xi, yj, 3));
  };
  return (1 - ay) * ((1 - ax) * texel(x0, y0) + ax * texel(x0 + 1, y0)) +
         ay * ((1 - ax) * texel(x0, y0 + 1) + ax * texel(x0 + 1, y0 + 1));
}

glm::dvec4 RefTexture::trilinear(glm::dvec2 uv, double lod) const {
  const double max_level = double(levels.size() - 1);
  lod = std::clamp(lod, 0.0, max_level);
  const std::size_t l0 = std::size_t(std::floor(lod));
  const double f = lod - double(l0);
  if (f == 0.0 || l0 + 1 >= levels.size()) return bilinear(l0, uv);
  return (1.0 - f) * bilinear(l0, uv) + f * bilinear(l0 + 1, uv);
}

render::Image render_reference(const RayCaster& scene, const RefTexture& texture, const ReferenceOptions& o) {
  static const glm::dvec2 kOne[] = {{0.5, 0.5}};
  static const glm::dvec2 kFour[] = {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};
  const glm::dvec2* positions = o.samples == 4 ? kFour : kOne;
  const int n_samples = o.samples == 4 ? 4 : 1;
  const glm::dvec4 bg(glm::dvec3(o.background) * o.background.a, o.background.a);
  const double w0 = texture.levels[0].width, h0 = texture.levels[0].height;
  const double eps = render::kAlphaEpsilon;

  render::Image out{o.width, o.height, 4, std::vector<float>(std::size_t(o.width) * o.height * 4)};
  for (int py = 0; py < o.height; ++py)
    for (int px = 0; px < o.width; ++px) {
      const render::Ray centre = o.camera.ray(px + 0.5, py + 0.5, o.width, o.height);
      const render::Ray right = o.camera.ray(px + 1.5, py + 0.5, o.width, o.height);
      const render::Ray below = o.camera.ray(px + 0.5, py + 1.5, o.width, o.height);
      glm::dvec4 sum(0.0);
      for (int s = 0; s < n_samples; ++s) {
        const render::Ray ray = o.camera.ray(px + positions[s].x, py + positions[s].y, o.width, o.height);
        glm::dvec3 colour(0.0);
        double transmittance = 1.0;
        for (const Hit& h : scene.hits(ray)) {
          const RefTriangle& tri = scene.triangle(h.triangle);
          // Shaded at the pixel centre, derivatives from the neighbouring pixel centres.
          const glm::dvec2 uv = uv_at(tri, plane_barycentrics(tri, centre));
          const glm::dvec2 dx = uv_at(tri, plane_barycentrics(tri, right)) - uv;
          const glm::dvec2 dy = uv_at(tri, plane_barycentrics(tri, below)) - uv;
          const double rho = std::max(std::hypot(dx.x * w0, dx.y * h0), std::hypot(dy.x * w0, dy.y * h0));
          const glm::dvec4 c = texture.trilinear(uv, rho > 0.0 ? std::log2(rho) : 0.0);
          const double a = c.a;
          const double opaque_at = o.translucent ? 1.0 - eps : 0.5;
          const double hole_below = o.translucent ? eps : 0.5;
          if (a < hole_below) continue;
          if (a >= opaque_at) {
            colour += transmittance * glm::dvec3(c) / a;
            transmittance = 0.0;
            break;
          }
          colour += transmittance * glm::dvec3(c);
          transmittance *= 1.0 - a;
        }
        sum += glm::dvec4(colour, 1.0 - transmittance) + transmittance * bg;
      }
      sum /= double(n_samples);
      for (int c = 0; c < 4; ++c) out.at(px, py, c) = float(sum[c]);
    }
  return out;
}

std::vector<std::uint8_t> encode_like_viewer(const render::Image& img) {
  std::vector<std::uint8_t> out(std::size_t(img.width) * img.height * 4);
  for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i) {
    const float a = img.pixels[4 * i + 3];
    for (int c = 0; c < 3; ++c) {
      const float straight = a > 0.0f ? img.pixels[4 * i + c] / a : 0.0f;
      out[4 * i + c] = std::uint8_t(
          std::lround(std::clamp(render::linear_to_srgb(std::clamp(straight, 0.0f, 1.0f)), 0.0f, 1.0f) * 255.0f));
    }
    out[4 * i + 3] = std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f));
  }
  return out;
}

}  // namespace reftest
