// Adaptive against uniform direction sampling at equal fit
// error. For a few texels of a shader on the teapot, each strategy acquires samples, the fit
// (fit.hpp) runs on them, and the fitted texel is scored on one common, dense, independent
// validation set (relative RMS, the same fit weighting): compare_at_equal_error (acquisition.hpp)
// then interpolates the uniform sweep to the adaptive run's validation error.
//
//   svbrdf_acquisition_bench [shader=bumpmap] [texels=6] [tolerance=0.03125] [sub_levels=3]
//                            [resolution=64] [weighting=cos|measure|cut75] [texel_area=1]
//                            [cells=2]
//
// Prints one table row per run (samples, area and point evaluations, times, errors) and the
// comparison. Single-threaded, so that times are per core.
#include "svbrdf/adaptive_acquisition.hpp"
#include "svbrdf/fit.hpp"
#include "svbrdf/fit_weights.hpp"
#include "svbrdf/material_texel.hpp"

#include "shaders/registry.hpp"
#include "surface/teapot.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>

using namespace svbrdf;

namespace {

struct Texel {
  surface::Rect rect;
};

// `count` texels of a res x res map inside the teapot's charts, chosen with a fixed seed.
std::vector<Texel> pick_texels(const surface::TextureSurface& surf, int res, int count) {
  std::mt19937_64 rng(7);
  std::vector<Texel> out;
  while (static_cast<int>(out.size()) < count) {
    int i = static_cast<int>(rng() % res), j = static_cast<int>(rng() % res);
    surface::Rect r{double(i) / res, double(j) / res, double(i + 1) / res, double(j + 1) / res};
    if (!surf.piece_at(0.5 * (r.s0 + r.s1), 0.5 * (r.t0 + r.t1))) continue;
    out.push_back({r});
  }
  return out;
}

// The validation set of one texel: stratified jittered pairs at random points of the texel.
std::vector<BrdfSample> validation_set(const MaterialTexel& t, const FitWeighting& weighting) {
  UniformAcquisitionOptions o;
  o.light_z = o.view_z = 8;
  o.light_phi = o.view_phi = 16;
  o.seed = 977;  // independent of the sweep's seeds
  o.jitter_in_texel = true;
  o.shared_texel_points = false;  // independent points: a Monte Carlo estimate over texel x directions
  AcquisitionCounters c;
  std::vector<BrdfSample> v = UniformAcquisition(o).acquire(t, c);
  apply_fit_weighting(v, weighting);
  return v;
}

AcquisitionRun run(const DirectionAcquisition& strategy, const shaders::Material& m,
                   const surface::TextureSurface& surf, const std::vector<Texel>& texels,
                   const std::vector<std::vector<BrdfSample>>& validation, const FitWeighting& weighting,
                   std::uint64_t* area_evaluations) {
  AcquisitionRun r;
  r.strategy = strategy.name();
  r.setting = strategy.setting();
  for (std::size_t k = 0; k < texels.size(); ++k) {
    MaterialTexel t(m, surf, texels[k].rect);
    std::vector<BrdfSample> samples = strategy.acquire(t, r.acquisition);
    apply_fit_weighting(samples, weighting);
    const auto t0 = std::chrono::steady_clock::now();
    FitResult fit = fit_texel(samples);
    r.fit_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.fit_error += fit.fit_error;
    r.validation_error += relative_rms(fit.params, validation[k]);
    ++r.texels;
  }
  r.fit_error /= r.texels;
  r.validation_error /= r.texels;
  if (area_evaluations) *area_evaluations = r.acquisition.area_evaluations;
  return r;
}

void print_row(const AcquisitionRun& r) {
  std::printf("%-9s %-58s %9.0f %9.0f %9.0f %9.3f %8.3f %8.4f %8.4f\n", r.strategy.c_str(), r.setting.c_str(),
              double(r.acquisition.samples) / r.texels, double(r.acquisition.area_evaluations) / r.texels,
              double(r.acquisition.point_evaluations) / r.texels, 1e3 * r.acquisition.seconds / r.texels,
              1e3 * r.fit_seconds / r.texels, r.fit_error, r.validation_error);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string shader = argc > 1 ? argv[1] : "bumpmap";
  const int count = argc > 2 ? std::atoi(argv[2]) : 6;
  const double tolerance = argc > 3 ? std::atof(argv[3]) : 1.0 / 32;
  const int sub_levels = argc > 4 ? std::atoi(argv[4]) : 3;
  const int res = argc > 5 ? std::atoi(argv[5]) : 64;
  const std::string weighting_name = argc > 6 ? argv[6] : "cos";
  const bool texel_area = argc > 7 ? std::atoi(argv[7]) != 0 : true;
  const int cells = argc > 8 ? std::atoi(argv[8]) : 2;  // z cells; w gets twice as many
  try {
    FitWeighting weighting;
    if (weighting_name == "measure")
      weighting.view_cosine = false;
    else if (weighting_name == "cut75")
      weighting.view_cosine = false, weighting.max_angle_deg = 75;
    else if (weighting_name != "cos")
      throw std::invalid_argument("weighting: cos, measure or cut75");
    const shaders::Material m = shaders::make_material(shader);
    const std::shared_ptr<surface::TextureSurface> teapot = surface::make_teapot();
    const std::vector<Texel> texels = pick_texels(*teapot, res, count);
    std::vector<std::vector<BrdfSample>> validation;
    for (const Texel& t : texels) validation.push_back(validation_set(MaterialTexel(m, *teapot, t.rect), weighting));
    std::printf("%s on the teapot, %d texels of a %dx%d map, %s; validation %zu samples per texel\n", shader.c_str(),
                count, res, res, to_string(weighting).c_str(), validation.front().size());
    std::printf("%-9s %-58s %9s %9s %9s %9s %8s %8s %8s\n", "strategy", "setting", "samples", "area ev", "point ev",
                "acq ms", "fit ms", "fit err", "valid err");

    AdaptiveAcquisitionOptions ao;
    ao.tolerance = tolerance;
    ao.sub_levels = sub_levels;
    ao.texel_area = texel_area;
    ao.light_z_cells = ao.view_z_cells = cells;
    ao.light_w_cells = ao.view_w_cells = 2 * cells;
    AdaptiveAcquisition adaptive(ao);
    const AcquisitionRun a = run(adaptive, m, *teapot, texels, validation, weighting, nullptr);
    print_row(a);

    std::vector<AcquisitionRun> sweep;
    for (int n : {2, 3, 4, 6, 8}) {
      UniformAcquisitionOptions uo;
      uo.light_z = uo.view_z = n;
      uo.light_phi = uo.view_phi = 2 * n;
      uo.shared_texel_points = false;  // as measured in bake/svbrdf/README.md (before shared points)
      sweep.push_back(run(UniformAcquisition(uo), m, *teapot, texels, validation, weighting, nullptr));
      print_row(sweep.back());
    }
    const EqualErrorComparison c = compare_at_equal_error(a, sweep);
    std::printf(
        "at the adaptive validation error %.4f (%s the sweep): uniform needs %.0f samples per texel "
        "(%.2fx adaptive's) and %.3f s per texel (%.3fx adaptive's acquisition + fit time)\n",
        c.target_error, to_string(c.bracket).c_str(), c.uniform_samples / a.texels, c.sample_ratio,
        c.uniform_seconds / a.texels, c.time_ratio);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "svbrdf_acquisition_bench: %s\n", e.what());
    return 1;
  }
}
