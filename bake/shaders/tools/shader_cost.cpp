// shader_cost: time per sample of each shader as a point sample (double), an AA area sample and an
// IA area sample, side by side in one run (medians of 5 repetitions of 4096 samples), on small
// regions (1/1024 of texture space) of the teapot or the sphere. On demand, not a test:
//   cmake --build build/release --target shader_cost && build/release/bake/shaders/shader_cost [teapot|sphere]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>

#include "shaders/evaluate.hpp"
#include "shaders/registry.hpp"
#include "surface/parametric_surface.hpp"
#include "surface/teapot.hpp"

namespace {

template <class F>
double median_ms(F&& run) {
  std::vector<double> t;
  for (int rep = 0; rep < 5; ++rep) {
    auto t0 = std::chrono::steady_clock::now();
    run();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "teapot";
  std::shared_ptr<surface::ParametricSurface> surf =
      which == "sphere" ? surface::make_sphere_surface(1.0) : surface::make_teapot(1.0 / 3.0);
  std::vector<shading::LightSpec> specs(3);
  specs[0].type = shading::LightType::Ambient;
  specs[0].intensity = 0.2;
  specs[1].type = shading::LightType::Distant;
  specs[1].direction = {-0.3, -1, -0.5};
  specs[2].type = shading::LightType::Point;
  specs[2].position = {2, 3, 4};
  specs[2].intensity = 25;
  auto ld = shading::make_lights<double>(specs);
  auto la = shading::make_lights<aa::Affine>(specs);
  auto li = shading::make_lights<aa::Interval>(specs);
  const shading::Vec3<double> eye(0.5, 1.5, 6);
  struct Region { surface::PieceId piece; double s, t; };
  const double w = 1.0 / 1024;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<Region> regions;
  for (int i = 0; i < 4096; ++i) {
    surface::PieceId p = surface::PieceId(rng() % surf->piece_count());
    const auto& c = surf->charts()[p];
    regions.push_back({p, c.s0 + (c.s1 - c.s0 - w) * u01(rng), c.t0 + (c.t1 - c.t0 - w) * u01(rng)});
  }
  std::printf("%s, 4096 samples per run, median of 5 runs, region size %g\n", which.c_str(), w);
  std::printf("%-8s %9s %9s %9s %8s %8s\n", "shader", "ps us", "aa us", "ia us", "aa/ps", "ia/ps");
  volatile double sink = 0;
  for (const auto& info : shaders::all_shaders()) {
    auto m = shaders::make_material(info.name);
    double ps = median_ms([&] {
      for (const auto& r : regions) {
        shaders::ShadeInput<double> in{r.s + w / 2, r.t + w / 2, w, w};
        sink = sink + shaders::evaluate<double>(m, *surf, r.piece, ld, eye, in).Oi;
      }
    });
    double af = median_ms([&] {
      for (const auto& r : regions) {
        aa::AffineContext ctx;
        shaders::ShadeInput<aa::Affine> in{ctx.input(r.s + w / 2, w / 2, aa::Group::Surface),
                                           ctx.input(r.t + w / 2, w / 2, aa::Group::Surface), aa::Affine(w), aa::Affine(w)};
        sink = sink + aa::lower(shaders::evaluate<aa::Affine>(m, *surf, r.piece, la, eye, in).Oi);
      }
    });
    double iv = median_ms([&] {
      for (const auto& r : regions) {
        shaders::ShadeInput<aa::Interval> in{aa::Interval(r.s, r.s + w), aa::Interval(r.t, r.t + w), aa::Interval(w),
                                             aa::Interval(w)};
        sink = sink + aa::lower(shaders::evaluate<aa::Interval>(m, *surf, r.piece, li, eye, in).Oi);
      }
    });
    const double k = 1000.0 / 4096;  // ms per 4096 -> us per sample
    std::printf("%-8s %9.3f %9.2f %9.2f %8.0f %8.0f\n", info.name.c_str(), ps * k, af * k, iv * k, af / ps, iv / ps);
  }
  return 0;
}
