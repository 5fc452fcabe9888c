#include "sample/adaptive_sampler.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "sample/reconstruct.hpp"

namespace sample {

namespace {

bool splittable(const Domain& domain, const Region& region, int d, bool uniform) {
  return uniform ? region.span(d) > domain.units_per_cell() : region.span(d) > 1;
}

struct AtomicLevel {
  std::atomic<std::uint64_t> evaluated{0}, accepted{0}, unresolved{0}, skipped{0}, deferred{0};
};

class Traversal {
 public:
  Traversal(const Domain& domain, const AreaEvaluator& evaluator, const ChartMask* coverage, RegionSink& sink,
            const SamplerSettings& settings, Progress* progress)
      : domain_(domain),
        evaluator_(evaluator),
        coverage_(coverage),
        sink_(sink),
        settings_(settings),
        progress_(progress),
        channels_(evaluator.channels()) {}

  void visit(const Region& region) {
    if (coverage_ && coverage_->classify(domain_, region) == Overlap::Outside) {
      level(region).skipped.fetch_add(1, std::memory_order_relaxed);
      finished(region);
      return;
    }
    const bool uniform = settings_.uniform;
    unsigned mask = 0;
    if (uniform && !covers_one_cell_at_most(region)) {
      for (int d = 0; d < domain_.axes; ++d)
        if (splittable(domain_, region, d, true)) mask |= 1u << d;
    } else {
      AreaSample sample;
      evaluate(region, sample);
      bool within = false;
      if (sample.split_first) {
        for (int d = 0; d < domain_.axes; ++d)
          if (splittable(domain_, region, d, uniform)) mask |= 1u << d;
      } else {
        within = uniform || within_tolerance(region, sample);
        if (!within) mask = choose_split_axes(domain_, region, sample, channels_, settings_);
      }
      if (sample.split_first && mask == 0) know_nothing(sample);  // a broken evaluator contract
      if (!within && mask != 0 && settings_.acceptance == Acceptance::MeanBound && is_one_cell(region)) {
        refine_cell(region, std::move(sample));
        finished(region);
        return;
      }
      if (within || mask == 0) {
        level(region).accepted.fetch_add(1, std::memory_order_relaxed);
        if (!within) level(region).unresolved.fetch_add(1, std::memory_order_relaxed);
        sink_.accept(domain_, region, sample);
        finished(region);
        return;
      }
    }
    std::array<Region, 1 << kMaxAxes> children;
    const int n = split_region(domain_, region, mask, children);
    // Children that split a cell share it with their siblings: keep them on this thread, in order.
    bool cell_aligned = true;
    for (int d = 0; d < domain_.axes; ++d)
      if ((mask >> d & 1u) && region.span(d) <= domain_.units_per_cell()) cell_aligned = false;
    if (cell_aligned && cells_touched(domain_, region) >= settings_.parallel_grain_cells) {
      tbb::parallel_for(0, n, [&](int i) { visit(children[static_cast<std::size_t>(i)]); });
    } else {
      for (int i = 0; i < n; ++i) visit(children[static_cast<std::size_t>(i)]);
    }
    // A whole-cell region split below cell size reports its cells once its pieces are done.
    if (!cell_aligned && covers_whole_cells(domain_, region)) add_progress(region);
  }

  SamplerStats stats() const {
    SamplerStats s;
    int deepest = -1;
    for (int k = 0; k < kMaxDepth; ++k)
      if (levels_[k].evaluated || levels_[k].skipped) deepest = k;
    s.levels.resize(static_cast<std::size_t>(deepest + 1));
    for (int k = 0; k <= deepest; ++k) {
      auto& l = s.levels[static_cast<std::size_t>(k)];
      l.evaluated = levels_[k].evaluated;
      l.accepted = levels_[k].accepted;
      l.unresolved = levels_[k].unresolved;
      l.skipped = levels_[k].skipped;
      l.deferred = levels_[k].deferred;
      s.area_samples += l.evaluated - l.deferred;
    }
    s.shader_evaluations = evaluations_;
    s.cells_refined = cells_refined_;
    s.cells_over_budget = cells_over_budget_;
    s.flags = flags_;
    return s;
  }

 private:
  AtomicLevel& level(const Region& r) { return levels_[std::min(r.depth, kMaxDepth - 1)]; }

  // One area sample, counted in the statistics.
  void evaluate(const Region& region, AreaSample& sample) {
    evaluator_.evaluate(domain_, region, sample);
    level(region).evaluated.fetch_add(1, std::memory_order_relaxed);
    if (sample.split_first) level(region).deferred.fetch_add(1, std::memory_order_relaxed);
    evaluations_.fetch_add(sample.evaluations, std::memory_order_relaxed);
    flags_.fetch_or(sample.flags, std::memory_order_relaxed);
  }

  // A sample the evaluator declined and that cannot be split: nothing is known of the region.
  static void know_nothing(AreaSample& sample) {
    for (auto& f : sample.channel) {
      f.lower = -std::numeric_limits<double>::infinity();
      f.upper = std::numeric_limits<double>::infinity();
      f.rest = std::numeric_limits<double>::infinity();
    }
  }

  bool is_one_cell(const Region& r) const {
    for (int d = 0; d < domain_.axes; ++d)
      if (r.span(d) != domain_.units_per_cell()) return false;
    return true;
  }

  // A cell's share (of its own area) that a piece of it lies on, on the charts.
  double chart_weight(const Region& piece, const std::array<std::int64_t, 2>& cell) const {
    const std::int64_t upc = domain_.units_per_cell();
    double w = 1.0;
    for (int d = 0; d < domain_.axes; ++d) w *= static_cast<double>(piece.span(d)) / static_cast<double>(upc);
    if (coverage_ && coverage_->on_chart_edge(cell[0], cell[1]))
      w *= coverage_->piece_moments(domain_, piece, cell[0], cell[1]).area;
    return w;
  }

  // Best-first refinement of one cell against the bound on its mean (Acceptance::MeanBound).
  // Deterministic: pieces are kept in a vector, ties go to the earlier one, and the leaves are
  // delivered in the order of their position.
  void refine_cell(const Region& cell, AreaSample sample) {
    struct Piece {
      Region region;
      AreaSample sample;
      double weight = 0.0;                       // share of the cell's area on the charts
      std::array<double, kMaxChannels> width{};  // mean-bound width per channel
      bool splittable = false;
    };
    const std::array<std::int64_t, 2> index{cell.lo[0] / domain_.units_per_cell(),
                                            cell.lo[1] / domain_.units_per_cell()};
    auto make_piece = [&](const Region& r, AreaSample&& s) {
      Piece p{r, std::move(s)};
      p.weight = p.sample.empty ? 0.0 : chart_weight(r, index);
      for (int c = 0; c < channels_; ++c)
        p.width[static_cast<std::size_t>(c)] =
            p.sample.split_first ? std::numeric_limits<double>::infinity()
                                 : mean_bound_width(domain_, r, p.sample.channel[static_cast<std::size_t>(c)]);
      p.splittable = !is_finest(domain_, r);
      return p;
    };
    std::vector<Piece> pieces;
    pieces.push_back(make_piece(cell, std::move(sample)));
    cells_refined_.fetch_add(1, std::memory_order_relaxed);
    int used = 1;
    // The stored bounds are rounded outward to float afterwards: aim a little inside the tolerance.
    constexpr double kAim = 1.0 - 1.0 / 1024;
    bool met = false;
    for (;;) {
      std::array<double, kMaxChannels> sum{};
      double area = 0.0;
      for (const Piece& p : pieces) {
        if (!(p.weight > 0.0)) continue;
        area += p.weight;
        for (int c = 0; c < channels_; ++c)
          sum[static_cast<std::size_t>(c)] += p.weight * p.width[static_cast<std::size_t>(c)];
      }
      met = true;
      for (int c = 0; c < channels_; ++c)
        met = met && sum[static_cast<std::size_t>(c)] <= kAim * settings_.tolerance[static_cast<std::size_t>(c)] * area;
      if (met) break;
      // The piece adding most to the cell's bound, relative to each channel's tolerance.
      int worst = -1;
      double worst_score = 0.0;
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        const Piece& p = pieces[k];
        if (!p.splittable || !(p.weight > 0.0 || p.sample.split_first)) continue;
        double score = 0.0;
        for (int c = 0; c < channels_; ++c)
          score = std::max(score, p.weight * p.width[static_cast<std::size_t>(c)] /
                                      settings_.tolerance[static_cast<std::size_t>(c)]);
        if (p.sample.split_first) score = std::numeric_limits<double>::infinity();
        if (worst < 0 || score > worst_score) worst = static_cast<int>(k), worst_score = score;
      }
      if (worst < 0 || !(worst_score > 0.0)) break;
      unsigned mask = 0;
      for (int d = 0; d < domain_.axes; ++d)
        if (pieces[static_cast<std::size_t>(worst)].region.span(d) > 1) mask |= 1u << d;
      std::array<Region, 1 << kMaxAxes> children;
      const int n = split_region(domain_, pieces[static_cast<std::size_t>(worst)].region, mask, children);
      if (used + n > settings_.cell_budget) break;
      pieces.erase(pieces.begin() + worst);
      for (int i = 0; i < n; ++i) {
        const Region& r = children[static_cast<std::size_t>(i)];
        AreaSample s;
        if (coverage_ && coverage_->on_chart_edge(index[0], index[1]) && !(chart_weight(r, index) > 0.0)) {
          s.empty = true;  // off the charts: nothing to evaluate
          pieces.push_back(make_piece(r, std::move(s)));
          continue;
        }
        evaluate(r, s);
        ++used;
        pieces.push_back(make_piece(r, std::move(s)));
      }
    }
    if (!met) {
      cells_over_budget_.fetch_add(1, std::memory_order_relaxed);
      // The pieces still wider than the tolerance get a point estimate for their value.
      for (Piece& p : pieces) {
        if (!(p.weight > 0.0) || p.sample.split_first) continue;
        bool wide = false;
        for (int c = 0; c < channels_; ++c)
          wide = wide || !(p.width[static_cast<std::size_t>(c)] <= settings_.tolerance[static_cast<std::size_t>(c)]);
        if (wide && evaluator_.estimate_at(domain_, p.region, p.sample.estimate)) {
          p.sample.has_estimate = true;
          evaluations_.fetch_add(1, std::memory_order_relaxed);
        }
      }
    }
    std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
      return a.region.lo[1] != b.region.lo[1] ? a.region.lo[1] < b.region.lo[1] : a.region.lo[0] < b.region.lo[0];
    });
    std::vector<Region> regions;
    std::vector<AreaSample> samples;
    regions.reserve(pieces.size());
    samples.reserve(pieces.size());
    for (Piece& p : pieces) {
      if (p.sample.split_first) know_nothing(p.sample);  // declined and never split
      level(p.region).accepted.fetch_add(1, std::memory_order_relaxed);
      if (!met) level(p.region).unresolved.fetch_add(1, std::memory_order_relaxed);
      regions.push_back(p.region);
      samples.push_back(std::move(p.sample));
    }
    sink_.accept_pieces(domain_, regions, samples);
  }

  bool covers_one_cell_at_most(const Region& r) const {
    for (int d = 0; d < domain_.axes; ++d)
      if (r.span(d) > domain_.units_per_cell()) return false;
    return true;
  }

  bool within_tolerance(const Region& region, const AreaSample& sample) const {
    for (int c = 0; c < channels_; ++c)
      if (!(acceptance_width(domain_, region, sample.channel[static_cast<std::size_t>(c)], settings_.acceptance) <=
            settings_.tolerance[static_cast<std::size_t>(c)]))
        return false;
    return true;
  }

  // Progress counts whole cells; pieces of a cell are counted by the whole-cell region above them.
  void finished(const Region& region) {
    if (covers_whole_cells(domain_, region)) add_progress(region);
  }
  void add_progress(const Region& region) {
    if (progress_)
      progress_->cells_done.fetch_add(static_cast<std::uint64_t>(cells_touched(domain_, region)),
                                      std::memory_order_relaxed);
  }

  const Domain& domain_;
  const AreaEvaluator& evaluator_;
  const ChartMask* coverage_;
  RegionSink& sink_;
  const SamplerSettings& settings_;
  Progress* progress_;
  int channels_;
  std::array<AtomicLevel, kMaxDepth> levels_{};
  std::atomic<std::uint64_t> evaluations_{0};
  std::atomic<std::uint64_t> cells_refined_{0}, cells_over_budget_{0};
  std::atomic<std::uint32_t> flags_{0};
};

}  // namespace

double acceptance_width(const Domain& domain, const Region& region, const ChannelForm& form, Acceptance acceptance) {
  if (acceptance == Acceptance::PerCellBound) return cell_bound_width(domain, region, form);
  if (acceptance == Acceptance::MeanBound) return mean_bound_width(domain, region, form);
  const double w = 2.0 * form.rest;  // exact doubling
  return std::isnan(w) ? std::numeric_limits<double>::infinity() : w;
}

unsigned choose_split_axes(const Domain& domain, const Region& region, const AreaSample& sample, int channels,
                           const SamplerSettings& settings) {
  unsigned splittable_axes = 0;
  std::array<bool, kMaxGroups> group_has_axis{};
  for (int d = 0; d < domain.axes; ++d)
    if (splittable(domain, region, d, settings.uniform)) {
      splittable_axes |= 1u << d;
      group_has_axis[static_cast<std::size_t>(domain.axis[d].group)] = true;
    }
  if (splittable_axes == 0) return 0;
  // Each group's width relative to the tolerance, worst over the channels that miss it.
  std::array<double, kMaxGroups> score{};
  for (int c = 0; c < channels; ++c) {
    const ChannelForm& f = sample.channel[static_cast<std::size_t>(c)];
    const double tol = settings.tolerance[static_cast<std::size_t>(c)];
    if (acceptance_width(domain, region, f, settings.acceptance) <= tol) continue;
    for (int g = 0; g < kMaxGroups; ++g)
      score[static_cast<std::size_t>(g)] =
          std::max(score[static_cast<std::size_t>(g)], f.group_width[static_cast<std::size_t>(g)] / tol);
  }
  double best = 0.0, best_anywhere = 0.0;
  for (int g = 0; g < kMaxGroups; ++g) {
    best_anywhere = std::max(best_anywhere, score[static_cast<std::size_t>(g)]);
    if (group_has_axis[static_cast<std::size_t>(g)]) best = std::max(best, score[static_cast<std::size_t>(g)]);
  }
  if (!(best_anywhere > 0.0)) return splittable_axes;  // no provenance (intervals, points): split everything
  if (!(best > 0.0)) return 0;                         // the width comes from inputs that can no longer be split
  unsigned mask = 0;
  for (int d = 0; d < domain.axes; ++d) {
    const auto g = static_cast<std::size_t>(domain.axis[d].group);
    if ((splittable_axes >> d & 1u) && score[g] >= settings.split_group_fraction * best) mask |= 1u << d;
  }
  return mask;
}

int split_region(const Domain& domain, const Region& region, unsigned mask,
                 std::array<Region, 1 << kMaxAxes>& children) {
  const std::int64_t upc = domain.units_per_cell();
  std::array<std::int64_t, kMaxAxes> mid{};
  std::array<int, kMaxAxes> axes{};
  int k = 0;
  for (int d = 0; d < domain.axes; ++d) {
    if (!(mask >> d & 1u)) continue;
    const std::int64_t span = region.span(d);
    // Above cell size split at a cell boundary (regions stay cell-aligned), below it in halves
    // (spans there are powers of two).
    mid[static_cast<std::size_t>(d)] = span > upc ? region.lo[d] + (span / upc / 2) * upc : region.lo[d] + span / 2;
    axes[static_cast<std::size_t>(k++)] = d;
  }
  const int n = 1 << k;
  for (int i = 0; i < n; ++i) {
    Region c = region;
    c.depth = region.depth + 1;
    for (int j = 0; j < k; ++j) {
      const int d = axes[static_cast<std::size_t>(j)];
      if (i >> j & 1)
        c.lo[d] = mid[static_cast<std::size_t>(d)];
      else
        c.hi[d] = mid[static_cast<std::size_t>(d)];
    }
    children[static_cast<std::size_t>(i)] = c;
  }
  return n;
}

SamplerStats sample_adaptively(const Domain& domain, const AreaEvaluator& evaluator, const ChartMask* coverage,
                               RegionSink& sink, const SamplerSettings& settings, Progress* progress) {
  const int threads = settings.threads > 0 ? settings.threads : tbb::this_task_arena::max_concurrency();
  if (progress) progress->cells_total = static_cast<std::uint64_t>(domain.cell_count());
  Traversal traversal(domain, evaluator, coverage, sink, settings, progress);
  const auto start = std::chrono::steady_clock::now();
  // Allow more threads than cores when asked (TBB caps workers at the core count otherwise).
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(std::max(threads, tbb::this_task_arena::max_concurrency())));
  tbb::task_arena arena(threads);
  arena.execute([&] { traversal.visit(root_region(domain)); });
  SamplerStats stats = traversal.stats();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.threads = threads;
  return stats;
}

}  // namespace sample
