// Fits a whole parameter map of one material on the unit sphere with the uniform acquisition and
// reports time and fit error; writes the maps, the glTF textures and, for people, PNGs in texture
// space: the shader and the fitted maps under one distant light seen along the normal, and the
// fit-error map as a heat map (0 black .. 0.5 white).
//
//   svbrdf_fit_map_bench [shader=brushed] [resolution=32] [light_z=4] [jitter=0]
//                        [out=bench-output/svbrdf]
//
// light_z = n gives n x 2n lights x n x 2n views per texel. jitter = 1 draws each sample at a
// random point of the texel (the texel's mean BRDF, with the spatial variation as noise), 0 takes
// all at the texel centre.
#include "svbrdf/fit.hpp"
#include "io/atomic_file.hpp"
#include "svbrdf/gltf_material.hpp"
#include "svbrdf/maps.hpp"
#include "svbrdf/material_texel.hpp"

#include "io/image_io.hpp"
#include "shaders/registry.hpp"
#include "surface/parametric_surface.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace svbrdf;

namespace {

std::uint8_t heat(double e, int channel) {
  double x = std::clamp(e / 0.5, 0.0, 1.0);  // black - red - yellow - white
  double v = channel == 0 ? 3 * x : channel == 1 ? 3 * x - 1 : 3 * x - 2;
  return encode_unorm8(std::clamp(v, 0.0, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  std::string shader = argc > 1 ? argv[1] : "brushed";
  int res = argc > 2 ? std::atoi(argv[2]) : 32;
  int lz = argc > 3 ? std::atoi(argv[3]) : 4;
  bool jitter = argc > 4 && std::atoi(argv[4]) != 0;
  std::filesystem::path out = argc > 5 ? argv[5] : "bench-output/svbrdf";
  out /= shader;
  try {
    shaders::Material material = shaders::make_material(shader);
    auto sphere = surface::make_sphere_surface(1.0);
    UniformAcquisitionOptions options;
    options.light_z = options.view_z = lz;
    options.light_phi = options.view_phi = 2 * lz;
    options.jitter_in_texel = jitter;
    UniformAcquisition uniform(options);
    SvbrdfMaps maps(res, res);
    AcquisitionCounters counters;
    double fit_seconds = 0;
    int lm_iterations = 0;
    // One light for the pictures: from above-left-front in the texel frame.
    Vec3 light_local = Vec3(-0.4, 0.3, 0.87).normalized();
    io::Image8 shader_px(res, res, 3), fitted_px(res, res, 3), error_px(res, res, 3);
    for (int j = 0; j < res; ++j)
      for (int i = 0; i < res; ++i) {
        surface::Rect texel{double(i) / res, double(j) / res, double(i + 1) / res, double(j + 1) / res};
        if (sphere->outside_all_charts(0.5 * (texel.s0 + texel.s1), 0.5 * (texel.t0 + texel.t1))) continue;
        MaterialTexel t(material, *sphere, texel);
        std::vector<BrdfSample> samples = uniform.acquire(t, counters);
        auto t0 = std::chrono::steady_clock::now();
        FitResult fit = fit_texel(samples);
        fit_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        lm_iterations += fit.lm_iterations;
        std::size_t k = maps.index(i, j);
        maps.params[k] = fit.params;
        maps.fit_error[k] = static_cast<float>(fit.fit_error);
        maps.covered[k] = 1;
        maps.ambient[k] = t.ambient_response();
        maps.opacity[k] = static_cast<float>(t.opacity());
        Rgb truth = t.point({0.5, 0.5}, light_local, Vec3::UnitZ());
        Rgb model = radiance(fit.params, light_local, Vec3::UnitZ());
        for (int c = 0; c < 3; ++c) {
          shader_px.at(i, j, c) = encode_srgb8(truth[c]);
          fitted_px.at(i, j, c) = encode_srgb8(model[c]);
          error_px.at(i, j, c) = heat(fit.fit_error, c);
        }
      }
    nlohmann::json stats = map_statistics(maps);
    stats["acquisition"] = {{"strategy", uniform.name()},
                            {"setting", uniform.setting()},
                            {"samples", counters.samples},
                            {"point_evaluations", counters.point_evaluations},
                            {"seconds", counters.seconds}};
    stats["fit"] = {{"seconds", fit_seconds}, {"lm_iterations", lm_iterations}};
    write_svbrdf_maps(out, maps, stats);
    write_gltf_textures(out, maps);
    io::AtomicFileSet pictures;
    io::write_png(pictures.stage(out / "look_shader.png"), shader_px);
    io::write_png(pictures.stage(out / "look_fitted.png"), fitted_px);
    io::write_png(pictures.stage(out / "look_fit_error.png"), error_px);
    pictures.commit();
    const auto& e = stats["fit_error"];
    std::printf("%s on the sphere, %dx%d texels (%d covered), %s per texel, %s\n", shader.c_str(), res, res,
                stats["texels"]["covered"].get<int>(), uniform.setting().c_str(),
                jitter ? "jittered in the texel" : "at texel centres");
    std::printf("acquire %.2f s, fit %.2f s (%.2f ms per texel), LM iterations %d\n", counters.seconds, fit_seconds,
                1e3 * fit_seconds / std::max(1, stats["texels"]["covered"].get<int>()), lm_iterations);
    std::printf("fit error: mean %.4f median %.4f p95 %.4f max %.4f\n", e["mean"].get<double>(),
                e["median"].get<double>(), e["p95"].get<double>(), e["max"].get<double>());
    std::printf("written to %s\n", out.string().c_str());
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "svbrdf_fit_map_bench: %s\n", ex.what());
    return 1;
  }
}
