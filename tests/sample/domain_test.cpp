// Regions, splitting and provenance-driven axis choice in n dimensions; chart masks.
#include <gtest/gtest.h>

#include <mutex>
#include <vector>

#include "sample/adaptive_sampler.hpp"
#include "sample/coverage.hpp"
#include "sample/domain.hpp"
#include "sample/point_sampling.hpp"
#include "sample/reconstruct.hpp"

using namespace sample;

TEST(Domain, AxisRangeIsExactForPowerOfTwoAndBoundedOtherwise) {
  Domain d;
  d.axes = 2;
  d.axis[0] = Axis{64, 0.0, 1.0, 0};
  d.axis[1] = Axis{10, -1.0, 2.0, 0};
  Region r;
  r.lo = {8, 3};
  r.hi = {16, 4};
  const AxisRange s = axis_range(d, r, 0);
  EXPECT_EQ(s.centre, 12.0 / 64);
  EXPECT_EQ(s.half_width, 4.0 / 64);
  EXPECT_EQ(s.error, 0.0);
  const AxisRange t = axis_range(d, r, 1);
  EXPECT_NEAR(t.centre, -1.0 + 3.5 * 0.3, 1e-15);
  EXPECT_NEAR(t.half_width, 0.15, 1e-15);
  EXPECT_GT(t.error, 0.0);
  EXPECT_LT(t.error, 1e-13);
  EXPECT_LE(t.lo, -1.0 + 0.9);
  EXPECT_GE(t.hi, -1.0 + 1.2);
}

TEST(Domain, SplitsStayCellAlignedThenHalveCells) {
  Domain d;
  d.axes = 2;
  d.axis[0] = Axis{5, 0, 1, 0};
  d.axis[1] = Axis{1, 0, 1, 0};
  d.sub_levels = 2;  // 4 units per cell
  Region root = root_region(d);
  EXPECT_EQ(root.hi[0], 20);
  std::array<Region, 1 << kMaxAxes> c;
  ASSERT_EQ(split_region(d, root, 0b11, c), 4);
  // Axis 0 (5 cells) splits at a cell boundary: 2 + 3 cells; axis 1 (one cell) halves the cell.
  EXPECT_EQ(c[0].lo[0], 0);
  EXPECT_EQ(c[0].hi[0], 8);
  EXPECT_EQ(c[1].lo[0], 8);
  EXPECT_EQ(c[1].hi[0], 20);
  EXPECT_EQ(c[0].hi[1], 2);
  EXPECT_EQ(c[2].lo[1], 2);
  EXPECT_EQ(c[3].depth, 1);
  EXPECT_EQ(cells_touched(d, c[1]), 3);
  EXPECT_FALSE(covers_whole_cells(d, c[1]));
  // Cell placement inside a region in normalised coordinates.
  const CellPlace p = cell_place(d, c[1], {3, 0});
  EXPECT_DOUBLE_EQ(p.centre[0], (2.0 * 14 - 8 - 20) / 12);
  EXPECT_DOUBLE_EQ(p.half_size[0], 4.0 / 12);
}

namespace {
// A 3-D function of one axis only, with provenance: group 1 for the surface axes, 2 for the third.
class OneAxisEvaluator : public AreaEvaluator {
 public:
  explicit OneAxisEvaluator(int axis) : axis_(axis) {}
  int channels() const override { return 1; }
  Arithmetic arithmetic() const override { return Arithmetic::Affine; }
  void evaluate(const Domain& domain, const Region& region, AreaSample& out) const override {
    const AxisRange x = axis_range(domain, region, axis_);
    // f = x^2: exact affine form plus remainder (see QuadraticEvaluator).
    out = AreaSample{};
    ChannelForm& f = out.channel[0];
    f.centre = x.centre * x.centre + x.half_width * x.half_width / 2;
    f.slope[axis_] = 2 * x.centre * x.half_width;
    f.rest = x.half_width * x.half_width / 2 * (1 + 1e-12) + 1e-300;
    f.lower = -1e9;
    f.upper = 1e9;
    f.group_width[static_cast<std::size_t>(domain.axis[axis_].group)] = 2 * (std::abs(f.slope[axis_]) + f.rest);
    std::lock_guard lock(mutex);
    leaves.push_back(region);
  }
  mutable std::mutex mutex;
  mutable std::vector<Region> leaves;

 private:
  int axis_;
};

class NullSink : public RegionSink {
 public:
  void accept(const Domain&, const Region&, const AreaSample&) override { ++count; }
  std::atomic<int> count{0};
};

Domain three_axes() {
  Domain d;
  d.axes = 3;
  d.axis[0] = Axis{32, 0, 1, 1};
  d.axis[1] = Axis{32, 0, 1, 1};
  d.axis[2] = Axis{32, 0, 1, 2};
  return d;
}
}  // namespace

TEST(Provenance, SplitsOnlyTheGroupThatContributes) {
  const Domain d = three_axes();
  SamplerSettings s;
  s.tolerance = {0.01, 0.01, 0.01, 0.01};
  {
    // Depends on the surface only: no region is ever split along the view axis.
    OneAxisEvaluator f(0);
    NullSink sink;
    const SamplerStats st = sample_adaptively(d, f, nullptr, sink, s);
    EXPECT_GT(st.area_samples, 1u);
    for (const Region& r : f.leaves) EXPECT_EQ(r.span(2), 32);
  }
  {
    // Depends on the third axis only: the surface axes stay whole.
    OneAxisEvaluator f(2);
    NullSink sink;
    sample_adaptively(d, f, nullptr, sink, s);
    bool split_third = false;
    for (const Region& r : f.leaves) {
      EXPECT_EQ(r.span(0), 32);
      EXPECT_EQ(r.span(1), 32);
      split_third = split_third || r.span(2) < 32;
    }
    EXPECT_TRUE(split_third);
  }
}

TEST(Provenance, WithoutAttributionEverySplittableAxisSplits) {
  const Domain d = three_axes();
  AreaSample sample;
  sample.channel[0].lower = 0;
  sample.channel[0].upper = 1;
  sample.channel[0].rest = 0.5;
  SamplerSettings s;
  Region r = root_region(d);
  EXPECT_EQ(choose_split_axes(d, r, sample, 1, s), 0b111u);
  r.hi[2] = 1;  // a single unit on axis 2: not splittable
  EXPECT_EQ(choose_split_axes(d, r, sample, 1, s), 0b011u);
  // Attribution to group 2 only.
  sample.channel[0].group_width[2] = 1.0;
  r = root_region(d);
  EXPECT_EQ(choose_split_axes(d, r, sample, 1, s), 0b100u);
  // Both groups within half of each other: both split.
  sample.channel[0].group_width[1] = 0.6;
  EXPECT_EQ(choose_split_axes(d, r, sample, 1, s), 0b111u);
}

TEST(ChartMask, ConservativeAgainstDensePointTest) {
  const std::vector<UvTriangle> tris = {UvTriangle{{0.1, 0.8, 0.3}, {0.2, 0.35, 0.9}},
                                        UvTriangle{{0.6, 0.95, 0.95}, {0.6, 0.6, 0.95}},
                                        UvTriangle{{0.5, 0.5, 0.5}, {0.1, 0.2, 0.3}}};  // zero area
  const ChartMask m = ChartMask::from_triangles(tris, 40, 30);
  auto inside = [](const UvTriangle& t, double s, double u) {
    auto edge = [&](int a, int b) { return (t.s[b] - t.s[a]) * (u - t.t[a]) - (t.t[b] - t.t[a]) * (s - t.s[a]); };
    const double e0 = edge(0, 1), e1 = edge(1, 2), e2 = edge(2, 0);
    return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
  };
  int covered_by_points = 0;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i) {
      bool hit = false;
      for (int k = 0; k < 256 && !hit; ++k) {
        const auto p = stratified_point(k, Strata{16, 16}, 7);
        const double s = (i + p[0]) / 40, t = (j + p[1]) / 30;
        for (int q = 0; q < 2; ++q) hit = hit || inside(tris[q], s, t);
      }
      if (hit) {
        ++covered_by_points;
        EXPECT_TRUE(m.covered(i, j)) << i << "," << j;
      }
    }
  // Conservative, but not wildly so: at most the texels that the edges pass through are added.
  EXPECT_GE(m.covered_count(), covered_by_points);
  EXPECT_LT(m.covered_count(), covered_by_points + 150);
  // The zero-area triangle alone covers nothing.
  EXPECT_EQ(ChartMask::from_triangles({tris[2]}, 40, 30).covered_count(), 0);
  // Classification of regions.
  Domain d;
  d.axis[0] = Axis{40, 0, 1, 0};
  d.axis[1] = Axis{30, 0, 1, 0};
  Region r;
  r.lo = {0, 0};
  r.hi = {2, 2};
  EXPECT_EQ(m.classify(d, r), Overlap::Outside);
  r.lo = {0, 0};
  r.hi = {40, 30};
  EXPECT_EQ(m.classify(d, r), Overlap::Partial);
  EXPECT_EQ(ChartMask::full(40, 30).classify(d, r), Overlap::Inside);
}

TEST(Join, JoinedFormContainsBothForms) {
  // Two forms over (e0, e1); the join must contain each one's range at every point.
  ChannelForm a, b;
  a.centre = 0.3, a.slope[0] = 0.1, a.slope[1] = -0.05, a.rest = 0.01, a.lower = 0.1, a.upper = 0.5;
  b.centre = 0.6, b.slope[0] = -0.2, b.slope[1] = 0.02, b.rest = 0.03, b.lower = 0.3, b.upper = 0.9;
  const ChannelForm j = join_forms(a, b, 2);
  EXPECT_EQ(j.lower, 0.1);
  EXPECT_EQ(j.upper, 0.9);
  for (int k = 0; k < 1000; ++k) {
    const double e0 = 2 * unit_from_bits(mix_bits(static_cast<std::uint64_t>(k))) - 1;
    const double e1 = 2 * unit_from_bits(mix_bits(static_cast<std::uint64_t>(k) + 99999)) - 1;
    const double jv = j.centre + j.slope[0] * e0 + j.slope[1] * e1;
    for (const ChannelForm* f : {&a, &b}) {
      const double v = f->centre + f->slope[0] * e0 + f->slope[1] * e1;
      EXPECT_LE(jv - j.rest, v - f->rest);
      EXPECT_GE(jv + j.rest, v + f->rest);
    }
  }
}
