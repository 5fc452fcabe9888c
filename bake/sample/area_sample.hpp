#pragma once
// What one evaluation of a region returns: per channel, an affine reconstruction over the region's
// input symbols and a guaranteed bound. This is independent of the number type that produced it:
// an Affine form gives centre, slopes and the rest of its radius; an Interval gives only a centre
// and a radius; point sampling gives the sample mean and the sample range (an estimate).
#include <array>
#include <cstdint>

#include "sample/domain.hpp"

namespace sample {

struct ChannelForm {
  // Over the region, the channel's value lies within
  //   centre + sum_d slope[d] * e_d  +-  rest,
  // where e_d in [-1, 1] is the normalised coordinate of axis d (see normalised_coordinate).
  double centre = 0.0;
  std::array<double, kMaxAxes> slope{};
  double rest = 0.0;  // >= 0: everything that is not linear in the axes
  // A guaranteed bound over the whole region; it may be tighter than the form's own range (an
  // affine form clipped to a known domain, an interval).
  double lower = 0.0;
  double upper = 0.0;
  // The form's width attributed to each provenance group (the aa provenance query). All zero when
  // the number type carries no provenance: the sampler then splits every axis.
  std::array<double, kMaxGroups> group_width{};
};

struct AreaSample {
  std::array<ChannelForm, kMaxChannels> channel{};
  std::uint32_t flags = 0;        // aa flags OR-ed over the channels
  std::uint32_t evaluations = 1;  // shader evaluations this sample cost (spp for point sampling)
  // The evaluator declined to evaluate (the region overlaps too many surface pieces to be worth
  // joining): the sampler splits it without looking at the channels.
  bool split_first = false;
  // Nothing of the object was found in the region (no surface piece; no point sample landed on
  // the surface): the texels get no value and are left to dilation.
  bool empty = false;
  // A better value than the form's for a piece whose bound stayed wide (AreaEvaluator::estimate_at):
  // the sink takes it, clamped into the piece's bound on the mean, as the piece's value.
  bool has_estimate = false;
  std::array<double, kMaxChannels> estimate{};
};

// A form valid wherever either a or b is (used to join the forms of several surface pieces that
// a region overlaps): the midpoint of their linear parts, with a rest that covers both.
ChannelForm join_forms(const ChannelForm& a, const ChannelForm& b, int axes);
// Joins every channel of b into a (flags OR-ed, evaluations added).
void join_into(AreaSample& a, const AreaSample& b, int channels, int axes);

}  // namespace sample
