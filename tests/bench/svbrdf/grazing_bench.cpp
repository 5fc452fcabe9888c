// Where the fit should spend its error: RenderMan's specular() has no light cosine, so for
// plastic-like shaders the highlight stays bright at grazing light, which no reciprocal,
// energy-bounded lobe reproduces; a uniform acquisition lets those grazing samples pull the fit.
// This bench fits one texel per shader from a uniform 72 x 72 sample set, giving zero weight to
// samples whose light or view is more than a cut-off angle from the normal, and reports
// - the fit error over all acquired samples (the map's number), and
// - the relative RMS on a test grid of common configurations (light and view at 0..60 degrees,
//   three view azimuths), i.e. what a viewer mostly shows.
//
//   svbrdf_grazing_bench
#include "svbrdf/fit.hpp"
#include "svbrdf/material_texel.hpp"

#include "shaders/registry.hpp"
#include "surface/parametric_surface.hpp"

#include <cmath>
#include <cstdio>

using namespace svbrdf;

int main() {
  auto plane = surface::make_plane_surface();
  std::printf("%-9s %9s %12s %12s %8s %8s %7s %7s\n", "shader", "cutoff", "fit_error", "common_rel", "rho_d", "rho_s",
              "a_t", "a_b");
  for (const char* name : {"plastic", "wood", "bumpmap", "marble", "brushed"}) {
    shaders::Material m = shaders::make_material(name);
    MaterialTexel texel(m, *plane, {20 / 64., 30 / 64., 21 / 64., 31 / 64.});
    UniformAcquisitionOptions options;
    options.jitter_in_texel = false;
    UniformAcquisition uniform(options);
    AcquisitionCounters counters;
    std::vector<BrdfSample> samples = uniform.acquire(texel, counters);
    for (double cutoff_deg : {90.0, 75.0, 60.0}) {
      double zmin = std::cos(cutoff_deg * kPi / 180);
      std::vector<BrdfSample> weighted = samples;
      for (BrdfSample& s : weighted) s.weight = (s.light.z() < zmin || s.view.z() < zmin) ? 0.0 : 1.0;
      FitResult fit = fit_texel(weighted);
      double num = 0, den = 0;
      for (double lt : {0.0, 20.0, 40.0, 60.0})
        for (double vt : {0.0, 20.0, 40.0, 60.0})
          for (double az : {0.0, 90.0, 180.0}) {
            double a = lt * kPi / 180, b = vt * kPi / 180, z = az * kPi / 180;
            Vec3 l(std::sin(a), 0, std::cos(a)), v(std::sin(b) * std::cos(z), std::sin(b) * std::sin(z), std::cos(b));
            Rgb y = texel.point({0.5, 0.5}, l, v);
            Rgb f = radiance(fit.params, l, v);
            num += (f - y).square().sum();
            den += y.square().sum();
          }
      std::printf("%-9s %8.0f%c %12.4f %12.4f %8.3f %8.3f %7.3f %7.3f\n", name, cutoff_deg, 'd',
                  relative_rms(fit.params, samples), std::sqrt(num / den), fit.params.diffuse[0],
                  fit.params.specular[0], fit.params.alpha_t, fit.params.alpha_b);
    }
  }
}
