// The GLSL light-field lookup (glsl/include/lightfield_lookup.glsl, the code the
// display mode runs per fragment), run by a compute shader on lavapipe under the validation
// layer, equals the CPU lookup (bake/lightfield/quadrilinear.hpp, lookup_ray) within 1/255 per
// channel on random rays: a light field of random samples (a worst case for filtering: neighbours
// differ by up to 1), rays from random points outside the box through random points inside it.
// Also with the camera layers tiled (more layers than the device allows in one array).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>

#include "lightfield/container.hpp"
#include "lightfield/quadrilinear.hpp"
#include "lightfield_probe.hpp"

namespace lightfield {
namespace {

// Random premultiplied samples; the image windows' border samples are transparent, as in a real
// light field (rays along the border miss the padded box), so that a ray that float and double
// classify differently at the very edge of the window sees zero either way.
LightField random_field(const std::vector<SlabId>& ids, SlabGrid grid, ValueFormat format, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  LightField f;
  f.bounds = Box3{{-1.0, -0.5, -0.75}, {1.0, 0.7, 0.8}};
  f.camera_distance = 3.0;
  f.grid = grid;
  f.value_format = format;
  const std::vector<Slab> all = default_slabs(f.bounds, f.camera_distance);
  for (const SlabId id : ids) {
    SlabSamples s;
    s.geometry = all[std::size_t(default_slab_index(id))];
    s.value.assign(4 * grid.samples(), 0.0f);
    s.error.assign(2 * grid.samples(), 0.0f);
    for (int j = 0; j < grid.nt; ++j)
      for (int i = 0; i < grid.ns; ++i)
        for (int l = 1; l + 1 < grid.nv; ++l)
          for (int k = 1; k + 1 < grid.nu; ++k) {
            const std::size_t n = grid.index(i, j, k, l);
            const float a = uni(rng);
            for (int c = 0; c < 3; ++c) s.value[4 * n + std::size_t(c)] = quantize_value(a * uni(rng), format);
            s.value[4 * n + 3] = quantize_value(a, format);
          }
    f.slabs.push_back(std::move(s));
  }
  return f;
}

struct RaySet {
  std::vector<glm::vec3> origins, directions;
};

// Rays from points on a sphere around the box through points inside it (so they hit every slab
// and every part of the windows), stored in float as the GPU gets them.
RaySet random_rays(const Box3& box, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  RaySet r;
  for (int i = 0; i < count; ++i) {
    glm::dvec3 d(n(rng), n(rng), n(rng));
    d = glm::normalize(d);
    const glm::dvec3 target = box.min + glm::dvec3(uni(rng), uni(rng), uni(rng)) * (box.max - box.min);
    const glm::dvec3 origin = target - 4.0 * d;
    r.origins.emplace_back(origin);
    r.directions.emplace_back(target - origin);
  }
  return r;
}

void expect_gpu_matches_cpu(const LightField& field, int rays, std::uint32_t max_array_layers,
                            std::uint32_t tiles_expected) {
  const std::vector<std::byte> bytes = encode_lightfield(field);
  const LightFieldFile file = parse_lightfield(bytes, "random light field");
  const LightField decoded = decode_lightfield(file, "random light field");
  const RaySet set = random_rays(field.bounds, rays, 11);
  render::LightFieldProbeOptions o;
  o.max_array_layers = max_array_layers;
  const render::LightFieldProbeResult gpu = render::probe_lightfield_lookups(file, set.origins, set.directions, o);
  EXPECT_EQ(gpu.validation_messages, 0u);
  EXPECT_EQ(gpu.tiles_per_layer, tiles_expected);
  ASSERT_EQ(gpu.values.size(), set.origins.size());
  double worst = 0.0, sum = 0.0;
  int covered = 0, outside = 0;
  for (std::size_t i = 0; i < set.origins.size(); ++i) {
    // The CPU gets exactly the float ray the GPU got.
    const RayLookup cpu = lookup_ray(decoded, Ray{glm::dvec3(set.origins[i]), glm::dvec3(set.directions[i])});
    covered += cpu.covered && cpu.value.a > 0.0f;
    for (int c = 0; c < 4; ++c) {
      const double d = std::abs(double(gpu.values[i][c]) - double(cpu.value[c]));
      worst = std::max(worst, d);
      sum += d;
      if (d > 1.0 / 255.0) ++outside;
    }
  }
  EXPECT_EQ(outside, 0) << "largest difference " << worst;
  EXPECT_GT(covered, rays / 4);  // most rays see non-zero samples: the comparison has teeth
  std::printf(
      "%d rays (%d on non-zero samples) on %s, %u camera layers per array layer: largest |GLSL - CPU| %.3g "
      "(1/255 = %.3g), mean %.3g\n",
      rays, covered, gpu.device.c_str(), gpu.tiles_per_layer, worst, 1.0 / 255.0, sum / (4.0 * rays));
}

TEST(GlslLookup, GlslLookupEqualsCpuLookupOnRandomRays) {
  const std::array<SlabId, 6> ids = all_slab_ids();  // one array: begin and end of the same object
  const std::vector<SlabId> all(ids.begin(), ids.end());
  expect_gpu_matches_cpu(random_field(all, SlabGrid{5, 4, 9, 7}, ValueFormat::Rgba16f, 1), 20000, 0, 1);
}

TEST(GlslLookup, GlslLookupEqualsCpuLookupWithTiledLayersAndFloatSamples) {
  // Three slabs of 5 x 4 camera layers = 60 layers, at most 16 per array: 4 tiles per layer.
  const std::vector<SlabId> some = {SlabId{0, -1}, SlabId{2, 1}, SlabId{1, 1}};
  expect_gpu_matches_cpu(random_field(some, SlabGrid{5, 4, 9, 7}, ValueFormat::Rgba32f, 2), 20000, 16, 4);
}

TEST(GlslLookup, TheComparisonDetectsAWrongLookup) {
  // The same rays against a field whose samples differ: far beyond 1/255.
  const std::array<SlabId, 6> ids = all_slab_ids();  // one array: begin and end of the same object
  const std::vector<SlabId> all(ids.begin(), ids.end());
  const LightField a = random_field(all, SlabGrid{5, 4, 9, 7}, ValueFormat::Rgba16f, 1);
  const LightField b = random_field(all, SlabGrid{5, 4, 9, 7}, ValueFormat::Rgba16f, 99);
  const LightFieldFile fb = parse_lightfield(encode_lightfield(b), "b");
  const RaySet set = random_rays(a.bounds, 2000, 11);
  const render::LightFieldProbeResult gpu = render::probe_lightfield_lookups(fb, set.origins, set.directions);
  double worst = 0.0;
  for (std::size_t i = 0; i < set.origins.size(); ++i) {
    const RayLookup cpu = lookup_ray(a, Ray{glm::dvec3(set.origins[i]), glm::dvec3(set.directions[i])});
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double(gpu.values[i][c]) - double(cpu.value[c])));
  }
  EXPECT_GT(worst, 0.1);
}

}  // namespace
}  // namespace lightfield
