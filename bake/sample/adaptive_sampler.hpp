#pragma once
// The adaptive area sampler: evaluate a region as one area sample; where the per-cell bound it
// gives is wider than the tolerance, split the region and recurse, down to single units (cells,
// or sub-cells when the domain has sub-levels). Splitting follows provenance: only the axes of the
// input groups that contribute most to the width are split, so that a 2-D texture is a quadtree
// and a higher-dimensional domain is refined only along the inputs that matter there.
//
// Work is spread over TBB tasks; the tree and every leaf depend only on the region, so the result
// is the same whatever the thread count.
#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "sample/area_evaluator.hpp"
#include "sample/coverage.hpp"
#include "sample/domain.hpp"

namespace sample {

// What a region must meet to be a leaf (per channel, against the tolerance).
//  PerCellBound: the bound every cell of the region gets, value +- (slopes over a cell + rest),
//    is narrower than the tolerance (the texture product's guarantee per texel).
//  LinearRemainder: the form's non-linear remainder, 2 * rest, is narrower than the tolerance,
//    whatever the slopes: for products that read the linear part at sample points (the SVBRDF
//    fit's samples) rather than bound whole cells, a linear stretch needs no splitting.
//  MeanBound: the bound on every cell's box-filtered mean, value +- rest, is narrower than the
//    tolerance (the texture product's guarantee on the texel's value). A single cell that misses it
//    is refined below itself best first: the piece whose bound adds most to the cell's mean bound
//    (area times width) is split, until the area-weighted sum of the pieces' widths is within the
//    tolerance or the cell's budget of area samples is spent. A discontinuity inside a cell costs
//    pieces along it only, whose share of the area halves with each level.
enum class Acceptance { PerCellBound, LinearRemainder, MeanBound };

struct SamplerSettings {
  std::array<double, kMaxChannels> tolerance{1.0 / 256, 1.0 / 256, 1.0 / 256, 1.0 / 256};
  Acceptance acceptance = Acceptance::PerCellBound;
  // Uniform sampling (point sampling's mode): nothing is evaluated above cell size and every
  // covered cell is evaluated once, whatever its bound.
  bool uniform = false;
  int threads = 0;  // 0: all cores
  // A group is split when its width, relative to the tolerance, is at least this fraction of the
  // largest group's. 1 would split only the single worst group; 0 every group.
  double split_group_fraction = 0.5;
  // Regions touching at least this many cells hand their children to other threads.
  std::int64_t parallel_grain_cells = 64;
  // MeanBound: area samples one cell's refinement below cell size may take (its own included).
  int cell_budget = 64;
};

struct LevelStats {
  std::uint64_t evaluated = 0;   // area samples taken at this depth
  std::uint64_t accepted = 0;    // of those, leaves (within tolerance or at the finest level)
  std::uint64_t unresolved = 0;  // leaves at the finest level still wider than the tolerance
  std::uint64_t skipped = 0;     // regions at this depth outside every chart (not evaluated)
  std::uint64_t deferred = 0;    // of `evaluated`, regions the evaluator declined (split first)
};

struct SamplerStats {
  std::vector<LevelStats> levels;  // index = depth (0 = the whole domain)
  std::uint64_t area_samples = 0;  // regions actually evaluated (evaluated - deferred, all levels)
  std::uint64_t shader_evaluations = 0;
  // MeanBound: cells refined below cell size, and of those the ones whose pieces still missed the
  // tolerance when the budget ran out or no piece could be split further.
  std::uint64_t cells_refined = 0;
  std::uint64_t cells_over_budget = 0;
  std::uint32_t flags = 0;
  double seconds = 0.0;
  int threads = 0;
};

// Receives the leaves. Leaves that touch the same cell are delivered from one thread, one after
// the other, in a fixed order; leaves of different cells may arrive concurrently.
class RegionSink {
 public:
  virtual ~RegionSink() = default;
  virtual void accept(const Domain& domain, const Region& region, const AreaSample& sample) = 0;
  // All the leaves of one cell that was refined below itself (Acceptance::MeanBound), at once, in
  // a fixed order; the default hands them to accept() one by one.
  virtual void accept_pieces(const Domain& domain, std::span<const Region> regions,
                             std::span<const AreaSample> samples) {
    for (std::size_t k = 0; k < regions.size(); ++k) accept(domain, regions[k], samples[k]);
  }
};

// Cells finished so far, for a progress display running on another thread.
struct Progress {
  std::atomic<std::uint64_t> cells_done{0};
  std::uint64_t cells_total = 0;
};

// coverage may be null (every cell belongs to the object). It applies to axes 0 and 1.
SamplerStats sample_adaptively(const Domain& domain, const AreaEvaluator& evaluator, const ChartMask* coverage,
                               RegionSink& sink, const SamplerSettings& settings, Progress* progress = nullptr);

// The width the acceptance test compares with the tolerance (+infinity for a NaN form).
double acceptance_width(const Domain& domain, const Region& region, const ChannelForm& form, Acceptance acceptance);

// Which axes to split a region along (bit d = axis d), given its sample: the splittable axes of the
// groups that contribute most to the width of the channels that miss their tolerance. Exposed for
// tests.
unsigned choose_split_axes(const Domain& domain, const Region& region, const AreaSample& sample, int channels,
                           const SamplerSettings& settings);

// The children of a region split along the axes in mask, in a fixed order.
int split_region(const Domain& domain, const Region& region, unsigned mask,
                 std::array<Region, 1 << kMaxAxes>& children);

}  // namespace sample
