#pragma once
// The sampler's view of a shaded object: something that evaluates a whole region at once.
#include "sample/area_sample.hpp"
#include "sample/domain.hpp"

namespace sample {

enum class Arithmetic { Affine, Interval, Point };

const char* arithmetic_name(Arithmetic a);  // "aa", "ia", "ps"

class AreaEvaluator {
 public:
  virtual ~AreaEvaluator() = default;
  virtual int channels() const = 0;
  virtual Arithmetic arithmetic() const = 0;
  // Fills `out` for the region. Called concurrently from many threads: must not mutate shared state.
  // Must be deterministic (the same region gives the same sample whatever the thread), so that the
  // bake does not depend on the thread count.
  virtual void evaluate(const Domain& domain, const Region& region, AreaSample& out) const = 0;
  // The function at the region's centre (one point evaluation), for the value of a piece whose
  // bound stayed wide when a texel's budget ran out: the centre of a wide form says little about
  // the mean, a point inside the piece much more. False where there is no such point (off the
  // surface) or the evaluator cannot give one.
  virtual bool estimate_at(const Domain& domain, const Region& region, std::array<double, kMaxChannels>& value) const {
    (void)domain, (void)region, (void)value;
    return false;
  }
  // Whether the bounds are guaranteed (AA, IA) or estimates (point sampling).
  bool guaranteed() const { return arithmetic() != Arithmetic::Point; }
};

}  // namespace sample
