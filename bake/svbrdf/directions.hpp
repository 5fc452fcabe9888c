// Direction sets over the hemisphere for acquiring a texel's response.
//
// Uniform means uniform in solid angle over the upper hemisphere of the reference frame
// (z = cos(theta) uniform in [0, 1], phi uniform in [0, 2 pi)). Stratified: the (z, phi) square
// is cut into count_z x count_phi equal cells (equal solid angle each) and one jittered direction
// is drawn per cell. The jitter comes from std::mt19937_64 with a fixed seed and our own
// bits-to-double conversion, so a seed gives the same directions on every platform.
#pragma once

#include "svbrdf/ward.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace svbrdf {

// The reproducible uniform [0, 1) source used by the samplers.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }

 private:
  std::mt19937_64 engine_;
};

// The direction of the point (u, w) in [0, 1]^2 of the uniform parameterisation: z = u, phi = 2 pi w.
Vec3 hemisphere_direction(double u, double w);

// count_z * count_phi stratified uniform directions (reference frame, z up). jitter = false puts
// each direction at its cell centre.
std::vector<Vec3> stratified_hemisphere(int count_z, int count_phi, Random& random, bool jitter = true,
                                        double min_z = 0.0);

struct DirectionPair {
  Vec3 light;  // towards the light
  Vec3 view;   // towards the eye
};

// The uniform acquisition's sample pattern: every light of one stratified set with every view of
// an independent one, (lz * lphi) * (vz * vphi) pairs.
// min_z: the sets cover z = cos(theta) in [min_z, 1] (equal solid angle cells there).
std::vector<DirectionPair> uniform_direction_pairs(int light_z, int light_phi, int view_z, int view_phi,
                                                   std::uint64_t seed, double light_min_z = 0.0,
                                                   double view_min_z = 0.0);

}  // namespace svbrdf
