#include "lightfield/lightfield_bake.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "lightfield/view_directions.hpp"

namespace lightfield {

namespace {

// Bounds beyond this (they would not even fit the container's float) say nothing: such points are
// shaded directly instead.
constexpr double kLargestBound = 1e30;
// Values beyond the half-float range (the container's rgba16f) cannot be stored either.
constexpr double kLargestValue = 65504.0;

// One byte per (s, t) cell for each face and side; atomic because many rays mark at once.
class VisibilityMasks {
 public:
  explicit VisibilityMasks(int n) : n_(n) {
    for (auto& m : cells_) m = std::make_unique<std::atomic<std::uint8_t>[]>(std::size_t(n) * std::size_t(n));
  }
  void mark(const ShadingPoint& p) {
    if (!(p.s >= 0.0 && p.s <= 1.0 && p.t >= 0.0 && p.t <= 1.0)) return;  // not acquirable: shaded directly
    const int i = std::min(int(p.s * n_), n_ - 1), j = std::min(int(p.t * n_), n_ - 1);
    const FaceCoord fc = face_coord(p.view);
    cells_[std::size_t(face_side_index(fc.face, p.front))][std::size_t(j) * n_ + i].store(1, std::memory_order_relaxed);
  }
  std::array<std::vector<std::uint8_t>, 6 * kSides> take() const {
    std::array<std::vector<std::uint8_t>, 6 * kSides> out;
    for (std::size_t k = 0; k < out.size(); ++k) {
      std::vector<std::uint8_t> m(std::size_t(n_) * std::size_t(n_));
      bool any = false;
      for (std::size_t c = 0; c < m.size(); ++c) any |= (m[c] = cells_[k][c].load()) != 0;
      if (any) out[k] = std::move(m);
    }
    return out;
  }

 private:
  int n_;
  std::array<std::unique_ptr<std::atomic<std::uint8_t>[]>, 6 * kSides> cells_;
};

}  // namespace

BruteForceComparison compare_fields(const LightField& h, const LightField& b) {
  if (!(h.grid == b.grid) || h.slabs.size() != b.slabs.size())
    throw std::invalid_argument("compare_fields: the light fields differ in grid or slabs");
  BruteForceComparison c;
  double sum_abs = 0, sum_sq = 0, sum_bound = 0;
  for (std::size_t k = 0; k < h.slabs.size(); ++k) {
    const SlabSamples& hs = h.slabs[k];
    const SlabSamples& bs = b.slabs[k];
    const std::size_t n = h.grid.samples();
    for (std::size_t i = 0; i < n; ++i) {
      ++c.samples;
      double e = 0;
      bool covered = false;
      for (int ch = 0; ch < 4; ++ch) {
        const double d = std::abs(double(hs.value[4 * i + ch]) - double(bs.value[4 * i + ch]));
        e = std::max(e, d);
        sum_sq += d * d;
        covered = covered || hs.value[4 * i + ch] != 0.0f || bs.value[4 * i + ch] != 0.0f;
      }
      const double rh = hs.acquisition(i), rb = bs.acquisition(i);
      if (e > rh + rb) ++c.outside_bound;
      c.max_abs_error = std::max(c.max_abs_error, e);
      if (covered) {
        ++c.covered;
        sum_abs += e;
        sum_bound += rh;
        c.max_bound = std::max(c.max_bound, rh);
      }
    }
  }
  if (c.covered) {
    c.mean_abs_error = sum_abs / double(c.covered);
    c.mean_bound = sum_bound / double(c.covered);
    c.rms_error = std::sqrt(sum_sq / (4.0 * double(c.covered)));
  }
  return c;
}

LightFieldBake bake_light_field(const ShadingScene& scene, const LightFieldBakeOptions& options) {
  LightFieldBake out;
  LightFieldBakeStats& st = out.stats;
  const Bvh bvh(scene.mesh);
  if (!options.acquire) {
    std::atomic<std::uint64_t> unshaded{0};
    const RadianceSource direct = [&](const SurfaceHit& hit, const glm::dvec3& incident) -> Radiance {
      const auto p = shading_point(scene, hit, incident);
      if (!p) {
        unshaded.fetch_add(1, std::memory_order_relaxed);
        return {};
      }
      return shade_point(scene, *p);
    };
    out.field = resample_into_slabs(bvh, direct, options.resample, &st.resample);
    st.unshaded_hits = unshaded.load();
    st.direct_fallbacks = st.resample.hits - st.unshaded_hits;
    if (options.compress) st.compression = compress_lightfield(out.field);
    return out;
  }
  const int n = options.acquisition.surface_resolution;
  if (n < 1) throw std::invalid_argument("light-field acquisition: surface resolution must be >= 1");

  // 1. Visibility: the same rays as the resampling below, which marks what they hit.
  {
    VisibilityMasks masks(n);
    const RadianceSource record = [&](const SurfaceHit& hit, const glm::dvec3& incident) -> Radiance {
      if (const auto p = shading_point(scene, hit, incident)) masks.mark(*p);
      return {};
    };
    ResampleOptions ro = options.resample;
    resample_into_slabs(bvh, record, ro, &st.visibility);
    // 2. The acquisition over what is seen.
    out.acquisition.emplace(scene, options.acquisition, masks.take());
  }
  const Acquisition& acq = *out.acquisition;
  st.acquisition_seconds = acq.seconds();
  st.area_samples = acq.area_samples();
  st.acquisition_evaluations = acq.shader_evaluations();
  st.flags = acq.flags();

  // 3. Resampling from the acquisition.
  std::atomic<std::uint64_t> fallbacks{0}, unshaded{0};
  const double max_bound = std::min(options.acquisition.max_point_bound, kLargestBound);
  const RadianceSource hierarchical = [&](const SurfaceHit& hit, const glm::dvec3& incident) -> Radiance {
    const auto p = shading_point(scene, hit, incident);
    if (!p) {
      unshaded.fetch_add(1, std::memory_order_relaxed);
      return {};
    }
    const std::optional<PointValue> v = acq.evaluate(*p);
    bool finite = v.has_value();
    if (v)
      for (int c = 0; c < 4; ++c)
        finite = finite && std::abs(v->value[std::size_t(c)]) <= kLargestValue && v->bound[std::size_t(c)] <= max_bound;
    if (!finite) {  // not acquired here, or no useful bound: shade the point itself
      fallbacks.fetch_add(1, std::memory_order_relaxed);
      return shade_point(scene, *p);
    }
    Radiance r;
    for (int c = 0; c < 4; ++c) {
      r.rgba[c] = v->value[std::size_t(c)];
      r.bound = std::max(r.bound, v->bound[std::size_t(c)]);
    }
    return r;
  };
  ResampleOptions ro = options.resample;
  out.field = resample_into_slabs(bvh, hierarchical, ro, &st.resample);
  st.direct_fallbacks = fallbacks.load();
  st.unshaded_hits = unshaded.load();
  // Compressed before the comparison below, which so also checks the raised bounds.
  if (options.compress) st.compression = compress_lightfield(out.field);

  // 5. Brute force on the same sample rays (no interpolation estimate: only the samples).
  if (options.brute_force) {
    ResampleOptions bo = options.resample;
    bo.estimate_interpolation = false;
    const LightField brute = resample_into_slabs(bvh, point_shading_source(scene), bo, &st.brute_force);
    st.brute_force_run = true;
    st.comparison = compare_fields(out.field, brute);
  }
  return out;
}

}  // namespace lightfield
