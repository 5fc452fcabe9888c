#include "svbrdf/directions.hpp"

#include <cmath>
#include <stdexcept>

namespace svbrdf {

Vec3 hemisphere_direction(double u, double w) {
  double z = u;
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  double phi = 2.0 * kPi * w;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

std::vector<Vec3> stratified_hemisphere(int count_z, int count_phi, Random& random, bool jitter, double min_z) {
  if (count_z < 1 || count_phi < 1) throw std::invalid_argument("stratified_hemisphere: counts must be at least 1");
  std::vector<Vec3> out;
  out.reserve(static_cast<size_t>(count_z) * static_cast<size_t>(count_phi));
  for (int i = 0; i < count_z; ++i)
    for (int j = 0; j < count_phi; ++j) {
      double ju = jitter ? random.uniform() : 0.5, jw = jitter ? random.uniform() : 0.5;
      out.push_back(hemisphere_direction(min_z + (1.0 - min_z) * (i + ju) / count_z, (j + jw) / count_phi));
    }
  return out;
}

std::vector<DirectionPair> uniform_direction_pairs(int light_z, int light_phi, int view_z, int view_phi,
                                                   std::uint64_t seed, double light_min_z, double view_min_z) {
  Random random(seed);
  std::vector<Vec3> lights = stratified_hemisphere(light_z, light_phi, random, true, light_min_z);
  std::vector<Vec3> views = stratified_hemisphere(view_z, view_phi, random, true, view_min_z);
  std::vector<DirectionPair> out;
  out.reserve(lights.size() * views.size());
  for (const Vec3& l : lights)
    for (const Vec3& v : views) out.push_back({l, v});
  return out;
}

}  // namespace svbrdf
