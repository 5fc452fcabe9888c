// The GLSL light-field lookup (glsl/include/lightfield_lookup.glsl, the code the display mode runs
// per fragment), run by a compute shader on lavapipe under the validation layer, equals the CPU
// lookup (bake/lightfield/quadrilinear.hpp, lookup_surface_point) within 1/255 per channel at
// random surface points seen from random eyes: a light field resampled from two spheres, one
// partly in front of the other (so that many lookups leave out samples that see the other sphere
// or miss), whose radiance is a random colour per triangle (a worst case for filtering: neighbours
// differ by up to 1). Also with the camera layers tiled (more layers than the device allows in one
// array), and block-compressed (BC1 values and BC4 depths, decoded by the texture unit against the
// CPU's decoding of the same blocks: block_compression.hpp rounds the interpolated colours and
// depths as llvmpipe does).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>

#include "lightfield/bvh.hpp"
#include "lightfield/compress_lightfield.hpp"
#include "lightfield/container.hpp"
#include "lightfield/quadrilinear.hpp"
#include "lightfield/resample.hpp"
#include "lightfield_probe.hpp"
#include "test_meshes.hpp"

namespace lightfield {
namespace {

// Random opaque colour per triangle, the same whatever the view.
RadianceSource random_colours(std::uint64_t seed) {
  return [seed](const SurfaceHit& hit, const glm::dvec3&) {
    std::mt19937_64 rng(seed * 1000003u + hit.triangle);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    return Radiance{glm::dvec4(uni(rng), uni(rng), uni(rng), 1.0), 0.0};
  };
}

LightField field_of(const Bvh& bvh, const std::vector<SlabId>& ids, ValueFormat format, std::uint64_t seed,
                    SlabGrid grid = SlabGrid{5, 4, 33, 29}) {
  ResampleOptions o;
  o.grid = grid;
  o.value_format = format;
  o.slabs = ids;
  o.estimate_interpolation = false;
  return resample_into_slabs(bvh, random_colours(seed), o);
}

struct PointSet {
  std::vector<glm::vec3> eyes, points;
};

// Eyes on a sphere around the box, each looking at the first hit of a ray through a random point
// of the box (so every slab and every part of the windows is used), in float as the GPU gets them.
PointSet random_points(const Bvh& bvh, const Box3& box, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  PointSet r;
  while (int(r.eyes.size()) < count) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
    const glm::dvec3 target = box.min + glm::dvec3(uni(rng), uni(rng), uni(rng)) * (box.max - box.min);
    const glm::dvec3 eye = target - 4.0 * d;
    if (const auto hit = bvh.intersect(Ray{eye, d})) {
      r.eyes.emplace_back(eye);
      r.points.emplace_back(hit->position);
    }
  }
  return r;
}

void expect_gpu_matches_cpu(const Bvh& bvh, const LightField& field, int count, std::uint32_t max_array_layers,
                            std::uint32_t tiles_expected) {
  const std::vector<std::byte> bytes = encode_lightfield(field);
  const LightFieldFile file = parse_lightfield(bytes, "two spheres");
  const LightField decoded = decode_lightfield(file, "two spheres");
  const PointSet set = random_points(bvh, field.bounds, count, 11);
  render::LightFieldProbeOptions o;
  o.max_array_layers = max_array_layers;
  const render::LightFieldProbeResult gpu = render::probe_lightfield_lookups(file, set.eyes, set.points, o);
  EXPECT_EQ(gpu.validation_messages, 0u);
  EXPECT_EQ(gpu.tiles_per_layer, tiles_expected);
  ASSERT_EQ(gpu.values.size(), set.eyes.size());
  double worst = 0.0, sum = 0.0;
  int covered = 0, outside = 0, partial = 0;
  for (std::size_t i = 0; i < set.eyes.size(); ++i) {
    // The CPU gets exactly the float eye and point the GPU got.
    const RayLookup cpu = lookup_surface_point(decoded, glm::dvec3(set.eyes[i]), glm::dvec3(set.points[i]));
    covered += cpu.covered && cpu.value.a > 0.0f;
    // How many lookups left samples out: the plain lookup differs.
    const RayLookup plain = lookup_ray(decoded, Ray{glm::dvec3(set.eyes[i]), glm::dvec3(set.points[i] - set.eyes[i])});
    partial += std::abs(plain.value.a - cpu.value.a) > 1e-3f;
    for (int c = 0; c < 4; ++c) {
      const double d = std::abs(double(gpu.values[i][c]) - double(cpu.value[c]));
      worst = std::max(worst, d);
      sum += d;
      if (d > 1.0 / 255.0) ++outside;
    }
  }
  EXPECT_EQ(outside, 0) << "largest difference " << worst;
  // The points are on the surface: nearly all whose slab is in the field see it.
  EXPECT_GT(covered, int(0.9 * count * double(field.slabs.size()) / 6.0));
  EXPECT_GT(partial, count / 20);  // and many lookups leave samples out: both paths are compared
  std::printf(
      "%d points (%d seen, %d leaving samples out) on %s, %u camera layers per array layer: largest |GLSL - CPU| "
      "%.3g (1/255 = %.3g), mean %.3g\n",
      count, covered, partial, gpu.device.c_str(), gpu.tiles_per_layer, worst, 1.0 / 255.0, sum / (4.0 * count));
}

TEST(GlslLookup, GlslLookupEqualsCpuLookupAtRandomSurfacePoints) {
  const Bvh bvh(test::make_two_spheres());
  const std::array<SlabId, 6> ids = all_slab_ids();  // one array: begin and end of the same object
  expect_gpu_matches_cpu(bvh, field_of(bvh, {ids.begin(), ids.end()}, ValueFormat::Rgba16f, 1), 20000, 0, 1);
}

TEST(GlslLookup, GlslLookupEqualsCpuLookupWithTiledLayersAndFloatSamples) {
  // Three slabs of 5 x 4 camera layers = 60 layers, at most 16 per array: 4 tiles per layer.
  const Bvh bvh(test::make_two_spheres());
  const std::vector<SlabId> some = {SlabId{0, -1}, SlabId{2, 1}, SlabId{1, 1}};
  expect_gpu_matches_cpu(bvh, field_of(bvh, some, ValueFormat::Rgba32f, 2), 20000, 16, 4);
}

TEST(GlslLookup, GlslLookupEqualsCpuLookupWithBlockCompressedSamples) {
  const Bvh bvh(test::make_two_spheres());
  const std::array<SlabId, 6> ids = all_slab_ids();
  LightField field = field_of(bvh, {ids.begin(), ids.end()}, ValueFormat::Rgba32f, 3, SlabGrid{5, 4, 32, 28});
  ASSERT_EQ(compress_lightfield(field).format, ValueFormat::Bc1Srgb);
  expect_gpu_matches_cpu(bvh, field, 20000, 0, 1);
  // And tiled: 120 layers, at most 32 per array.
  expect_gpu_matches_cpu(bvh, field, 5000, 32, 4);
}

TEST(GlslLookup, TheComparisonDetectsAWrongLookup) {
  // The same points against a field whose colours differ: far beyond 1/255.
  const Bvh bvh(test::make_two_spheres());
  const std::array<SlabId, 6> ids = all_slab_ids();
  const LightField a = field_of(bvh, {ids.begin(), ids.end()}, ValueFormat::Rgba16f, 1);
  const LightField b = field_of(bvh, {ids.begin(), ids.end()}, ValueFormat::Rgba16f, 99);
  const LightFieldFile fb = parse_lightfield(encode_lightfield(b), "b");
  const PointSet set = random_points(bvh, a.bounds, 2000, 11);
  const render::LightFieldProbeResult gpu = render::probe_lightfield_lookups(fb, set.eyes, set.points);
  double worst = 0.0;
  for (std::size_t i = 0; i < set.eyes.size(); ++i) {
    const RayLookup cpu = lookup_surface_point(a, glm::dvec3(set.eyes[i]), glm::dvec3(set.points[i]));
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(gpu.values[i][c]) - double(cpu.value[c])));
  }
  EXPECT_GT(worst, 0.1);
}

}  // namespace
}  // namespace lightfield
