#pragma once
// The hierarchical acquisition of a light field: the radiance function of a ShadingScene sampled
// adaptively with affine arithmetic over (s, t) x view direction, with the n-dimensional sampler
// of bake/sample.
//
// Domain. One acquisition per view face (view_directions.hpp) and side of the surface: four axes
//   0: s in [0, 1], `surface_resolution` cells, group Surface
//   1: t in [0, 1], `surface_resolution` cells, group Surface
//   2: a in [-1, 1], `view_resolution` cells, group View
//   3: b in [-1, 1], `view_resolution` cells, group View
// A region's inputs are affine input symbols of their groups (sample/aa_forms.hpp); the view
// direction is face_direction<S>(face, a, b), computed in S, and reaches the shader as
// ShadeInput::view. The sampler splits a region along the inputs whose group contributes most to
// the bound's width (provenance), so where the shading does not depend on the view, the view axes
// are never split: such a region has one form for every direction of the face.
//
// Sides. A ray sees a triangle from its front (dot(view, Ng) >= 0) or from its back; the shaders'
// faceforward picks N or -N accordingly. Over a region of directions that straddles the
// triangle's plane that choice is uncertain and its join would charge the view inputs with a
// width that no ray ever sees (a ray that sees the front never sees the back of the same point).
// So each side is acquired separately, and the evaluator hands the shader the reference normal
// side * sigma e_k (the face axis, turned to the side) instead of the triangle's Ng: for every
// direction v of face (k, sigma), dot(v, sigma e_k) >= 1/sqrt(3) > 0, so faceforward's choice is
// certain over the whole face, and for every (point, direction) pair that a ray of that side
// produces it is the same choice the true Ng gives (the shaders use Ng only in faceforward). The
// acquired function therefore equals the radiance function f (shading_scene.hpp) wherever it is
// looked up, and the brute-force comparison evaluates f with the true Ng.
//
// Coverage. Only (s, t) cells that some slab ray actually sees from a face and side are acquired
// (a visibility mask per face and side, from a ray-casting pass over the same rays); the rest are
// skipped by the sampler without evaluation.
//
// Regions overlapping many triangles. The sampler's split-first path splits every axis; here such
// a region (more than `max_pieces_per_region` triangles, (s, t) still divisible) reports an
// unknown value whose width is attributed to the surface inputs only, so the sampler splits (s, t)
// and leaves the view axes alone. These regions cost no shader evaluation and are counted as
// `declined`, not as area samples.
//
// Width without provenance. An unbounded affine result (a division by a range that holds zero,
// for instance a mesh piece's normal extrapolated across a region until it can vanish) carries no
// attribution, and the sampler would split every axis. The evaluator charges such width to the
// surface inputs, and to the view inputs as well when the material declares that it reads the view
// (shaders::kView); `unknown_provenance` counts these samples. A leaf that stays unbounded at the
// finest level is not used: the resampler shades its points directly (`direct_fallbacks`).
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lightfield/leaf_store.hpp"
#include "lightfield/shading_scene.hpp"
#include "lightfield/slab_geometry.hpp"
#include "sample/adaptive_sampler.hpp"
#include "sample/area_evaluator.hpp"
#include "sample/coverage.hpp"

namespace lightfield {

struct AcquisitionSettings {
  int surface_resolution = 128;                                             // cells along s and along t
  int view_resolution = 8;                                                  // cells along a and along b on each face
  std::array<double, 4> tolerance{1.0 / 64, 1.0 / 64, 1.0 / 64, 1.0 / 64};  // per-cell bound width
  sample::Arithmetic arithmetic = sample::Arithmetic::Affine;               // Affine or Interval
  int symbols = 16;                                                         // affine symbol budget K
  int max_pieces_per_region = 4;
  int threads = 0;  // 0: all cores
  // A point whose acquired bound exceeds this (on some channel) is shaded directly instead: where
  // affine arithmetic stays too wide even at the finest level, its value is no use.
  double max_point_bound = 0.125;
};

inline constexpr int kSides = 2;  // 0 = front, 1 = back
inline int side_index(bool front) { return front ? 0 : 1; }

// Statistics of one face-and-side acquisition.
struct FaceAcquisitionStats {
  SlabId face;
  bool front = true;
  std::uint64_t visible_cells = 0;                      // (s, t) cells some ray sees here (the sampler's mask)
  sample::SamplerStats sampler;                         // per-level counts, time, flags
  std::uint64_t declined = 0;                           // regions over too many triangles (no evaluation)
  std::uint64_t unknown_provenance = 0;                 // area samples with a channel of unattributed width (see above)
  std::uint64_t area_samples = 0;                       // regions actually shaded
  std::uint64_t leaves = 0;                             // non-empty leaves kept
  std::uint64_t view_refined_leaves = 0;                // leaves narrower than the whole face on a view axis
  std::array<int, kAcquisitionAxes> max_split_level{};  // deepest halving per axis (log2 of whole / leaf)
  std::uint64_t unresolved = 0;                         // leaves at the finest level still wider than the tolerance
};

// The domain of one face-and-side acquisition.
sample::Domain acquisition_domain(const AcquisitionSettings& settings);

// The area evaluator of one face and side.
class FaceAreaEvaluator : public sample::AreaEvaluator {
 public:
  // The forms of each piece a region overlaps, where it overlaps several (empty for one piece),
  // from this thread's last evaluate() of the region (the sampler hands a leaf to its sink right
  // after evaluating it), or evaluated again.
  virtual std::vector<PieceForms> piece_forms(const sample::Domain& domain, const sample::Region& region) const = 0;
};

// Exposed for tests. `declined` counts regions over too many triangles, `unknown` area samples
// with unattributed width; both must outlive the evaluator.
std::unique_ptr<FaceAreaEvaluator> make_face_evaluator(const ShadingScene& scene, SlabId face, bool front,
                                                       const AcquisitionSettings& settings,
                                                       std::atomic<std::uint64_t>& declined,
                                                       std::atomic<std::uint64_t>& unknown);

// Which (s, t) cells to acquire, per face and side: index face_side_index(face, front).
inline int face_side_index(SlabId face, bool front) { return default_slab_index(face) * kSides + side_index(front); }

class Acquisition {
 public:
  // Runs the sampler for every face and side whose mask covers some cell (masks: 12 row-major
  // byte arrays of surface_resolution^2, nonzero = acquire; an empty vector acquires nothing).
  Acquisition(const ShadingScene& scene, const AcquisitionSettings& settings,
              const std::array<std::vector<std::uint8_t>, 6 * kSides>& masks);

  // The acquired value at a point of the radiance function, or empty where nothing was acquired.
  std::optional<PointValue> evaluate(const ShadingPoint& point) const;

  const std::vector<FaceAcquisitionStats>& stats() const { return stats_; }  // faces acquired, in order
  const AcquisitionSettings& settings() const { return settings_; }
  double seconds() const { return seconds_; }
  std::uint64_t area_samples() const;
  std::uint64_t shader_evaluations() const;
  std::uint32_t flags() const;

  // The store of one face and side (empty store where nothing was acquired).
  const LeafStore& store(SlabId face, bool front) const { return stores_[std::size_t(face_side_index(face, front))]; }

 private:
  AcquisitionSettings settings_;
  std::array<LeafStore, 6 * kSides> stores_;
  std::vector<FaceAcquisitionStats> stats_;
  double seconds_ = 0;
};

}  // namespace lightfield
