// shader_cost: time per sample of each shader as a point sample (double), an AA area sample and an
// IA area sample, side by side in one run (medians of 5 repetitions of 4096 samples, thread CPU
// time), on small regions (1/1024 of texture space) of the teapot or the sphere, with the median
// and 90th percentile over the regions of the AA result's width (largest channel of Ci, Oi), so
// that speed and tightness are read side by side. On demand, not a test:
//   cmake --build build/release --target shader_cost
//   build/release/bake/shaders/shader_cost [teapot|sphere] [SHADER...] [--aa-only] [--reps N] [--k K]
// --aa-only skips the point and IA runs (for profiling the AA path: perf record, callgrind).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>

#include "shaders/evaluate.hpp"
#include "shaders/registry.hpp"
#include "surface/parametric_surface.hpp"
#include "surface/teapot.hpp"

namespace {

double cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

int g_reps = 5;
int g_k = 16;  // AffineContext symbol budget

template <class F>
double median_ms(F&& run) {
  std::vector<double> t;
  for (int rep = 0; rep < g_reps; ++rep) {
    const double t0 = cpu_ms();
    run();
    t.push_back(cpu_ms() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "teapot";
  std::vector<std::string> only;
  bool aa_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "teapot" || a == "sphere")
      which = a;
    else if (a == "--aa-only")
      aa_only = true;
    else if (a == "--reps" && i + 1 < argc)
      g_reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--k" && i + 1 < argc)
      g_k = std::atoi(argv[++i]);
    else
      only.push_back(a);
  }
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
  struct Region {
    surface::PieceId piece;
    double s, t;
  };
  const double w = 1.0 / 1024;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<Region> regions;
  for (int i = 0; i < 4096; ++i) {
    surface::PieceId p = surface::PieceId(rng() % surf->piece_count());
    const auto& c = surf->charts()[p];
    regions.push_back({p, c.s0 + (c.s1 - c.s0 - w) * u01(rng), c.t0 + (c.t1 - c.t0 - w) * u01(rng)});
  }
  std::printf("%s, 4096 samples per run, median of %d runs (thread CPU time), region size %g, K = %d\n", which.c_str(),
              g_reps, w, g_k);
  std::printf("%-8s %9s %9s %9s %8s %8s %10s %10s\n", "shader", "ps us", "aa us", "ia us", "aa/ps", "ia/ps", "aa w med",
              "aa w p90");
  volatile double sink = 0;
  for (const auto& info : shaders::all_shaders()) {
    if (!only.empty() && std::find(only.begin(), only.end(), info.name) == only.end()) continue;
    auto m = shaders::make_material(info.name);
    double ps = 0, iv = 0;
    if (!aa_only)
      ps = median_ms([&] {
        for (const auto& r : regions) {
          shaders::ShadeInput<double> in{r.s + w / 2, r.t + w / 2, w, w};
          sink = sink + shaders::evaluate<double>(m, *surf, r.piece, ld, eye, in).Oi;
        }
      });
    std::vector<double> widths;  // per region, the largest channel width of the AA result
    double af = median_ms([&] {
      widths.clear();
      for (const auto& r : regions) {
        aa::AffineContext ctx(g_k);
        shaders::ShadeInput<aa::Affine> in{ctx.input(r.s + w / 2, w / 2, aa::Group::Surface),
                                           ctx.input(r.t + w / 2, w / 2, aa::Group::Surface), aa::Affine(w),
                                           aa::Affine(w)};
        const auto res = shaders::evaluate<aa::Affine>(m, *surf, r.piece, la, eye, in);
        double wmax = res.Oi.range().width();
        for (int ch = 0; ch < 3; ++ch) wmax = std::max(wmax, res.Ci[ch].range().width());
        widths.push_back(wmax);
      }
    });
    if (!aa_only)
      iv = median_ms([&] {
        for (const auto& r : regions) {
          shaders::ShadeInput<aa::Interval> in{aa::Interval(r.s, r.s + w), aa::Interval(r.t, r.t + w), aa::Interval(w),
                                               aa::Interval(w)};
          sink = sink + aa::lower(shaders::evaluate<aa::Interval>(m, *surf, r.piece, li, eye, in).Oi);
        }
      });
    std::sort(widths.begin(), widths.end());
    const double width = widths[widths.size() / 2];
    const double width90 = widths[widths.size() * 9 / 10];
    const double k = 1000.0 / 4096;  // ms per 4096 -> us per sample
    std::printf("%-8s %9.3f %9.2f %9.2f %8.1f %8.1f %10.4g %10.4g\n", info.name.c_str(), ps * k, af * k, iv * k,
                aa_only ? 0.0 : af / ps, aa_only ? 0.0 : iv / ps, width, width90);
  }
  return 0;
}
