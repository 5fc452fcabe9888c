#include "lightfield/acquisition.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "lightfield/view_directions.hpp"
#include "sample/aa_forms.hpp"
#include "shaders/evaluate.hpp"

namespace lightfield {

namespace {

constexpr int kSurfaceGroup = static_cast<int>(aa::Group::Surface);
constexpr int kViewGroup = static_cast<int>(aa::Group::View);

// The per-piece forms of the last region a thread evaluated.
struct LastEvaluation {
  const void* evaluator = nullptr;
  sample::Region region;
  std::vector<PieceForms> pieces;
};
thread_local LastEvaluation t_last;

bool same_region(const sample::Region& a, const sample::Region& b) {
  for (int d = 0; d < kAcquisitionAxes; ++d)
    if (a.lo[std::size_t(d)] != b.lo[std::size_t(d)] || a.hi[std::size_t(d)] != b.hi[std::size_t(d)]) return false;
  return true;
}

template <class S>
class FaceEvaluator final : public FaceAreaEvaluator {
 public:
  FaceEvaluator(const ShadingScene& scene, SlabId face, bool front, const AcquisitionSettings& settings,
                std::atomic<std::uint64_t>& declined, std::atomic<std::uint64_t>& unknown)
      : scene_(scene), face_(face), settings_(settings), declined_(declined), unknown_(unknown) {
    // The reference normal that makes faceforward's choice certain over the face (header).
    const double sign = (front ? 1.0 : -1.0) * double(face.sign);
    double n[3] = {0.0, 0.0, 0.0};
    n[face.axis] = sign;
    reference_normal_ = shading::Vec3<S>(S(n[0]), S(n[1]), S(n[2]));
  }

  int channels() const override { return 4; }
  sample::Arithmetic arithmetic() const override {
    return std::is_same_v<S, aa::Affine> ? sample::Arithmetic::Affine : sample::Arithmetic::Interval;
  }

  void evaluate(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const override {
    out = sample::AreaSample{};
    out.evaluations = 0;
    const sample::AxisRange rs = sample::axis_range(domain, region, 0);
    const sample::AxisRange rt = sample::axis_range(domain, region, 1);
    thread_local std::vector<surface::PieceId> pieces;
    pieces.clear();
    scene_.surface->pieces_overlapping(surface::Rect{rs.lo, rt.lo, rs.hi, rt.hi}, pieces);
    t_last.evaluator = this;
    t_last.region = region;
    t_last.pieces.clear();
    if (pieces.empty()) {
      out.empty = true;
      return;
    }
    const bool surface_divisible = region.span(0) > 1 || region.span(1) > 1;
    if (static_cast<int>(pieces.size()) > settings_.max_pieces_per_region && surface_divisible) {
      declined_.fetch_add(1, std::memory_order_relaxed);
      unknown_over_surface(out);
      return;
    }
    bool first = true;
    const bool single = pieces.size() == 1;
    t_last.evaluator = this;
    t_last.region = region;
    t_last.pieces.clear();
    for (const surface::PieceId piece : pieces) {
      sample::AreaSample one;
      shade_piece(domain, region, piece, single, one);
      if (!single) t_last.pieces.push_back(PieceForms{piece, leaf_forms(one)});
      if (first)
        out = one;
      else
        sample::join_into(out, one, 4, kAcquisitionAxes);
      first = false;
    }
    if constexpr (std::is_same_v<S, aa::Affine>) attribute_unknown_width(out);
  }

  std::vector<PieceForms> piece_forms(const sample::Domain& domain, const sample::Region& region) const override {
    if (t_last.evaluator != this || !same_region(t_last.region, region)) {
      sample::AreaSample again;
      evaluate(domain, region, again);
    }
    return t_last.pieces;
  }

 private:
  // One piece over the part of the region its texture-space bounding box covers (the whole region
  // when `whole`): a piece is only ever looked up inside its own triangle, and its affine formulas
  // extrapolated far beyond it can degenerate (a normal that vanishes). The result is expressed in
  // the region's normalised coordinates (sample/area_sample.hpp), valid over that part.
  void shade_piece(const sample::Domain& domain, const sample::Region& region, surface::PieceId piece, bool whole,
                   sample::AreaSample& out) const {
    sample::RegionInputs<S> in(domain, region, settings_.symbols);
    std::array<sample::AxisRange, 2> full{sample::axis_range(domain, region, 0), sample::axis_range(domain, region, 1)};
    std::array<double, 2> sub_centre{}, sub_half{};
    bool clipped = false;
    if (!whole) {
      const surface::Rect b = scene_.surface->piece_bounds(piece);
      const double lo[2] = {std::max(full[0].lo, b.s0), std::max(full[1].lo, b.t0)};
      const double hi[2] = {std::min(full[0].hi, b.s1), std::min(full[1].hi, b.t1)};
      for (int d = 0; d < 2; ++d) {
        if (!(lo[d] > full[std::size_t(d)].lo || hi[d] < full[std::size_t(d)].hi)) continue;
        clipped = true;
        if constexpr (std::is_same_v<S, aa::Affine>) {
          // A fresh input symbol over the part; its exact centre and radius are read back.
          in.x[std::size_t(d)] = in.context.input(aa::Interval(lo[d], std::max(lo[d], hi[d])), aa::Group::Surface);
          in.id[std::size_t(d)] = in.x[std::size_t(d)].id(0);
          sub_centre[std::size_t(d)] = in.x[std::size_t(d)].centre();
          sub_half[std::size_t(d)] = in.x[std::size_t(d)].coef(0);
        } else {
          in.x[std::size_t(d)] = aa::Interval(lo[d], std::max(lo[d], hi[d]));
        }
      }
    }
    const shading::Vec3<S> view = face_direction<S>(face_, in.x[2], in.x[3]);
    const std::vector<shading::Light<S>> lights = shading::make_lights<S>(scene_.lights);
    shaders::ShadeInput<S> si{in.x[0], in.x[1], S(scene_.ds), S(scene_.dt)};
    si.view = &view;
    const shaders::Material& m = *scene_.material;
    const surface::Geometry<S> geo = scene_.surface->geometry(piece, si.s, si.t, m.derivatives());
    shading::ShadingGlobals<S> g =
        shaders::make_globals(m, geo, std::span<const shading::Light<S>>(lights), scene_.eye, si);
    g.Ng = reference_normal_;
    const shading::Shaded<S> r = m.shade(g);
    sample::fill_sample(std::array<S, 4>{r.Ci.r, r.Ci.g, r.Ci.b, r.Oi}, 4, in.id, kAcquisitionAxes, out);
    out.evaluations = 1;
    if constexpr (std::is_same_v<S, aa::Affine>) {
      if (clipped)
        for (int d = 0; d < 2; ++d)
          if (sub_half[std::size_t(d)] != 0.0 || sub_centre[std::size_t(d)] != 0.0)
            to_region_coordinates(out, d, full[std::size_t(d)], sub_centre[std::size_t(d)], sub_half[std::size_t(d)]);
    }
  }

  // The forms were computed with x_d = c' + h' e' over a part of the region, where the region has
  // x_d = c + h e (+- error). With e' = (c - c') / h' + (h / h') e: slope_e = B h / h', centre +=
  // B (c - c') / h'; the rounding of these steps and the region's own input error go into rest.
  static void to_region_coordinates(sample::AreaSample& out, int d, const sample::AxisRange& region, double sub_centre,
                                    double sub_half) {
    constexpr double u = std::numeric_limits<double>::epsilon();
    for (sample::ChannelForm& f : out.channel) {
      const double B = f.slope[std::size_t(d)];
      if (!std::isfinite(f.rest) || !std::isfinite(f.centre)) continue;
      double centre = f.centre, slope = 0.0, extra = 0.0;
      if (sub_half > 0.0) {
        const double k = region.half_width / sub_half, m = (region.centre - sub_centre) / sub_half;
        slope = B * k;
        centre = f.centre + B * m;
        extra =
            4.0 * u * (std::abs(f.centre) + std::abs(B * m) + std::abs(slope)) + std::abs(B) * region.error / sub_half;
      } else {  // the part is a line: the form does not vary along this axis there
        extra = std::abs(B);
      }
      f.centre = centre;
      f.slope[std::size_t(d)] = slope;
      f.rest = std::nextafter(f.rest + extra + std::numeric_limits<double>::denorm_min(),
                              std::numeric_limits<double>::infinity());
    }
  }

  // Nothing known, and the width charged to the surface inputs: the sampler splits (s, t) only.
  static void unknown_over_surface(sample::AreaSample& out) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (sample::ChannelForm& f : out.channel) {
      f = sample::ChannelForm{};
      f.lower = -kInf;
      f.upper = kInf;
      f.rest = kInf;
      f.group_width[std::size_t(kSurfaceGroup)] = kInf;
    }
  }

  // A channel whose width has no provenance (an unbounded result: a division by a range holding
  // zero, say) gives the sampler nothing to follow, and it would split every axis. Charge it to the
  // inputs the material reads: the surface, and the view only when the shader declares that it
  // reads the view (shaders::kView).
  void attribute_unknown_width(sample::AreaSample& out) const {
    bool counted = false;
    for (sample::ChannelForm& f : out.channel) {
      double known = 0.0;
      for (double w : f.group_width) known += w;
      const double width = std::isfinite(f.rest) ? 2.0 * f.rest : std::numeric_limits<double>::infinity();
      // A channel whose range is one number (Oi = 1, say) is exact: its rest is only the rounding
      // guard, not width to attribute.
      if (known > 0.0 || !(width > 0.0) || f.lower == f.upper) continue;
      f.group_width[std::size_t(kSurfaceGroup)] = width;
      if (scene_.material->inputs() & shaders::kView) f.group_width[std::size_t(kViewGroup)] = width;
      if (!counted) unknown_.fetch_add(1, std::memory_order_relaxed);
      counted = true;
    }
  }

  const ShadingScene& scene_;
  SlabId face_;
  AcquisitionSettings settings_;
  std::atomic<std::uint64_t>& declined_;
  std::atomic<std::uint64_t>& unknown_;
  shading::Vec3<S> reference_normal_;
};

// Collects the non-empty leaves, with their per-piece forms, from the sampler's threads.
class LeafSink final : public sample::RegionSink {
 public:
  explicit LeafSink(const FaceAreaEvaluator& evaluator) : evaluator_(evaluator) {}
  void accept(const sample::Domain& domain, const sample::Region& region, const sample::AreaSample& s) override {
    if (s.empty) return;
    LeafRecord leaf = LeafRecord::from(region, s, evaluator_.piece_forms(domain, region));
    std::lock_guard<std::mutex> lock(mutex_);
    leaves_.push_back(std::move(leaf));
  }
  std::vector<LeafRecord> take() { return std::move(leaves_); }

 private:
  const FaceAreaEvaluator& evaluator_;
  std::mutex mutex_;
  std::vector<LeafRecord> leaves_;
};

int split_level(std::int64_t whole, std::int64_t span) {
  int k = 0;
  while (span * (std::int64_t{1} << k) < whole) ++k;
  return k;
}

}  // namespace

sample::Domain acquisition_domain(const AcquisitionSettings& s) {
  if (s.surface_resolution < 1 || s.surface_resolution > 16384)
    throw std::invalid_argument("light-field acquisition: surface resolution must be 1..16384");
  if (s.view_resolution < 1 || s.view_resolution > 4096)
    throw std::invalid_argument("light-field acquisition: view resolution must be 1..4096");
  sample::Domain d;
  d.axes = kAcquisitionAxes;
  d.axis[0] = sample::Axis{s.surface_resolution, 0.0, 1.0, kSurfaceGroup};
  d.axis[1] = sample::Axis{s.surface_resolution, 0.0, 1.0, kSurfaceGroup};
  d.axis[2] = sample::Axis{s.view_resolution, -1.0, 1.0, kViewGroup};
  d.axis[3] = sample::Axis{s.view_resolution, -1.0, 1.0, kViewGroup};
  d.sub_levels = 0;
  return d;
}

std::unique_ptr<FaceAreaEvaluator> make_face_evaluator(const ShadingScene& scene, SlabId face, bool front,
                                                       const AcquisitionSettings& settings,
                                                       std::atomic<std::uint64_t>& declined,
                                                       std::atomic<std::uint64_t>& unknown) {
  switch (settings.arithmetic) {
    case sample::Arithmetic::Affine:
      return std::make_unique<FaceEvaluator<aa::Affine>>(scene, face, front, settings, declined, unknown);
    case sample::Arithmetic::Interval:
      return std::make_unique<FaceEvaluator<aa::Interval>>(scene, face, front, settings, declined, unknown);
    case sample::Arithmetic::Point:
      break;
  }
  throw std::invalid_argument("light-field acquisition: arithmetic must be aa or ia");
}

Acquisition::Acquisition(const ShadingScene& scene, const AcquisitionSettings& settings,
                         const std::array<std::vector<std::uint8_t>, 6 * kSides>& masks)
    : settings_(settings) {
  const auto start = std::chrono::steady_clock::now();
  const sample::Domain domain = acquisition_domain(settings);
  const std::int64_t n = settings.surface_resolution;
  for (const SlabId face : all_slab_ids()) {
    for (const bool front : {true, false}) {
      const std::vector<std::uint8_t>& m = masks[std::size_t(face_side_index(face, front))];
      if (m.empty()) continue;
      if (m.size() != std::size_t(n * n))
        throw std::invalid_argument("light-field acquisition: mask of the wrong size");
      const sample::ChartMask mask = sample::ChartMask::from_texels(n, n, m);
      if (mask.covered_count() == 0) continue;
      FaceAcquisitionStats st;
      st.face = face;
      st.front = front;
      st.visible_cells = std::uint64_t(mask.covered_count());
      std::atomic<std::uint64_t> declined{0}, unknown{0};
      const auto evaluator = make_face_evaluator(scene, face, front, settings, declined, unknown);
      sample::SamplerSettings ss;
      ss.tolerance = settings.tolerance;
      ss.threads = settings.threads;
      LeafSink sink(*evaluator);
      st.sampler = sample::sample_adaptively(domain, *evaluator, &mask, sink, ss);
      st.declined = declined.load();
      st.unknown_provenance = unknown.load();
      st.area_samples = st.sampler.area_samples - st.declined;
      for (const auto& l : st.sampler.levels) st.unresolved += l.unresolved;
      std::vector<LeafRecord> leaves = sink.take();
      st.leaves = leaves.size();
      for (const LeafRecord& record : leaves) {
        const Leaf& l = record.leaf;
        for (int d = 0; d < kAcquisitionAxes; ++d)
          st.max_split_level[std::size_t(d)] =
              std::max(st.max_split_level[std::size_t(d)],
                       split_level(domain.units(d), l.hi[std::size_t(d)] - l.lo[std::size_t(d)]));
        if (l.hi[2] - l.lo[2] < domain.units(2) || l.hi[3] - l.lo[3] < domain.units(3)) ++st.view_refined_leaves;
      }
      stores_[std::size_t(face_side_index(face, front))] = LeafStore(domain, std::move(leaves));
      stats_.push_back(st);
    }
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::optional<PointValue> Acquisition::evaluate(const ShadingPoint& p) const {
  const FaceCoord fc = face_coord(p.view);
  const LeafStore& store = stores_[std::size_t(face_side_index(fc.face, p.front))];
  if (store.leaves().empty()) return std::nullopt;
  return store.evaluate({p.s, p.t, fc.a, fc.b}, p.piece);
}

std::uint64_t Acquisition::area_samples() const {
  std::uint64_t n = 0;
  for (const auto& s : stats_) n += s.area_samples;
  return n;
}

std::uint64_t Acquisition::shader_evaluations() const {
  std::uint64_t n = 0;
  for (const auto& s : stats_) n += s.sampler.shader_evaluations;
  return n;
}

std::uint32_t Acquisition::flags() const {
  std::uint32_t f = 0;
  for (const auto& s : stats_) f |= s.sampler.flags;
  return f;
}

}  // namespace lightfield
