#include "lightfield/resample.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "lightfield/quadrilinear.hpp"

namespace lightfield {

namespace {

struct Counters {
  std::atomic<std::uint64_t> rays{0}, hits{0}, evaluations{0};
};

// The source's radiance along a ray; transparent where the ray misses. `position`, when given,
// receives the first hit (unchanged on a miss).
Radiance trace(const Bvh& bvh, const RadianceSource& source, const Ray& ray, std::uint64_t& hits,
               std::uint64_t& evaluations, glm::dvec3* position = nullptr) {
  const auto hit = bvh.intersect(ray);
  if (!hit) return {};
  if (position) *position = hit->position;
  ++hits;
  ++evaluations;
  const Radiance r = source(*hit, ray.direction);
  for (int c = 0; c < 4; ++c)
    if (!std::isfinite(r.rgba[c])) throw std::runtime_error("radiance source returned a non-finite value");
  if (!std::isfinite(r.bound) || r.bound < 0.0)
    throw std::runtime_error("radiance source returned a negative or non-finite bound");
  return r;
}

// Parameter of node i of n (nodes at i / (n - 1)).
double node(int i, int n) { return double(i) / double(n - 1); }
// Parameter of the centre of cell i of n nodes.
double cell_center(int i, int n) { return (double(i) + 0.5) / double(n - 1); }

// Upper bound, as float, of a non-negative double sum computed with one rounding.
float sum_up(double a, double b) { return round_up_to_float((a + b) * (1.0 + 0x1p-52)); }

void sample_nodes(const Bvh& bvh, const RadianceSource& source, const LightField& field, SlabSamples& slab,
                  Counters& counters) {
  const SlabGrid& g = field.grid;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, g.layers() * g.nv), [&](const auto& rows) {
    std::uint64_t rays = 0, hits = 0, evaluations = 0;
    for (std::size_t row = rows.begin(); row != rows.end(); ++row) {
      const auto layer = row / g.nv;
      const int l = int(row % g.nv), i = int(layer % g.ns), j = int(layer / g.ns);
      for (int k = 0; k < g.nu; ++k) {
        const Ray ray =
            slab_to_ray(slab.geometry, SlabCoord{node(i, g.ns), node(j, g.nt), node(k, g.nu), node(l, g.nv)});
        ++rays;
        const std::uint64_t hits_before = hits;
        glm::dvec3 position{0.0};
        const Radiance r = trace(bvh, source, ray, hits, evaluations, &position);
        const std::size_t n = g.index(i, j, k, l);
        slab.depth[n] = hits > hits_before ? depth_of(field.bounds, slab.geometry.id.axis, position) : kMissDepth;
        double rounding = 0.0;
        for (int c = 0; c < 4; ++c) {
          const float q = quantize_value(static_cast<float>(r.rgba[c]), field.value_format);
          slab.value[4 * n + c] = q;
          rounding = std::max(rounding, std::abs(double(q) - r.rgba[c]));
        }
        slab.error[2 * n] = (r.bound == 0.0 && rounding == 0.0) ? 0.0f : sum_up(r.bound, rounding);
      }
    }
    counters.rays += rays;
    counters.hits += hits;
    counters.evaluations += evaluations;
  });
}

// G of every sample: the largest deviation, over the cells around it, of the lookup at the cell's
// centre from the source there.
void estimate_interpolation(const Bvh& bvh, const RadianceSource& source, const LightField& field, int slab_index,
                            SlabSamples& slab, Counters& counters) {
  const SlabGrid& g = field.grid;
  const SlabGrid cells{g.ns - 1, g.nt - 1, g.nu - 1, g.nv - 1};
  std::vector<float> deviation(cells.samples());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells.layers() * cells.nv), [&](const auto& rows) {
    std::uint64_t rays = 0, hits = 0, evaluations = 0;
    for (std::size_t row = rows.begin(); row != rows.end(); ++row) {
      const auto layer = row / cells.nv;
      const int l = int(row % cells.nv), i = int(layer % cells.ns), j = int(layer / cells.ns);
      for (int k = 0; k < cells.nu; ++k) {
        const SlabCoord c{cell_center(i, g.ns), cell_center(j, g.nt), cell_center(k, g.nu), cell_center(l, g.nv)};
        const Ray ray = slab_to_ray(slab.geometry, c);
        ++rays;
        const Radiance r = trace(bvh, source, ray, hits, evaluations);
        const glm::vec4 interpolated = lookup_slab(field, slab_index, float(c.s), float(c.t), float(c.u), float(c.v));
        double d = 0.0;
        for (int ch = 0; ch < 4; ++ch) d = std::max(d, std::abs(double(interpolated[ch]) - r.rgba[ch]));
        deviation[cells.index(i, j, k, l)] = d == 0.0 ? 0.0f : round_up_to_float(d);
      }
    }
    counters.rays += rays;
    counters.hits += hits;
    counters.evaluations += evaluations;
  });
  // Gather: sample i touches cells i - 1 and i on each axis (those that exist).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, g.layers() * g.nv), [&](const auto& rows) {
    for (std::size_t row = rows.begin(); row != rows.end(); ++row) {
      const auto layer = row / g.nv;
      const int l = int(row % g.nv), i = int(layer % g.ns), j = int(layer / g.ns);
      for (int k = 0; k < g.nu; ++k) {
        float e = 0.0f;
        for (int cj = std::max(j - 1, 0); cj <= std::min(j, cells.nt - 1); ++cj)
          for (int ci = std::max(i - 1, 0); ci <= std::min(i, cells.ns - 1); ++ci)
            for (int cl = std::max(l - 1, 0); cl <= std::min(l, cells.nv - 1); ++cl)
              for (int ck = std::max(k - 1, 0); ck <= std::min(k, cells.nu - 1); ++ck)
                e = std::max(e, deviation[cells.index(ci, cj, ck, cl)]);
        slab.error[2 * g.index(i, j, k, l) + 1] = e;
      }
    }
  });
}

}  // namespace

LightField resample_into_slabs(const Bvh& bvh, const RadianceSource& source, const ResampleOptions& options,
                               ResampleStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const SlabGrid& g = options.grid;
  if (g.ns < 2 || g.nt < 2 || g.nu < 2 || g.nv < 2)
    throw std::invalid_argument("light-field resolutions must be at least 2 on every axis");
  if (!source) throw std::invalid_argument("light-field resampling needs a radiance source");
  const Box3 box = options.bounds ? *options.bounds : bounds(bvh.mesh());
  if (!box.valid()) throw std::invalid_argument("light-field resampling: invalid bounding box");

  LightField field;
  field.bounds = padded_box(box);
  field.camera_distance =
      options.camera_distance > 0.0 ? options.camera_distance : default_camera_distance(field.bounds);
  field.grid = g;
  field.value_format = options.value_format;
  field.source = options.source;

  const std::vector<Slab> all = default_slabs(box, field.camera_distance);
  std::vector<SlabId> wanted = options.slabs;
  if (wanted.empty()) {
    const auto ids = all_slab_ids();
    wanted.assign(ids.begin(), ids.end());
  }
  Counters counters;
  for (SlabId id : wanted) {
    if (id.axis < 0 || id.axis > 2 || (id.sign != 1 && id.sign != -1))
      throw std::invalid_argument("light-field resampling: invalid slab id");
    if (field.find_slab(id) >= 0) throw std::invalid_argument("light-field slab " + slab_name(id) + " requested twice");
    SlabSamples slab;
    slab.geometry = all[default_slab_index(id)];
    slab.value.assign(4 * g.samples(), 0.0f);
    slab.error.assign(2 * g.samples(), 0.0f);
    slab.depth.assign(g.samples(), kMissDepth);
    sample_nodes(bvh, source, field, slab, counters);
    field.slabs.push_back(std::move(slab));
    if (options.estimate_interpolation) {
      const int index = static_cast<int>(field.slabs.size()) - 1;
      estimate_interpolation(bvh, source, field, index, field.slabs[index], counters);
    }
  }
  if (stats) {
    stats->rays = counters.rays;
    stats->hits = counters.hits;
    stats->source_evaluations = counters.evaluations;
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return field;
}

}  // namespace lightfield
