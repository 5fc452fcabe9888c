#include "svbrdf_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "chart_coverage.hpp"
#include "command_args.hpp"
#include "io/colour.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "io/staged_folder.hpp"
#include "progress_bar.hpp"
#include "scene_object.hpp"
#include "shaders/registry.hpp"
#include "svbrdf/adaptive_acquisition.hpp"
#include "svbrdf/gltf_copy.hpp"
#include "svbrdf/gltf_material.hpp"
#include "svbrdf/map_fit.hpp"
#include "svbrdf/maps.hpp"
#include "svbrdf/material_texel.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

std::unique_ptr<svbrdf::DirectionAcquisition> makeAcquisition(const SvbrdfJob& o) {
  svbrdf::DirectionRange range;
  range.max_view_deg = o.maxViewDeg;
  if (o.acquisition == "adaptive") {
    svbrdf::AdaptiveAcquisitionOptions a;
    a.light_z_cells = a.view_z_cells = o.cells;
    a.light_w_cells = a.view_w_cells = 2 * o.cells;
    a.sub_levels = o.subLevels;
    a.tolerance = o.tolerance;
    a.texel_area = !o.texelCentre;
    a.texel_levels = o.texelLevels;
    a.range = range;
    return std::make_unique<svbrdf::AdaptiveAcquisition>(a);
  }
  if (o.acquisition == "uniform") {
    svbrdf::UniformAcquisitionOptions u;
    u.light_z = u.view_z = o.uniform;
    u.light_phi = u.view_phi = 2 * o.uniform;
    u.jitter_in_texel = !o.texelCentre;
    u.texel_grid = o.texelGrid;
    u.range = range;
    return std::make_unique<svbrdf::UniformAcquisition>(u);
  }
  bad("--acquisition: expected adaptive or uniform, got \"" + o.acquisition + "\"");
}

// The error map for people: bake/io's heat map of the relative RMS (log scale, 2^-12 .. 1).
bake::io::Image8 fitErrorPng(const svbrdf::SvbrdfMaps& maps) {
  bake::io::Image error(maps.width, maps.height, 1);
  for (int j = 0; j < maps.height; ++j)
    for (int i = 0; i < maps.width; ++i) error.at(i, j, 0) = maps.fit_error[maps.index(i, j)];
  return bake::io::heatMap(error, maps.covered);
}

nlohmann::json statistics(const SceneObject& object, const svbrdf::SvbrdfMaps& maps, const svbrdf::MapFitStats& s,
                          const svbrdf::DirectionAcquisition& acquisition, const SvbrdfJob& o, std::int64_t dilated,
                          double seconds) {
  nlohmann::json j = svbrdf::map_statistics(maps);
  j["object"] = object.name;
  j["material"] = object.materialName;
  j["shader"] = object.material->shader_name();
  j["model"] = object.model;
  const double texels = static_cast<double>(std::max<std::int64_t>(1, s.texels_fitted));
  j["acquisition"] = {{"strategy", acquisition.name()},
                      {"setting", acquisition.setting()},
                      {"max_view_deg", o.maxViewDeg},
                      {"samples", s.acquisition.samples},
                      {"samples_per_texel", static_cast<double>(s.acquisition.samples) / texels},
                      {"area_evaluations", s.acquisition.area_evaluations},
                      {"area_evaluations_per_texel_max", s.area_samples_max},
                      {"point_evaluations", s.acquisition.point_evaluations},
                      {"non_finite_samples_dropped", s.non_finite_samples},
                      {"thread_seconds", s.acquisition.seconds}};
  j["fit"] = {
      {"solver", "box-constrained Levenberg-Marquardt (bounded_lm.hpp), Eigen LDLT, AutoDiff Jacobians"},
      {"weighting", svbrdf::to_string(svbrdf::FitWeighting{o.weighting == "cos", o.fitCutDeg, o.relativeFloor})},
      {"warm_start", true},
      {"tile", o.tile},
      {"lm_runs", s.lm_runs},
      {"lm_iterations", s.lm_iterations},
      {"thread_seconds", s.fit_seconds}};
  j["texels"]["fitted"] = s.texels_fitted;
  j["texels"]["skipped"] = s.texels_skipped;
  j["texels"]["dilated"] = dilated;
  j["threads"] = s.threads;
  j["seconds"] = seconds;
  return j;
}

}  // namespace

CLI::App* addSvbrdfCommand(CLI::App& app, SvbrdfOptions& o, int& exitCode) {
  CLI::App* cmd =
      app.add_subcommand("svbrdf", "Fit objects as space-variant BRDFs (Lambert + anisotropic Ward per texel)");
  addObjectOptions(*cmd, {o.scene, o.model, o.shader, o.params, o.material, o.only, o.out});
  cmd->add_option("--res", o.res, "Map resolution N or WxH (default 64; the scene's texture resolution is not used)");
  cmd->add_option("--dilate", o.dilate, "Texels to dilate beyond the UV charts (default: the scene's, else 4)")
      ->check(CLI::Range(0, 64));
  cmd->add_option(
         "--acquisition", o.fit.acquisition,
         "uniform (default: stratified point samples) or adaptive (affine area samples, refined at highlights). "
         "Uniform is the default because it wins at equal fit error: 1-11 % of the adaptive samples and "
         "under 1.2 % of its time (svbrdf_acquisition_bench, bake/svbrdf/README.md)")
      ->check(CLI::IsMember({"uniform", "adaptive"}));
  cmd->add_option("--tol", o.fit.tolerance,
                  "Adaptive: largest non-linear remainder (x2) of an accepted region, per channel (default 0.125)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--cells", o.fit.cells, "Adaptive: base grid of N x 2N light and view directions (default 4)")
      ->check(CLI::Range(1, 16));
  cmd->add_option("--sub-levels", o.fit.subLevels,
                  "Adaptive: halvings of a base cell where the shader needs them (default 1)")
      ->check(CLI::Range(0, 6));
  cmd->add_option("--texel-levels", o.fit.texelLevels,
                  "Adaptive: halvings of the texel where the shader needs them (default 1)")
      ->check(CLI::Range(0, 6));
  cmd->add_flag("--texel-centre", o.fit.texelCentre, "Sample each texel at its centre only (no sub-texel averaging)");
  cmd->add_option("--texel-grid", o.fit.texelGrid,
                  "Uniform: each sample the mean over N x N jittered points of the texel, its box-filtered "
                  "response, the same points for every direction (default 2; with --texel-centre: the centre only)")
      ->check(CLI::Range(1, 8));
  cmd->add_option("--uniform", o.fit.uniform, "Uniform: N x 2N light and N x 2N view directions per texel (default 4)")
      ->check(CLI::Range(1, 32));
  cmd->add_option("--weighting", o.fit.weighting,
                  "Fit weights: cos (view cosine, as pictures weigh texels; default) or measure")
      ->check(CLI::IsMember({"cos", "measure"}));
  cmd->add_option("--relative", o.fit.relativeFloor,
                  "Fit relative errors: weights / (radiance + X)^2 (0 = absolute errors)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fit-cut-deg", o.fit.fitCutDeg,
                  "Fit only samples with light and view within this angle of the normal (default 90: all)")
      ->check(CLI::Range(1.0, 90.0));
  cmd->add_option("--max-view-deg", o.fit.maxViewDeg, "Largest view angle from the normal acquired (default 85)")
      ->check(CLI::Range(1.0, 90.0));
  cmd->add_option("--tile", o.fit.tile, "Tile side for the parallel fit with warm starts (default 8)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--symbols", o.fit.symbols, "Affine symbol budget K (default 24)")->check(CLI::Range(8, 32));
  cmd->add_option("--mesh-resolution", o.fit.meshResolution,
                  "Quads per chart side in the glTF copy of a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->callback([&o, &exitCode] { exitCode = runSvbrdf(o); });
  return cmd;
}

void runSvbrdfJob(const Job& job, const SvbrdfJob& s, const SceneObject& object, const fs::path& sceneFolder,
                  const RunSettings& run) {
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<svbrdf::DirectionAcquisition> acquisition = makeAcquisition(s);
  const std::string& name = object.name;
  const sample::ChartMask mask = chartMask(*object.surface, s.width, s.height);
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(s.width) * s.height);
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) covered[static_cast<std::size_t>(j) * s.width + i] = mask.covered(i, j) ? 1 : 0;
  const double w = 1.0 / s.width, h = 1.0 / s.height;
  const svbrdf::TexelFactory texels = [&](int i, int j) {
    auto t = std::make_unique<svbrdf::MaterialTexel>(*object.material, *object.surface,
                                                     surface::Rect{i * w, j * h, (i + 1) * w, (j + 1) * h});
    t->set_symbols(s.symbols);
    return t;
  };
  svbrdf::MapFitOptions mo;
  mo.tile = s.tile;
  mo.threads = run.threads;
  mo.weighting.view_cosine = s.weighting == "cos";
  mo.weighting.relative_floor = s.relativeFloor;
  mo.weighting.max_angle_deg = s.fitCutDeg;
  svbrdf::MapFitStats fitStats;
  svbrdf::MapFitProgress progress;
  svbrdf::SvbrdfMaps maps;
  {
    ProgressBar bar(name, progress, !run.quiet);
    maps = svbrdf::fit_map(s.width, s.height, covered, texels, *acquisition, mo, fitStats, &progress);
  }
  bool blend = false;
  for (std::size_t k = 0; k < maps.params.size(); ++k)
    blend = blend || (maps.covered[k] && maps.opacity[k] < 1.0f - 1.0f / 1024.0f);
  const std::int64_t dilated = svbrdf::dilate(maps, s.dilate);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json stats = statistics(object, maps, fitStats, *acquisition, s, dilated, seconds);
  // The object's folder is replaced whole: svbrdf/ new, the rest kept.
  io::StagedFolder stage(sceneFolder / name, {"svbrdf"});
  const fs::path folder = stage.path() / "svbrdf";
  svbrdf::write_svbrdf_maps(folder, maps, stats);
  svbrdf::write_gltf_textures(folder, maps);
  bake::io::writePng(folder / "fit_error.png", fitErrorPng(maps));
  io::writeJsonAtomically(folder / "job.json", jobJson(job));
  svbrdf::GltfCopyOptions go;
  go.material_name = object.materialName;
  go.blend = blend;
  go.double_sided = true;
  svbrdf::write_svbrdf_gltf(object.surface->tessellate(s.meshResolution), folder / "model.gltf", go);
  stage.commit();

  const auto& e = stats["fit_error"];
  std::printf("%s: %s on %s, %dx%d, %s acquisition (%s), %s\n", name.c_str(), object.material->shader_name().c_str(),
              object.model.c_str(), s.width, s.height, acquisition->name().c_str(), acquisition->setting().c_str(),
              svbrdf::to_string(mo.weighting).c_str());
  std::printf(
      "  %lld texels fitted, %lld skipped, %lld dilated; %.1f samples per texel, %llu area + %llu point "
      "evaluations\n",
      static_cast<long long>(fitStats.texels_fitted), static_cast<long long>(fitStats.texels_skipped),
      static_cast<long long>(dilated),
      static_cast<double>(fitStats.acquisition.samples) / std::max<std::int64_t>(1, fitStats.texels_fitted),
      static_cast<unsigned long long>(fitStats.acquisition.area_evaluations),
      static_cast<unsigned long long>(fitStats.acquisition.point_evaluations));
  std::printf(
      "  fit error mean %.4f median %.4f p95 %.4f max %.4f; acquisition %.2f s, fit %.2f s (thread time), %.2f s "
      "on %d threads\n",
      e["mean"].get<double>(), e["median"].get<double>(), e["p95"].get<double>(), e["max"].get<double>(),
      fitStats.acquisition.seconds, fitStats.fit_seconds, seconds, fitStats.threads);
  std::fflush(stdout);
}

int runSvbrdf(const SvbrdfOptions& o) {
  Plan plan;
  // Everything is read and checked before any output is touched.
  const int rc = withExitCode([&] {
    plan.scene = commandScene(o.scene, {o.model, o.shader, o.material, o.params});
    plan.out = o.out;
    plan.keepOtherObjects = true;  // other objects and this one's other products stay
    SvbrdfJob settings = o.fit;
    if (o.res) {
      const auto r = parseSize("--res", *o.res, 1, 4096);
      settings.width = static_cast<int>(r[0]);
      settings.height = static_cast<int>(r[1]);
    }
    for (const io::Model* model : selectModels(plan.scene, o.only)) {
      makeSceneObject(plan.scene, *model);  // checks the shader, its parameters and the surface
      const io::BakeSettings b = model->bake.over(plan.scene.bake);
      settings.dilate = o.dilate ? *o.dilate : (b.dilate ? static_cast<int>(*b.dilate) : 4);
      checkSettings(settings);
      plan.jobs.push_back(planJob(plan.scene, *model, o.out, settings));
    }
  });
  if (rc != 0) return rc;
  return runPlan(plan, {o.threads, o.quiet});
}

}  // namespace bake
