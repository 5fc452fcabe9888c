// Light-field throughput, medians of 5 runs, side by side in one run:
//   - BVH build time and ray casting (rays per second) on spheres of growing size, against brute
//     force on the same rays;
//   - resampling an analytic view-dependent source into six slabs (rays and source evaluations per
//     second), on all cores and on one.
// Usage: lightfield_bench [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "../../lightfield/test_meshes.hpp"
#include "lightfield/bvh.hpp"
#include "lightfield/resample.hpp"

using namespace lightfield;

namespace {

template <class F>
double median_seconds(int runs, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::vector<Ray> random_rays(int count) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> uni(-1.2, 1.2);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
    rays.push_back(Ray{glm::dvec3(uni(rng), uni(rng), uni(rng)) - 5.0 * d, d});
  }
  return rays;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int runs = 5;
  std::printf("ray casting (sphere meshes, random rays aimed at the unit box; medians of %d runs)\n", runs);
  std::printf("%10s %10s %8s %14s %14s %8s\n", "triangles", "build ms", "depth", "BVH Mrays/s", "brute Mrays/s",
              "ratio");
  const std::vector<Ray> rays = random_rays(quick ? 20000 : 200000);
  for (int segments : {32, 128, 512}) {
    const TriangleMesh mesh = test::make_sphere({0, 0, 0}, 1.0, segments, segments / 2);
    std::unique_ptr<Bvh> bvh;
    const double build = median_seconds(runs, [&] { bvh = std::make_unique<Bvh>(mesh); });
    int sink = 0;
    const double cast = median_seconds(runs, [&] {
      for (const Ray& r : rays) sink += bvh->intersect(r).has_value();
    });
    // Brute force on a subset (it is slow), scaled to rays per second.
    const std::size_t brute_rays = std::max<std::size_t>(200, rays.size() * 32 / segments / 64);
    const double brute = median_seconds(runs, [&] {
      for (std::size_t i = 0; i < brute_rays; ++i) sink += intersect_brute_force(mesh, rays[i]).has_value();
    });
    const double bvh_rate = rays.size() / cast / 1e6, brute_rate = brute_rays / brute / 1e6;
    std::printf("%10zu %10.2f %8d %14.3f %14.4f %7.0fx%s\n", mesh.triangle_count(), 1e3 * build, bvh->depth(), bvh_rate,
                brute_rate, bvh_rate / brute_rate, sink == -1 ? "!" : "");
  }

  const Bvh bvh(test::make_sphere({0, 0, 0}, 1.0, 128, 64));
  std::printf("\nresampling an analytic view-dependent source into 6 slabs (sphere, %zu triangles)\n",
              bvh.mesh().triangle_count());
  const glm::dvec3 light = glm::normalize(glm::dvec3(0.4, 0.7, 0.6));
  const RadianceSource source = [light](const SurfaceHit& hit, const glm::dvec3& incident) {
    const double diffuse = 0.2 + 0.7 * std::max(0.0, glm::dot(hit.normal, light));
    const double spec = 0.5 * std::pow(std::max(0.0, glm::dot(glm::reflect(incident, hit.normal), light)), 20.0);
    return Radiance{glm::dvec4(glm::dvec3(0.6 * diffuse + spec), 1.0), 0.0};
  };
  ResampleOptions options;
  options.grid = quick ? SlabGrid{4, 4, 32, 32} : SlabGrid{8, 8, 64, 64};
  std::printf("%8s %18s %10s %12s %14s\n", "threads", "grid", "seconds", "Mrays/s", "Mevals/s");
  const int cores = tbb::info::default_concurrency();
  for (int threads : {cores, 1}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    ResampleStats stats;
    const double t = median_seconds(quick ? 1 : 3, [&] { resample_into_slabs(bvh, source, options, &stats); });
    std::printf("%8d %5dx%dx%dx%d %10.3f %12.3f %14.3f\n", threads, options.grid.ns, options.grid.nt, options.grid.nu,
                options.grid.nv, t, stats.rays / t / 1e6, stats.source_evaluations / t / 1e6);
  }
  return 0;
}
