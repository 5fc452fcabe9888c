#pragma once
// The glue between a scene object and the sampler: an area evaluator that shades the object's
// surface over a region of texture space with Affine or Interval inputs, and a point function for
// stratified point sampling. Channels are (Ci.r, Ci.g, Ci.b, Oi), Ci premultiplied.
//
// Inputs of one region: s = centre + half-width * e_s and t likewise, input symbols of group
// Surface (their rounding, if any, added as an error term so the symbols stay exact images of the
// region's unit coordinates); ds, dt = the texel size (the footprint is that of the output texel
// at every level, so the function sampled is the same at every level and coarse bounds hold for
// the fine texels). A region overlapping several surface pieces evaluates each and joins them;
// one overlapping more than max_pieces_per_region is split first, unless it is a single unit.
#include <memory>

#include "sample/area_evaluator.hpp"
#include "sample/point_sampling.hpp"
#include "scene/bake_object.hpp"

namespace bake {

struct EvaluatorSettings {
  std::int64_t width = 256, height = 256;  // the texture (for the footprint)
  int symbols = 16;                        // the affine symbol budget K
  int max_pieces_per_region = 4;
  int spp = 16;  // point sampling
};

std::unique_ptr<sample::AreaEvaluator> make_area_evaluator(const BakeObject& object, sample::Arithmetic arith,
                                                           const EvaluatorSettings& settings);

// The object's shader at a point (s, t) of texture space, in double precision; false off the surface.
class ShaderPointFunction final : public sample::PointFunction {
 public:
  ShaderPointFunction(const BakeObject& object, double ds, double dt);
  int channels() const override { return 4; }
  bool evaluate(const std::array<double, sample::kMaxAxes>& x,
                std::array<double, sample::kMaxChannels>& out) const override;

 private:
  const BakeObject& object_;
  double ds_, dt_;
};

}  // namespace bake
