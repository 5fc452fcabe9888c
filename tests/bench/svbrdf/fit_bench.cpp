// Fit cost and accuracy against the number of uniform samples per texel, on random Ward/GMD
// texels (the model's own data, optionally with noise). Prints one table row per sample count:
// median fit time per texel, median and worst parameter deviation (relative for albedos and
// roughness, radians for the normal and the tangent angle), median validation error (relative RMS
// against a dense independent sample set).
//
//   svbrdf_fit_bench [texels=24] [noise=0.02]
#include "svbrdf/directions.hpp"
#include "svbrdf/fit.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

using namespace svbrdf;

namespace {

BrdfParams random_truth(Random& r) {
  BrdfParams p;
  for (int c = 0; c < 3; ++c) {
    p.specular[c] = 0.1 + 0.3 * r.uniform();
    p.diffuse[c] = 0.05 + 0.5 * r.uniform();
  }
  double a = 0.04 + 0.2 * r.uniform();
  p.alpha_t = a;
  p.alpha_b = std::min(a * (1.6 + 2.0 * r.uniform()), 0.6);
  if (r.uniform() < 0.5) std::swap(p.alpha_t, p.alpha_b);
  p.tangent_angle = (r.uniform() - 0.5) * kPi / 2 * 0.95;
  double tilt = 0.45 * r.uniform(), az = 2 * kPi * r.uniform();
  p.normal = Vec3(std::sin(tilt) * std::cos(az), std::sin(tilt) * std::sin(az), std::cos(tilt));
  return canonical(p);
}

std::vector<BrdfSample> synthesize(const BrdfParams& p, int lz, int vz, std::uint64_t seed, double noise) {
  std::vector<DirectionPair> pairs = uniform_direction_pairs(lz, 2 * lz, vz, 2 * vz, seed);
  std::mt19937_64 engine(seed + 7);
  std::normal_distribution<double> gauss;
  std::vector<BrdfSample> out;
  for (const DirectionPair& d : pairs) {
    Rgb y = radiance(p, d.light, d.view);
    for (int c = 0; c < 3; ++c) y[c] *= 1 + noise * gauss(engine);
    out.push_back({d.light, d.view, y, 1.0});
  }
  return out;
}

double deviation(const BrdfParams& t, const BrdfParams& f) {
  double w = 0;
  for (int c = 0; c < 3; ++c) {
    w = std::max(w, std::abs(f.diffuse[c] / t.diffuse[c] - 1));
    w = std::max(w, std::abs(f.specular[c] / t.specular[c] - 1));
  }
  w = std::max({w, std::abs(f.alpha_t / t.alpha_t - 1), std::abs(f.alpha_b / t.alpha_b - 1)});
  w = std::max(w, std::atan2(f.normal.cross(t.normal).norm(), f.normal.dot(t.normal)));
  w = std::max(w, std::abs(f.tangent_angle - t.tangent_angle));
  return w;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int texels = argc > 1 ? std::atoi(argv[1]) : 24;
  double noise = argc > 2 ? std::atof(argv[2]) : 0.02;
  std::printf("random Ward/GMD texels: %d, multiplicative noise %.3g\n", texels, noise);
  std::printf("%8s %10s %12s %12s %12s %12s\n", "samples", "fit_ms", "dev_median", "dev_worst", "valid_med",
              "lm_iters");
  for (int n : {2, 3, 4, 6, 8}) {
    Random r(42);
    std::vector<double> ms, dev, val, iters;
    for (int i = 0; i < texels; ++i) {
      BrdfParams truth = random_truth(r);
      std::vector<BrdfSample> s = synthesize(truth, n, n, 1000 + i, noise);
      std::vector<BrdfSample> v = synthesize(truth, 10, 10, 5000 + i, 0.0);
      auto t0 = std::chrono::steady_clock::now();
      FitResult fit = fit_texel(s);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      dev.push_back(deviation(truth, fit.params));
      val.push_back(relative_rms(fit.params, v));
      iters.push_back(fit.lm_iterations);
    }
    std::printf("%8zu %10.2f %12.4g %12.4g %12.4g %12.0f\n",
                static_cast<size_t>(2 * n * n) * static_cast<size_t>(2 * n * n), median(ms), median(dev),
                *std::max_element(dev.begin(), dev.end()), median(val), median(iters));
  }
}
