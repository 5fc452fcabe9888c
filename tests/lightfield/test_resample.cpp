// Resampling an analytic radiance source into slabs: exactness for multilinear radiance, the
// interpolation estimate against the known error of a quadratic, and on a tessellated sphere with
// view-dependent shading: stored values, misses, bound propagation, coverage, the measured
// interpolation error against the estimate, convergence, determinism across thread counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <random>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "lightfield/quadrilinear.hpp"
#include "lightfield/resample.hpp"
#include "test_folder.hpp"
#include "test_meshes.hpp"

namespace lightfield {
namespace {

glm::dvec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const glm::dvec3 d(n(rng), n(rng), n(rng));
    if (glm::length(d) > 1e-6) return glm::normalize(d);
  }
}

// A source defined on the ray's own slab coordinates (through the +z slab of `slab`): the hit point
// and the incident direction give back the line, and so (s, t, u, v).
RadianceSource slab_function_source(const Slab& slab, std::function<glm::dvec4(const SlabCoord&)> f) {
  return [slab, f](const SurfaceHit& hit, const glm::dvec3& incident) {
    const auto c = ray_to_slab(slab, Ray{hit.position, incident});
    return Radiance{f(*c), 0.0};
  };
}

struct FlatSetup {
  Bvh bvh{test::make_square(2.0, 0.0)};
  Box3 bounds{{-1, -1, -0.5}, {1, 1, 0.5}};
  Slab slab = default_slabs(bounds)[default_slab_index({2, 1})];
  ResampleOptions options(const SlabGrid& grid) const {
    ResampleOptions o;
    o.grid = grid;
    o.bounds = bounds;
    o.slabs = {SlabId{2, 1}};
    o.value_format = ValueFormat::Rgba32f;
    return o;
  }
};

// Radiance multilinear in (s, t, u, v) is reproduced by the lookup up to float rounding, and the
// interpolation estimate is zero: the resampler puts every sample where the lookup expects it.
TEST(Resample, MultilinearRadianceIsExact) {
  const FlatSetup setup;
  auto f = [](const SlabCoord& c) {
    return glm::dvec4(0.2 + 0.3 * c.s * c.t - 0.1 * c.u + 0.4 * c.s * c.t * c.u * c.v, 0.5 * c.v,
                      0.1 + 0.2 * c.s * c.u + 0.1 * c.t, 1.0 - 0.3 * c.t * c.v);
  };
  ResampleStats stats;
  const LightField field =
      resample_into_slabs(setup.bvh, slab_function_source(setup.slab, f), setup.options(SlabGrid{4, 3, 6, 5}), &stats);
  ASSERT_EQ(field.slabs.size(), 1u);
  EXPECT_EQ(field.slabs[0].geometry.camera.origin, setup.slab.camera.origin);
  // Every ray of the window hits the square.
  const std::size_t nodes = 4 * 3 * 6 * 5, cells = 3 * 2 * 5 * 4;
  EXPECT_EQ(stats.rays, nodes + cells);
  EXPECT_EQ(stats.hits, nodes + cells);
  EXPECT_EQ(stats.source_evaluations, nodes + cells);
  for (std::size_t i = 0; i < nodes; ++i) {
    EXPECT_LE(field.slabs[0].acquisition(i), 1e-7f);  // float rounding of the source's doubles
    EXPECT_LE(field.slabs[0].interpolation(i), 2e-6f);
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int r = 0; r < 2000; ++r) {
    const SlabCoord c{uni(rng), uni(rng), uni(rng), uni(rng)};
    // The slab's own lookup: steep rays of the slab belong to another slab in lookup_ray.
    const glm::vec4 got = lookup_slab(field, 0, float(c.s), float(c.t), float(c.u), float(c.v));
    const glm::dvec4 want = f(c);
    for (int ch = 0; ch < 4; ++ch) ASSERT_NEAR(got[ch], want[ch], 3e-6) << ch;
  }
}

// For x^2 on a cell of width h the multilinear interpolation error is (x - x0)(x0 + h - x), largest
// (h^2 / 4) at the centre, so the estimate is exact and bounds the error everywhere.
TEST(Resample, InterpolationEstimateOfAQuadratic) {
  const FlatSetup setup;
  auto f = [](const SlabCoord& c) {
    return glm::dvec4(c.s * c.s, c.u * c.u, c.s * c.s + c.t * c.t + c.u * c.u + c.v * c.v, 1.0);
  };
  const SlabGrid grid{5, 4, 9, 7};
  const LightField field = resample_into_slabs(setup.bvh, slab_function_source(setup.slab, f), setup.options(grid));
  auto h2 = [](int n) { return 1.0 / ((n - 1.0) * (n - 1.0)); };
  const double expected = 0.25 * (h2(grid.ns) + h2(grid.nt) + h2(grid.nu) + h2(grid.nv));
  for (std::size_t i = 0; i < grid.samples(); ++i) ASSERT_NEAR(field.slabs[0].interpolation(i), expected, 2e-6);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double worst = 0.0;
  for (int r = 0; r < 4000; ++r) {
    const SlabCoord c{uni(rng), uni(rng), uni(rng), uni(rng)};
    const auto s = float(c.s), t = float(c.t), u = float(c.u), v = float(c.v);
    const glm::vec4 got = lookup_slab(field, 0, s, t, u, v);
    const double estimate = lookup_error(field, 0, s, t, u, v);
    const glm::dvec4 want = f(SlabCoord{s, t, u, v});
    for (int ch = 0; ch < 4; ++ch) {
      const double e = std::abs(double(got[ch]) - want[ch]);
      ASSERT_LE(e, estimate + 2e-6);
      worst = std::max(worst, e);
    }
  }
  // The bound is reached: the worst measured error comes close to the estimate.
  EXPECT_GT(worst, 0.8 * expected);
}

// A view-dependent analytic shader on a sphere: texture pattern, diffuse and a Phong highlight.
struct SphereShading {
  glm::dvec3 light = glm::normalize(glm::dvec3(0.4, 0.7, 0.6));  // towards the light
  double reported_bound = 0.01;
  glm::dvec4 operator()(const glm::dvec3& n, const glm::dvec2& st, const glm::dvec3& incident) const {
    const glm::dvec3 albedo(0.5 + 0.3 * std::sin(6.0 * std::numbers::pi * st.x),
                            0.5 + 0.3 * std::cos(4.0 * std::numbers::pi * st.y), 0.6);
    const double diffuse = 0.2 + 0.7 * std::max(0.0, glm::dot(n, light));
    const glm::dvec3 r = glm::reflect(incident, n);
    const double spec = 0.5 * std::pow(std::max(0.0, glm::dot(r, light)), 20.0);
    return glm::dvec4(albedo * diffuse + glm::dvec3(spec), 1.0);
  }
  RadianceSource source() const {
    return [*this](const SurfaceHit& hit, const glm::dvec3& incident) {
      return Radiance{(*this)(hit.normal, hit.texcoord, incident), reported_bound};
    };
  }
};

const TriangleMesh& sphere_mesh() {
  static const TriangleMesh mesh = test::make_sphere({0.0, 0.0, 0.0}, 1.0, 64, 32);
  return mesh;
}

TEST(Resample, SphereSamplesMissesAndBounds) {
  const Bvh bvh(sphere_mesh());
  const SphereShading shading;
  ResampleOptions options;
  options.grid = SlabGrid{5, 5, 24, 24};
  ResampleStats stats;
  const LightField field = resample_into_slabs(bvh, shading.source(), options, &stats);
  ASSERT_EQ(field.slabs.size(), 6u);
  const SlabGrid& g = field.grid;
  const std::size_t nodes = 6 * g.samples(), cells = 6 * std::size_t(4 * 4 * 23 * 23);
  EXPECT_EQ(stats.rays, nodes + cells);
  EXPECT_EQ(stats.source_evaluations, stats.hits);
  std::size_t hits = 0, misses = 0;
  for (std::size_t si = 0; si < 6; ++si) {
    const SlabSamples& slab = field.slabs[si];
    for (int j = 0; j < g.nt; ++j)
      for (int i = 0; i < g.ns; ++i)
        for (int l = 0; l < g.nv; ++l)
          for (int k = 0; k < g.nu; ++k) {
            const SlabCoord c{double(i) / (g.ns - 1), double(j) / (g.nt - 1), double(k) / (g.nu - 1),
                              double(l) / (g.nv - 1)};
            const Ray ray = slab_to_ray(slab.geometry, c);
            const std::size_t n = g.index(i, j, k, l);
            const glm::vec4 stored(slab.value[4 * n], slab.value[4 * n + 1], slab.value[4 * n + 2],
                                   slab.value[4 * n + 3]);
            const auto hit = bvh.intersect(ray);
            if (!hit) {
              ++misses;
              ASSERT_EQ(stored, glm::vec4(0.0f));
              ASSERT_EQ(slab.acquisition(n), 0.0f);
              continue;
            }
            ++hits;
            const glm::dvec4 want = shading(hit->normal, hit->texcoord, ray.direction);
            double rounding = 0.0;
            for (int ch = 0; ch < 4; ++ch) {
              ASSERT_EQ(stored[ch], quantize_value(float(want[ch]), ValueFormat::Rgba16f));
              rounding = std::max(rounding, std::abs(double(stored[ch]) - want[ch]));
            }
            // R = the source's bound plus the rounding to half floats, rounded up.
            ASSERT_GE(double(slab.acquisition(n)), shading.reported_bound + rounding);
            ASSERT_LE(double(slab.acquisition(n)), shading.reported_bound + rounding + 1e-8);
          }
  }
  EXPECT_GT(hits, nodes / 10);
  EXPECT_GT(misses, nodes / 10);
  const ErrorStats es = error_stats(field);
  EXPECT_EQ(es.covered, hits);
  EXPECT_GT(es.interpolation_max, 0.5);  // silhouettes: alpha jumps from 0 to 1
}

// Measured interpolation error of the lookup on random rays that hit the sphere, against the
// estimate the light field stores. Rays fall in three classes: frontal (all 16 samples of the lookup
// opaque and the surface seen within 60 degrees of its normal: the radiance is a smooth function of
// the ray there), grazing (all 16 opaque, flatter view: the hit point moves fast with the ray) and
// silhouette (some of the 16 samples transparent).
struct ErrorClass {
  int rays = 0;
  double sum_error = 0, sum_estimate = 0, max_error = 0;
  int covered = 0;  // error <= estimate
  double mean_error() const { return sum_error / rays; }
  double mean_estimate() const { return sum_estimate / rays; }
  double covered_fraction() const { return double(covered) / rays; }
  void add(double e, double estimate) {
    ++rays;
    sum_error += e;
    sum_estimate += estimate;
    max_error = std::max(max_error, e);
    if (e <= estimate) ++covered;
  }
};
struct Measured {
  ErrorClass frontal, grazing, silhouette;
};

// Rays from eyes 3 to 5 units from the centre towards random points near the sphere; with
// `only_slab`, only rays that this slab holds.
Measured measure(const LightField& field, const Bvh& bvh, const SphereShading& shading, int rays, std::uint64_t seed,
                 std::optional<SlabId> only_slab = std::nullopt) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Measured m;
  const SlabGrid& g = field.grid;
  for (int n = 0; n < rays;) {
    // Eye positions on a sphere of radius 3 to 5 around the model, looking at random points near it.
    const glm::dvec3 eye = (3.0 + 2.0 * uni(rng)) * random_unit(rng);
    const glm::dvec3 target = 0.9 * glm::dvec3(uni(rng) * 2 - 1, uni(rng) * 2 - 1, uni(rng) * 2 - 1);
    const Ray ray{eye, glm::normalize(target - eye)};
    if (only_slab && slab_for_direction(ray.direction) != *only_slab) continue;
    const auto hit = bvh.intersect(ray);
    if (!hit) continue;
    ++n;
    const RayLookup got = lookup_ray(field, ray);
    EXPECT_TRUE(got.covered);
    const glm::dvec4 want = shading(hit->normal, hit->texcoord, ray.direction);
    double e = 0.0;
    for (int ch = 0; ch < 4; ++ch) e = std::max(e, std::abs(double(got.value[ch]) - want[ch]));
    const AxisTap ts = axis_tap(float(got.coord.s), g.ns), tt = axis_tap(float(got.coord.t), g.nt);
    const AxisTap tu = axis_tap(float(got.coord.u), g.nu), tv = axis_tap(float(got.coord.v), g.nv);
    bool opaque = true;
    for (int d = 0; d < 16; ++d)
      opaque = opaque && slab_texel(field, got.slab, ts.i0 + (d & 1), tt.i0 + (d >> 1 & 1), tu.i0 + (d >> 2 & 1),
                                    tv.i0 + (d >> 3 & 1))
                                 .a == 1.0f;
    // The stored error includes the source's reported acquisition bound, which this analytic source
    // does not actually have: compare with the interpolation part only.
    const double estimate = double(got.error) - shading.reported_bound;
    if (!opaque)
      m.silhouette.add(e, estimate);
    else if (glm::dot(hit->normal, -ray.direction) > 0.5)
      m.frontal.add(e, estimate);
    else
      m.grazing.add(e, estimate);
  }
  return m;
}

TEST(Resample, SphereInterpolationErrorAgainstEstimate) {
  const Bvh bvh(sphere_mesh());
  const SphereShading shading;
  // One slab keeps the test fast; the camera plane needs about as many samples per unit as the
  // image plane (parallax: the sphere reaches a unit in front of and behind the image plane).
  ResampleOptions coarse_options;
  coarse_options.grid = SlabGrid{8, 8, 32, 32};
  coarse_options.value_format = ValueFormat::Rgba32f;
  coarse_options.slabs = {SlabId{2, 1}};
  ResampleOptions fine_options = coarse_options;
  fine_options.grid = SlabGrid{15, 15, 63, 63};  // half the spacing on every axis
  ResampleStats coarse_stats, fine_stats;
  const LightField coarse = resample_into_slabs(bvh, shading.source(), coarse_options, &coarse_stats);
  const LightField fine = resample_into_slabs(bvh, shading.source(), fine_options, &fine_stats);
  const Measured mc = measure(coarse, bvh, shading, 4000, 3, SlabId{2, 1});
  const Measured mf = measure(fine, bvh, shading, 4000, 3, SlabId{2, 1});
  for (const auto& [name, m, s] :
       {std::tuple{"coarse 8x8x32x32", mc, coarse_stats}, std::tuple{"fine 15x15x63x63", mf, fine_stats}}) {
    std::printf("%s: %.2f s, %llu rays\n", name, s.seconds, static_cast<unsigned long long>(s.rays));
    for (const auto& [cname, c] :
         {std::pair{"frontal", m.frontal}, std::pair{"grazing", m.grazing}, std::pair{"silhouette", m.silhouette}})
      std::printf("  %-10s %5d rays: mean error %.5f, max %.4f, mean estimate %.5f, error <= estimate for %.1f%%\n",
                  cname, c.rays, c.mean_error(), c.max_error, c.mean_estimate(), 100.0 * c.covered_fraction());
  }
  // Second-order convergence where the radiance is smooth in the ray: half the spacing, about a
  // quarter of the error.
  EXPECT_LT(mf.frontal.mean_error(), 0.35 * mc.frontal.mean_error());
  EXPECT_LT(mf.frontal.mean_estimate(), 0.35 * mc.frontal.mean_estimate());
  // At silhouettes the error does not shrink (alpha jumps from 0 to 1) but the share of rays it
  // affects does, about in half.
  EXPECT_LT(mf.silhouette.rays, 0.65 * mc.silhouette.rays);
  for (const Measured& m : {mc, mf}) {
    EXPECT_GT(m.frontal.rays, 1000);
    EXPECT_GT(m.frontal.covered_fraction(), 0.99);
    EXPECT_GT(m.grazing.covered_fraction(), 0.99);
    EXPECT_GT(m.silhouette.covered_fraction(), 0.9);
  }
}

TEST(Resample, SameResultOnOneThreadAndMany) {
  const Bvh bvh(sphere_mesh());
  const SphereShading shading;
  ResampleOptions options;
  options.grid = SlabGrid{3, 4, 12, 10};
  const LightField many = resample_into_slabs(bvh, shading.source(), options);
  LightField one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = resample_into_slabs(bvh, shading.source(), options);
  }
  ASSERT_EQ(many.slabs.size(), one.slabs.size());
  for (std::size_t i = 0; i < many.slabs.size(); ++i) {
    EXPECT_EQ(many.slabs[i].value, one.slabs[i].value);
    EXPECT_EQ(many.slabs[i].error, one.slabs[i].error);
  }
}

TEST(Resample, SavedFieldLooksUpTheSame) {
  const Bvh bvh(sphere_mesh());
  ResampleOptions options;
  options.grid = SlabGrid{3, 3, 16, 16};
  options.source = {{"shader", "analytic sphere"}};
  const LightField field = resample_into_slabs(bvh, SphereShading{}.source(), options);
  const auto dir = test_support::test_folder();
  save_lightfield(dir / "sphere.sblf", field);
  const LightField loaded = load_lightfield(dir / "sphere.sblf");
  EXPECT_EQ(loaded.source["shader"], "analytic sphere");
  for (std::size_t i = 0; i < field.slabs.size(); ++i) {
    EXPECT_EQ(field.slabs[i].value, loaded.slabs[i].value);
    EXPECT_EQ(field.slabs[i].error, loaded.slabs[i].error);
  }
}

// The depth-corrected lookup against the plain one on a scene with occlusion (two spheres) and a
// smooth view-independent radiance: at random visible points from random eyes, the plain lookup
// blends in what the camera samples see elsewhere (ghosting, the other sphere, the background
// behind the silhouette), the depth-corrected one only samples of the surface at the point. Every
// sample stores its ray's first hit as its depth.
TEST(Resample, DepthCorrectedLookupRemovesGhosting) {
  const Bvh bvh(test::make_two_spheres());
  auto radiance = [](const glm::dvec3& p) {
    return glm::dvec4(0.5 + 0.4 * std::sin(3.0 * p.x), 0.5 + 0.4 * std::sin(2.0 * p.y + 1.0),
                      0.5 + 0.4 * std::cos(2.5 * p.z), 1.0);
  };
  ResampleOptions o;
  o.grid = SlabGrid{8, 8, 48, 48};
  o.estimate_interpolation = false;
  const LightField field = resample_into_slabs(
      bvh,
      [&](const SurfaceHit& h, const glm::dvec3&) {
        return Radiance{radiance(h.position), 0.0};
      },
      o);
  // Depths of camera sample (4, 4) of slab +z: a miss is -1, a hit its first hit's depth_of.
  const SlabSamples& plus_z = field.slabs[std::size_t(field.find_slab({2, 1}))];
  std::size_t misses = 0;
  for (int l = 0; l < o.grid.nv; ++l)
    for (int k = 0; k < o.grid.nu; ++k) {
      const SlabCoord c{4.0 / 7.0, 4.0 / 7.0, double(k) / (o.grid.nu - 1), double(l) / (o.grid.nv - 1)};
      const std::size_t n = o.grid.index(4, 4, k, l);
      const auto hit = bvh.intersect(slab_to_ray(plus_z.geometry, c));
      if (!hit) {
        EXPECT_EQ(plus_z.depth[n], kMissDepth);
        ++misses;
      } else {
        EXPECT_EQ(plus_z.depth[n], depth_of(field.bounds, 2, hit->position));
      }
    }
  EXPECT_GT(misses, 0u);

  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  double corrected_sum = 0, plain_sum = 0, corrected_max = 0;
  int points = 0;
  while (points < 4000) {
    const glm::dvec3 d = random_unit(rng);
    const glm::dvec3 target =
        field.bounds.min + glm::dvec3(uni(rng), uni(rng), uni(rng)) * (field.bounds.max - field.bounds.min);
    const glm::dvec3 eye = target - 5.0 * d;
    const auto hit = bvh.intersect(Ray{eye, d});
    if (!hit) continue;
    ++points;
    const glm::dvec4 truth = radiance(hit->position);
    const RayLookup corrected = lookup_surface_point(field, eye, hit->position);
    const RayLookup plain = lookup_ray(field, Ray{eye, d});
    double ec = 0, ep = 0;
    for (int c = 0; c < 4; ++c) {
      ec = std::max(ec, std::abs(double(corrected.value[c]) - truth[c]));
      ep = std::max(ep, std::abs(double(plain.value[c]) - truth[c]));
    }
    corrected_sum += ec;
    plain_sum += ep;
    corrected_max = std::max(corrected_max, ec);
  }
  const double corrected_mean = corrected_sum / points, plain_mean = plain_sum / points;
  std::printf("%d visible points: mean max-channel error %.4f depth-corrected, %.4f plain (largest %.4f)\n", points,
              corrected_mean, plain_mean, corrected_max);
  EXPECT_LT(corrected_mean, 0.5 * plain_mean);
  EXPECT_LT(corrected_mean, 0.02);
}

TEST(Resample, RejectsBadSourcesAndOptions) {
  const Bvh bvh(sphere_mesh());
  ResampleOptions options;
  options.grid = SlabGrid{2, 2, 8, 8};
  const RadianceSource nan_source = [](const SurfaceHit&, const glm::dvec3&) {
    return Radiance{glm::dvec4(std::nan("")), 0.0};
  };
  EXPECT_THROW(resample_into_slabs(bvh, nan_source, options), std::runtime_error);
  const RadianceSource negative = [](const SurfaceHit&, const glm::dvec3&) { return Radiance{glm::dvec4(0.5), -1.0}; };
  EXPECT_THROW(resample_into_slabs(bvh, negative, options), std::runtime_error);
  const RadianceSource fine = [](const SurfaceHit&, const glm::dvec3&) { return Radiance{glm::dvec4(0.5), 0.0}; };
  options.grid = SlabGrid{1, 2, 8, 8};
  EXPECT_THROW(resample_into_slabs(bvh, fine, options), std::invalid_argument);
  options.grid = SlabGrid{2, 2, 8, 8};
  options.slabs = {SlabId{0, 1}, SlabId{0, 1}};
  EXPECT_THROW(resample_into_slabs(bvh, fine, options), std::invalid_argument);
  options.slabs = {};
  EXPECT_THROW(resample_into_slabs(bvh, RadianceSource{}, options), std::invalid_argument);
}

}  // namespace
}  // namespace lightfield
