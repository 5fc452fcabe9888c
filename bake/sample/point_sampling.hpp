#pragma once
// Uniform stratified point sampling on the sampler's code path: a region (one texel in uniform
// mode) is estimated from N jittered point samples, one per stratum of an nx x ny grid over axes 0
// and 1 (other axes uniformly at random). The value is the sample mean; lower and upper are the
// sample range: an estimate, never a guarantee. Jitter comes from a hash of the region, so the
// result is deterministic and does not depend on the thread count.
#include <array>
#include <cstdint>

#include "sample/area_evaluator.hpp"

namespace sample {

// A function evaluated at single points of the domain (real coordinates, one per axis).
class PointFunction {
 public:
  virtual ~PointFunction() = default;
  virtual int channels() const = 0;
  // Returns false where the point is not on the object (outside every UV triangle).
  virtual bool evaluate(const std::array<double, kMaxAxes>& x, std::array<double, kMaxChannels>& out) const = 0;
};

struct Strata {
  int nx = 1, ny = 1;
};
// The most square nx x ny grid with nx * ny == n.
Strata strata_for(int n);

// Stratum k (row-major over ny rows of nx) of a unit square, jittered by the hash seed: a point
// in [0, 1)^2.
std::array<double, 2> stratified_point(int k, Strata strata, std::uint64_t seed);

// A 64-bit mix (splitmix64 finaliser) used for deterministic jitter.
std::uint64_t mix_bits(std::uint64_t x);
double unit_from_bits(std::uint64_t bits);  // [0, 1)

class StratifiedEvaluator final : public AreaEvaluator {
 public:
  StratifiedEvaluator(const PointFunction& function, int samples_per_cell, std::uint64_t seed = 0);
  int channels() const override { return function_.channels(); }
  Arithmetic arithmetic() const override { return Arithmetic::Point; }
  void evaluate(const Domain& domain, const Region& region, AreaSample& out) const override;

 private:
  const PointFunction& function_;
  int spp_;
  Strata strata_;
  std::uint64_t seed_;
};

}  // namespace sample
