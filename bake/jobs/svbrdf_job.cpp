#include "jobs/svbrdf_job.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "scene/chart_coverage.hpp"
#include "io/colour.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "io/staged_folder.hpp"
#include "jobs/progress_bar.hpp"
#include "shaders/registry.hpp"
#include "svbrdf/gltf_copy.hpp"
#include "svbrdf/gltf_material.hpp"
#include "svbrdf/map_fit.hpp"
#include "svbrdf/maps.hpp"
#include "svbrdf/material_texel.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

std::unique_ptr<svbrdf::DirectionAcquisition> make_acquisition(const SvbrdfJob& o) {
  svbrdf::DirectionRange range;
  range.max_view_deg = o.max_view_deg;
  svbrdf::UniformAcquisitionOptions u;
  u.light_z = u.view_z = o.uniform;
  u.light_phi = u.view_phi = 2 * o.uniform;
  u.jitter_in_texel = !o.texel_centre;
  u.texel_grid = o.texel_grid;
  u.range = range;
  return std::make_unique<svbrdf::UniformAcquisition>(u);
}

// The error map for people: bake/io's heat map of the relative RMS (log scale, 2^-12 .. 1).
io::Image8 fit_error_png(const svbrdf::SvbrdfMaps& maps) {
  io::Image error(maps.width, maps.height, 1);
  for (int j = 0; j < maps.height; ++j)
    for (int i = 0; i < maps.width; ++i) error.at(i, j, 0) = maps.fit_error[maps.index(i, j)];
  return io::heat_map(error, maps.covered);
}

nlohmann::json statistics(const BakeObject& object, const svbrdf::SvbrdfMaps& maps, const svbrdf::MapFitStats& s,
                          const svbrdf::DirectionAcquisition& acquisition, const SvbrdfJob& o,
                          const std::optional<svbrdf::LobeTrial>& trial, svbrdf::LobeModel lobe, std::int64_t dilated,
                          double seconds) {
  nlohmann::json j = svbrdf::map_statistics(maps);
  j["object"] = object.name;
  j["material"] = object.material_name;
  j["shader"] = object.material->shader_name();
  j["model"] = object.model;
  const double texels = static_cast<double>(std::max<std::int64_t>(1, s.texels_fitted));
  j["acquisition"] = {{"strategy", acquisition.name()},
                      {"setting", acquisition.setting()},
                      {"max_view_deg", o.max_view_deg},
                      {"samples", s.acquisition.samples},
                      {"samples_per_texel", static_cast<double>(s.acquisition.samples) / texels},
                      {"point_evaluations", s.acquisition.point_evaluations},
                      {"non_finite_samples_dropped", s.non_finite_samples},
                      {"thread_seconds", s.acquisition.seconds}};
  j["fit"] = {
      {"solver", "box-constrained Levenberg-Marquardt (bounded_lm.hpp), Eigen LDLT, AutoDiff Jacobians"},
      {"weighting", svbrdf::to_string(svbrdf::FitWeighting{o.weighting == "cos", o.fit_cut_deg, o.relative_floor})},
      {"warm_start", true},
      {"lobe", svbrdf::lobe_model_name(lobe)},
      {"lobe_choice", trial ? nlohmann::json{{"setting", "auto"},
                                             {"texels", trial->texels},
                                             {"ward_error", trial->ward_error},
                                             {"renderman_error", trial->renderman_error},
                                             {"seconds", trial->seconds}}
                            : nlohmann::json{{"setting", o.lobe}}},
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

void run_svbrdf_job(const Job& job, const SvbrdfJob& s, const BakeObject& object, const fs::path& scene_folder,
                    const RunSettings& run) {
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<svbrdf::DirectionAcquisition> acquisition = make_acquisition(s);
  const std::string& name = object.name;
  const sample::ChartMask mask = chart_mask(*object.surface, s.width, s.height);
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(s.width) * s.height);
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) covered[static_cast<std::size_t>(j) * s.width + i] = mask.covered(i, j) ? 1 : 0;
  const double w = 1.0 / s.width, h = 1.0 / s.height;
  const svbrdf::TexelFactory texels = [&](int i, int j) {
    return std::make_unique<svbrdf::MaterialTexel>(*object.material, *object.surface,
                                                   surface::Rect{i * w, j * h, (i + 1) * w, (j + 1) * h});
  };
  svbrdf::MapFitOptions mo;
  mo.tile = s.tile;
  mo.threads = run.threads;
  mo.weighting.view_cosine = s.weighting == "cos";
  mo.weighting.relative_floor = s.relative_floor;
  mo.weighting.max_angle_deg = s.fit_cut_deg;
  std::optional<svbrdf::LobeTrial> trial;
  if (s.lobe == "auto") {
    trial = svbrdf::choose_lobe_model(s.width, s.height, covered, texels, *acquisition, mo);
    mo.fit.lobe = trial->chosen;
  } else {
    mo.fit.lobe = s.lobe == "ward" ? svbrdf::LobeModel::Ward : svbrdf::LobeModel::RenderMan;
  }
  svbrdf::MapFitStats fit_stats;
  svbrdf::MapFitProgress progress;
  svbrdf::SvbrdfMaps maps;
  {
    ProgressBar bar(name, progress, !run.quiet);
    maps = svbrdf::fit_map(s.width, s.height, covered, texels, *acquisition, mo, fit_stats, &progress);
  }
  bool blend = false;
  for (std::size_t k = 0; k < maps.params.size(); ++k)
    blend = blend || (maps.covered[k] && maps.opacity[k] < 1.0f - 1.0f / 1024.0f);
  const std::int64_t dilated = svbrdf::dilate(maps, s.dilate);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json stats =
      statistics(object, maps, fit_stats, *acquisition, s, trial, mo.fit.lobe, dilated, seconds);
  // The object's folder is replaced whole: svbrdf/ new, the rest kept.
  io::StagedFolder stage(scene_folder / name, {"svbrdf"});
  const fs::path folder = stage.path() / "svbrdf";
  svbrdf::write_svbrdf_maps(folder, maps, stats);
  svbrdf::write_gltf_textures(folder, maps);
  io::write_png(folder / "fit_error.png", fit_error_png(maps));
  io::write_json_atomically(folder / "job.json", job_json(job));
  svbrdf::GltfCopyOptions go;
  go.material_name = object.material_name;
  go.blend = blend;
  go.double_sided = true;
  svbrdf::write_svbrdf_gltf(object.surface->tessellate(s.mesh_resolution), folder / "model.gltf", go);
  stage.commit();

  const auto& e = stats["fit_error"];
  std::printf("%s: %s on %s, %dx%d, %s acquisition (%s), %s, %s lobe\n", name.c_str(),
              object.material->shader_name().c_str(), object.model.c_str(), s.width, s.height,
              acquisition->name().c_str(), acquisition->setting().c_str(), svbrdf::to_string(mo.weighting).c_str(),
              svbrdf::lobe_model_name(mo.fit.lobe));
  if (trial)
    std::printf("  lobe chosen on %d texels: fit error ward %.4f, renderman %.4f (%.2f s)\n", trial->texels,
                trial->ward_error, trial->renderman_error, trial->seconds);
  std::printf(
      "  %lld texels fitted, %lld skipped, %lld dilated; %.1f samples per texel, %llu shader "
      "evaluations\n",
      static_cast<long long>(fit_stats.texels_fitted), static_cast<long long>(fit_stats.texels_skipped),
      static_cast<long long>(dilated),
      static_cast<double>(fit_stats.acquisition.samples) / std::max<std::int64_t>(1, fit_stats.texels_fitted),
      static_cast<unsigned long long>(fit_stats.acquisition.point_evaluations));
  std::printf(
      "  fit error mean %.4f median %.4f p95 %.4f max %.4f; acquisition %.2f s, fit %.2f s (thread time), %.2f s "
      "on %d threads\n",
      e["mean"].get<double>(), e["median"].get<double>(), e["p95"].get<double>(), e["max"].get<double>(),
      fit_stats.acquisition.seconds, fit_stats.fit_seconds, seconds, fit_stats.threads);
  std::fflush(stdout);
}

}  // namespace bake
