#include "lightfield_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "command_args.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "io/staged_folder.hpp"
#include "lightfield/lightfield_bake.hpp"
#include "lightfield_outputs.hpp"
#include "scene_object.hpp"
#include "shaders/registry.hpp"
#include "surface/gltf_io.hpp"

namespace fs = std::filesystem;
namespace lf = lightfield;

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

// N or WxH, each in [lo, hi].
std::array<int, 2> parsePair(const std::string& option, const std::string& text, int lo, int hi) {
  const auto r = parseSize(option, text, lo, hi);
  return {static_cast<int>(r[0]), static_cast<int>(r[1])};
}

std::optional<lf::SlabId> parseSlab(const std::string& name) {
  for (const lf::SlabId id : lf::all_slab_ids())
    if (lf::slab_name(id) == name) return id;
  return std::nullopt;
}

// The acquisition and resampling options of a job (checkSettings has checked it).
lf::LightFieldBakeOptions bakeOptions(const LightFieldJob& s, int threads) {
  lf::LightFieldBakeOptions b;
  lf::AcquisitionSettings& a = b.acquisition;
  a.surface_resolution = s.surfaceRes;
  a.view_resolution = s.viewRes;
  a.tolerance = s.tolerance;
  a.arithmetic = s.arith == "ia" ? sample::Arithmetic::Interval : sample::Arithmetic::Affine;
  a.symbols = s.symbols;
  a.max_point_bound = s.maxPointBound;
  a.threads = threads;
  b.resample.grid = lf::SlabGrid{s.cameraRes[0], s.cameraRes[1], s.imageRes[0], s.imageRes[1]};
  b.resample.camera_distance = s.cameraDistance;
  b.resample.value_format = *lf::parse_value_format(s.format);
  for (const std::string& name : s.slabs) b.resample.slabs.push_back(*parseSlab(name));
  b.resample.estimate_interpolation = s.interpolationEstimate;
  b.brute_force = s.bruteForce;
  return b;
}

// The slab whose rays the scene camera sends, if the field has it; else the first.
int sheetSlab(const lf::LightField& field, const io::Camera& camera, const std::string& requested) {
  if (!requested.empty()) {
    const int k = field.find_slab(*parseSlab(requested));
    if (k < 0) bad("--sheet-slab: the light field has no slab " + requested + " (see --slabs)");
    return k;
  }
  const glm::dvec3 d(camera.target[0] - camera.eye[0], camera.target[1] - camera.eye[1],
                     camera.target[2] - camera.eye[2]);
  const int k = glm::length(d) > 0 ? field.find_slab(lf::slab_for_direction(d)) : -1;
  return k >= 0 ? k : 0;
}

void printSummary(const LightFieldRunInfo& info, const lf::LightFieldBakeOptions& o, const lf::LightFieldBake& b) {
  const lf::LightFieldBakeStats& st = b.stats;
  const lf::SlabGrid& g = b.field.grid;
  std::printf("%s: light field of %s on %s (mesh %d: %zu triangles), %zu slabs, camera %dx%d, image %dx%d, %s\n",
              info.object.c_str(), info.shader.c_str(), info.model.c_str(), info.meshResolution, info.triangles,
              b.field.slabs.size(), g.ns, g.nt, g.nu, g.nv, lf::to_string(b.field.value_format).c_str());
  const lf::AcquisitionSettings& a = o.acquisition;
  std::printf(
      "  acquisition: surface %dx%d, view %dx%d per face, %s, tolerance %.6g, points with bounds above %.4g shaded "
      "directly\n",
      a.surface_resolution, a.surface_resolution, a.view_resolution, a.view_resolution,
      a.arithmetic == sample::Arithmetic::Interval ? "ia" : "aa", a.tolerance[0], a.max_point_bound);
  std::printf("  %-4s %-5s %10s %12s %12s %9s %12s %9s %8s\n", "face", "side", "cells", "area samples", "evaluations",
              "leaves", "view-refined", "declined", "seconds");
  if (b.acquisition)
    for (const lf::FaceAcquisitionStats& f : b.acquisition->stats())
      std::printf("  %-4s %-5s %10llu %12llu %12llu %9llu %12llu %9llu %8.2f\n", lf::slab_name(f.face).c_str(),
                  f.front ? "front" : "back", static_cast<unsigned long long>(f.visible_cells),
                  static_cast<unsigned long long>(f.area_samples),
                  static_cast<unsigned long long>(f.sampler.shaderEvaluations),
                  static_cast<unsigned long long>(f.leaves), static_cast<unsigned long long>(f.view_refined_leaves),
                  static_cast<unsigned long long>(f.declined), f.sampler.seconds);
  std::printf(
      "  hierarchical: %.3f s in all: visibility %.3f s (%llu rays), acquisition %.3f s (%llu area samples, %llu "
      "shader "
      "evaluations over regions), resampling %.3f s (%llu rays, %llu hits, %llu shaded directly)\n",
      st.hierarchical_seconds(), st.visibility.seconds, static_cast<unsigned long long>(st.visibility.rays),
      st.acquisition_seconds, static_cast<unsigned long long>(st.area_samples),
      static_cast<unsigned long long>(st.acquisition_evaluations), st.resample.seconds,
      static_cast<unsigned long long>(st.resample.rays), static_cast<unsigned long long>(st.resample.hits),
      static_cast<unsigned long long>(st.direct_fallbacks));
  if (st.brute_force_run) {
    const lf::BruteForceComparison& c = st.comparison;
    std::printf("  brute force: %.3f s, %llu shader evaluations (point samples) for %llu sample rays\n",
                st.brute_force.seconds, static_cast<unsigned long long>(st.brute_force.source_evaluations),
                static_cast<unsigned long long>(st.brute_force.rays));
    std::printf(
        "  hierarchical against brute force over %llu covered samples: max |error| %.6g, mean %.6g, rms %.6g; "
        "bound R max %.6g, mean %.6g; samples outside their bound: %llu\n",
        static_cast<unsigned long long>(c.covered), c.max_abs_error, c.mean_abs_error, c.rms_error, c.max_bound,
        c.mean_bound, static_cast<unsigned long long>(c.outside_bound));
  }
  std::fflush(stdout);
}

}  // namespace

CLI::App* addLightFieldCommand(CLI::App& app, LightFieldOptions& o, int& exitCode) {
  CLI::App* cmd = app.add_subcommand(
      "lightfield", "Bake objects into light-field slabs (hierarchical AA acquisition over UV x view direction)");
  addObjectOptions(*cmd, {o.scene, o.model, o.shader, o.params, o.material, o.only, o.out});
  cmd->add_option("--surface-res", o.surfaceRes, "Acquisition cells along s and t (default 128)");
  cmd->add_option("--view-res", o.viewRes, "Acquisition cells along each view axis of a cube face (default 8)");
  cmd->add_option("--tol", o.tol, "Tolerance on each acquisition cell's bound width, x or r,g,b,a (default 1/64)");
  cmd->add_option("--arith", o.arith, "aa (affine, default) or ia (interval)");
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(CLI::Range(5, 32));
  cmd->add_option("--max-point-bound", o.maxPointBound,
                  "Shade a slab sample directly where the acquired bound exceeds this (default 0.125)");
  cmd->add_option("--camera-res", o.cameraRes, "Camera-plane samples per slab, N or NsxNt (default 16)");
  cmd->add_option("--image-res", o.imageRes, "Image-plane samples per slab, N or NuxNv (default 64)");
  cmd->add_option("--camera-distance", o.cameraDistance, "Image plane to camera plane (default: the box diagonal)");
  cmd->add_option("--slabs", o.slabs, "Slabs to build, comma list of +x,-x,+y,-y,+z,-z (default: all six)");
  cmd->add_option("--format", o.format, "Sample format: rgba16f (default) or rgba32f");
  cmd->add_option("--mesh-resolution", o.meshResolution,
                  "Quads per chart side when tessellating a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--no-brute-force", o.noBruteForce, "Skip brute-force shading of every sample (and the comparison)");
  cmd->add_flag("--no-interpolation-estimate", o.noInterpolationEstimate,
                "Skip the interpolation estimate G (stored as 0)");
  cmd->add_option("--sheet-slab", o.sheetSlab,
                  "Slab shown in contact_sheet.png (default: the one the scene camera looks through)");
  cmd->add_option("--threads", o.threads, "Worker threads of the acquisition (default: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o.quiet, "Less output");
  cmd->callback([&o, &exitCode] { exitCode = runLightField(o); });
  return cmd;
}

LightFieldJob lightFieldJob(const LightFieldOptions& o) {
  LightFieldJob s;
  if (o.surfaceRes < 1 || o.surfaceRes > 8192) bad("--surface-res: must be between 1 and 8192");
  if (o.viewRes < 1 || o.viewRes > 1024) bad("--view-res: must be between 1 and 1024");
  s.surfaceRes = o.surfaceRes;
  s.viewRes = o.viewRes;
  s.tolerance = parseTolerance("--tol", o.tol);
  if (o.arith != "aa" && o.arith != "ia") bad("--arith: expected aa or ia, got \"" + o.arith + "\"");
  s.arith = o.arith;
  s.symbols = o.symbols;
  if (!(o.maxPointBound > 0)) bad("--max-point-bound: must be > 0");
  s.maxPointBound = o.maxPointBound;
  s.cameraRes = parsePair("--camera-res", o.cameraRes, 2, 4096);
  s.imageRes = parsePair("--image-res", o.imageRes, 2, 16384);
  if (o.cameraDistance < 0 || !std::isfinite(o.cameraDistance)) bad("--camera-distance: must be >= 0");
  s.cameraDistance = o.cameraDistance;
  if (!lf::parse_value_format(o.format)) bad("--format: expected rgba16f or rgba32f, got \"" + o.format + "\"");
  s.format = o.format;
  if (!o.slabs.empty())
    for (const std::string& name : splitOn(o.slabs, ',')) {
      if (!parseSlab(name)) bad("--slabs: unknown slab \"" + name + "\" (known: +x,-x,+y,-y,+z,-z)");
      if (std::find(s.slabs.begin(), s.slabs.end(), name) != s.slabs.end())
        bad("--slabs: slab " + name + " given twice");
      s.slabs.push_back(name);
    }
  if (!o.sheetSlab.empty()) {
    if (!parseSlab(o.sheetSlab)) bad("--sheet-slab: unknown slab \"" + o.sheetSlab + "\"");
    if (!s.slabs.empty() && std::find(s.slabs.begin(), s.slabs.end(), o.sheetSlab) == s.slabs.end())
      bad("--sheet-slab: slab " + o.sheetSlab + " is not among --slabs");
  }
  s.sheetSlab = o.sheetSlab;
  s.meshResolution = o.meshResolution;
  s.interpolationEstimate = !o.noInterpolationEstimate;
  s.bruteForce = !o.noBruteForce;
  checkSettings(s);
  return s;
}

void runLightFieldJob(const Job& job, const LightFieldJob& s, const io::Scene& scene, const SceneObject& object,
                      const fs::path& sceneFolder, const RunSettings& run) {
  const auto start = std::chrono::steady_clock::now();
  // The mesh the slabs are cast against is the viewer's proxy (model.gltf).
  const surface::TriangleMesh mesh = object.surface->tessellate(s.meshResolution);
  lf::ShadingScene shading = lf::make_shading_scene(mesh, object.material, object.lights);
  shading.eye = object.eye;
  shading.ds = 1.0 / s.surfaceRes;
  shading.dt = 1.0 / s.surfaceRes;
  lf::LightFieldBakeOptions options = bakeOptions(s, run.threads);
  options.resample.source = {{"object", object.name},
                             {"material", object.materialName},
                             {"shader", object.material->shader_name()},
                             {"model", object.model}};
  if (!run.quiet) std::fprintf(stderr, "%s: baking the light field...\n", object.name.c_str());
  const lf::LightFieldBake result = lf::bake_light_field(shading, options);

  LightFieldRunInfo info;
  info.object = object.name;
  info.material = object.materialName;
  info.shader = object.material->shader_name();
  info.model = object.model;
  info.inputs = shaders::inputs_to_string(object.material->inputs());
  info.meshResolution = s.meshResolution;
  info.triangles = mesh.triangle_count();
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The object's folder is replaced whole: lightfield/ (and the glTF copy, unless the object's
  // texture job writes it) new, the rest kept.
  std::vector<std::string> replaced = {"lightfield"};
  if (s.writesModel) replaced.insert(replaced.end(), {"model.gltf", "model.bin"});
  io::StagedFolder stage(sceneFolder / object.name, replaced);
  const fs::path objectFolder = stage.path();
  fs::create_directories(objectFolder / "lightfield");
  writeLightFieldOutputs(objectFolder / "lightfield", info, options, result,
                         sheetSlab(result.field, scene.camera, s.sheetSlab));
  io::writeJsonAtomically(objectFolder / "lightfield" / "job.json", jobJson(job));
  if (s.writesModel) {
    surface::GltfWriteOptions go;
    if (fs::exists(objectFolder / "texture" / "preview.png")) go.base_color_uri = "texture/preview.png";
    go.unlit = true;
    go.double_sided = true;
    go.name = object.materialName;
    surface::write_gltf(mesh, (objectFolder / "model.gltf").string(), go);
  }
  stage.commit();
  printSummary(info, options, result);
  std::printf("  %.2f s in all\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::fflush(stdout);
}

int runLightField(const LightFieldOptions& o) {
  Plan plan;
  const int rc = withExitCode([&] {
    plan.scene = commandScene(o.scene, {o.model, o.shader, o.material, o.params});
    plan.out = o.out;
    plan.keepOtherObjects = true;  // other objects and this one's texture stay
    const LightFieldJob settings = lightFieldJob(o);
    for (const io::Model* model : selectModels(plan.scene, o.only)) {
      makeSceneObject(plan.scene, *model);  // checks the shader, its parameters and the surface
      plan.jobs.push_back(planJob(plan.scene, *model, o.out, settings));
    }
  });
  if (rc != 0) return rc;
  return runPlan(plan, {o.threads, o.quiet});
}

}  // namespace bake
