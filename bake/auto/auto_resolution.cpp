#include "auto/auto_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bake {

namespace {
using shading::Vec3;
double norm(const Vec3<double>& v) { return std::sqrt(shading::dot(v, v)); }
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::int64_t next_power_of_two(double x) {
  std::int64_t p = 1;
  while (static_cast<double>(p) < x && p < (std::int64_t{1} << 30)) p *= 2;
  return p;
}

ResolutionCap resolution_cap(const BakeObject& object, const io::Camera& camera, int tessellation) {
  ResolutionCap cap;
  if (!camera.distance || !camera.viewport) {
    cap.reason = "the scene's camera gives no distance range and viewport";
    return cap;
  }
  const surface::TriangleMesh mesh = object.surface->tessellate(tessellation);
  const Vec3<double> target(camera.target[0], camera.target[1], camera.target[2]);
  const double d0 = (*camera.distance)[0], d1 = (*camera.distance)[1];
  double closest = std::numeric_limits<double>::infinity(), longest_edge = 0;
  for (const Vec3<double>& p : mesh.positions) {
    const double r = norm(p - target);
    if (!std::isfinite(r)) continue;
    closest = std::min(closest, std::max({0.0, d0 - r, r - d1}));
  }
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const std::uint32_t i[3] = {mesh.indices[k], mesh.indices[k + 1], mesh.indices[k + 2]};
    if (i[0] >= mesh.positions.size() || i[1] >= mesh.positions.size() || i[2] >= mesh.positions.size()) continue;
    const Vec3<double>& p0 = mesh.positions[i[0]];
    const Vec3<double> e1 = mesh.positions[i[1]] - p0, e2 = mesh.positions[i[2]] - p0;
    longest_edge = std::max({longest_edge, norm(e1), norm(e2), norm(mesh.positions[i[2]] - mesh.positions[i[1]])});
    // dP/ds and dP/dt of the triangle: [e1 e2] = J [uv1 uv2].
    const auto& t0 = mesh.texcoords[i[0]];
    const double a = mesh.texcoords[i[1]][0] - t0[0], b = mesh.texcoords[i[2]][0] - t0[0];
    const double c = mesh.texcoords[i[1]][1] - t0[1], d = mesh.texcoords[i[2]][1] - t0[1];
    const double det = a * d - b * c;
    if (!(std::abs(det) > 1e-14)) continue;  // no UV area: no texels to resolve
    const Vec3<double> d_pds = (e1 * d - e2 * c) / det;
    const Vec3<double> d_pdt = (e2 * a - e1 * b) / det;
    if (std::isfinite(norm(d_pds))) cap.world_per_s = std::max(cap.world_per_s, norm(d_pds));
    if (std::isfinite(norm(d_pdt))) cap.world_per_t = std::max(cap.world_per_t, norm(d_pdt));
  }
  closest -= longest_edge;
  const double fov = camera.fov_y_deg * kPi / 180.0;
  const double h = static_cast<double>((*camera.viewport)[1]);
  char buf[300];
  if (!(closest > 0) || !(h > 0) || !(fov > 0)) {
    cap.closest_distance = std::max(0.0, closest);
    std::snprintf(buf, sizeof buf,
                  "no cap: the camera (distance %g to %g from the target) can come within %g of the object", d0, d1,
                  cap.closest_distance);
    cap.reason = buf;
    return cap;
  }
  cap.closest_distance = closest;
  cap.pixel_size = 2.0 * closest * std::tan(0.5 * fov) / h;
  cap.width = next_power_of_two(std::max(1.0, cap.world_per_s / cap.pixel_size));
  cap.height = next_power_of_two(std::max(1.0, cap.world_per_t / cap.pixel_size));
  cap.applies = true;
  std::snprintf(buf, sizeof buf,
                "closest eye distance %.4g, one pixel = %.4g world units (viewport height %lld, fov %g deg); "
                "texture speed %.4g x %.4g world units per unit of s x t: at most %lldx%lld texels are resolved",
                closest, cap.pixel_size, static_cast<long long>((*camera.viewport)[1]), camera.fov_y_deg,
                cap.world_per_s, cap.world_per_t, static_cast<long long>(cap.width),
                static_cast<long long>(cap.height));
  cap.reason = buf;
  return cap;
}

}  // namespace bake
