#include "cmd/auto_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "auto/auto_resolution.hpp"
#include "cmd/command_args.hpp"
#include "io/json_io.hpp"
#include "io/scene.hpp"
#include "scene/scene_object.hpp"
#include "shaders/shader.hpp"
#include "jobs/texture_job.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

// What one object gets, and why.
struct ObjectDecisions {
  SceneObject object;
  std::array<std::int64_t, 2> requested{256, 256};   // the scene's (or default) resolution
  std::array<std::int64_t, 2> resolution{256, 256};  // after the cap
  ResolutionCap cap;
  DirectionAnalysis view, light;
};

std::string resolutionText(const std::array<std::int64_t, 2>& r) {
  return std::to_string(r[0]) + "x" + std::to_string(r[1]);
}

// Whether a needed product is planned, and what the decisions say about it.
struct ProductBuild {
  bool built = false;
  std::string note;
};

io::OrderedJson analysisJson(const DirectionAnalysis& a, const DirectionAnalysisSettings& s, bool declared) {
  io::OrderedJson j;
  j["verdict"] = verdictName(a.verdict);
  j["reason"] = a.reason;
  if (!a.witness.empty()) j["witness"] = a.witness;
  j["shader_declares_input"] = declared;
  j["area_samples"] = a.areaSamples;
  j["point_samples"] = a.pointSamples;
  j["proven_leaves"] = a.provenLeaves;
  j["unproven_leaves"] = a.unprovenLeaves;
  j["unproven_fraction"] = a.unprovenFraction;
  j["budget_exhausted"] = a.budgetExhausted;
  j["min_elevation_deg"] = s.minElevationDeg;
  j["seconds"] = a.seconds;
  return j;
}

// The decisions of one object as JSON (stats.json "auto" and auto.json), with the products planned
// (the texture job adds the count of texels outside the charts).
io::OrderedJson planJson(const ObjectDecisions& p, const AutoOptions& o, const ProductBuild& lf,
                         const ProductBuild& brdf) {
  const shaders::Inputs inputs = p.object.material->inputs();
  io::OrderedJson j;
  j["object"] = p.object.name;
  j["material"] = p.object.materialName;
  j["shader"] = p.object.material->shader_name();
  j["shader_inputs"] = shaders::inputs_to_string(inputs);
  io::OrderedJson texture;
  texture["built"] = true;
  texture["requested_resolution"] = {p.requested[0], p.requested[1]};
  texture["resolution"] = {p.resolution[0], p.resolution[1]};
  io::OrderedJson cap;
  cap["applies"] = p.cap.applies && !o.noCap;
  cap["reason"] = o.noCap ? "--no-cap" : p.cap.reason;
  cap["closest_distance"] = p.cap.closestDistance;
  cap["pixel_size"] = p.cap.pixelSize;
  cap["world_per_s"] = p.cap.worldPerS;
  cap["world_per_t"] = p.cap.worldPerT;
  if (p.cap.applies) cap["resolvable"] = {p.cap.width, p.cap.height};
  texture["cap"] = cap;
  io::OrderedJson products;
  products["texture"] = texture;
  const bool needLf = p.view.verdict != Verdict::Independent, needBrdf = p.light.verdict != Verdict::Independent;
  products["lightfield"] = {{"needed", needLf},
                            {"built", lf.built},
                            {"note", needLf ? lf.note : "skipped"},
                            {"analysis", analysisJson(p.view, o.analysis, (inputs & shaders::kView) != 0)}};
  products["svbrdf"] = {{"needed", needBrdf},
                        {"built", brdf.built},
                        {"note", needBrdf ? brdf.note : "skipped"},
                        {"analysis", analysisJson(p.light, o.analysis, (inputs & shaders::kLights) != 0)}};
  j["products"] = products;
  io::OrderedJson skipped = io::OrderedJson::array();
  if (!needLf) skipped.push_back({{"what", "light field"}, {"why", p.view.reason}});
  if (!needBrdf) skipped.push_back({{"what", "BRDF fit"}, {"why", p.light.reason}});
  if (p.resolution != p.requested)
    skipped.push_back({{"what", "texture levels finer than " + resolutionText(p.resolution) + " (asked " +
                                    resolutionText(p.requested) + ")"},
                       {"why", p.cap.reason}});
  j["skipped"] = skipped;
  return j;
}

void printDecision(const char* product, bool needed, const std::string& reason, const ProductBuild* build) {
  if (!needed) {
    std::printf("  %-10s skipped: %s\n", product, reason.c_str());
  } else {
    std::printf("  %-10s needed: %s\n", product, reason.c_str());
    if (build) std::printf("  %-10s %s\n", "", build->note.c_str());
  }
}

}  // namespace

void addAutoOptions(CLI::App* cmd, AutoOptions& o) {
  cmd->add_option("scene", o.scene, "Scene file (assets/scenes/*.json)")->required();
  cmd->add_option("--out", o.out, "Output folder (default out); writes <out>/<scene>/...");
  cmd->add_option("--only", o.only, "Bake only these objects of the scene (repeatable)")->allow_extra_args(false);
  cmd->add_option(
      "--tol", o.tol,
      "Tolerance on each texel's value (its bound on the box-filtered mean), x or r,g,b,a (default: the scene's)");
  cmd->add_option("--arith", o.arith, "aa, ia or ps for the texture (default: the scene's)");
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(CLI::Range(2, 32));
  cmd->add_option("--min-elevation", o.analysis.minElevationDeg,
                  "Directions closer than this to the tangent plane are not analysed (degrees, default 10)")
      ->check(CLI::Range(0.5, 45.0));
  cmd->add_option("--analysis-budget", o.analysis.maxAreaSamples,
                  "Most affine samples the proof of independence may take per object and direction (default 400000)")
      ->check(CLI::Range(std::uint64_t{64}, std::uint64_t{1} << 40));
  cmd->add_flag("--no-lightfield", o.noLightField, "Build no light field, even for view-dependent materials");
  cmd->add_flag("--no-svbrdf", o.noSvbrdf, "Fit no BRDF maps, even for light-dependent materials");
  cmd->add_option("--lightfield-camera-res", o.lightField.cameraRes,
                  "Light field: camera-plane samples N or NsxNt (default 16)");
  cmd->add_option("--lightfield-image-res", o.lightField.imageRes,
                  "Light field: image-plane samples N or NuxNv (default 64)");
  cmd->add_option("--lightfield-surface-res", o.lightField.surfaceRes,
                  "Light field: acquisition cells along s and t (default 32)")
      ->check(CLI::Range(1, 8192));
  cmd->add_option("--lightfield-view-res", o.lightField.viewRes,
                  "Light field: acquisition cells per view axis of a cube face (default 4)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--lightfield-mesh-resolution", o.lightField.meshResolution,
                  "Light field: quads per chart side when tessellating a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--svbrdf-res", o.svbrdfRes,
                  "BRDF maps: at most this many texels along each side (default 128, never more than the texture)")
      ->check(CLI::Range(1, 8192));
  cmd->add_flag("--no-cap", o.noCap, "Bake at the scene's resolution even where the camera cannot resolve it");
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->add_flag("--keep-unbounded", o.keepUnbounded,
                "Write textures even when texels have unbounded or non-finite bounds (counted in stats.json)");
}

CLI::App* addAutoCommand(CLI::App& app, AutoOptions& o, int& exitCode) {
  CLI::App* cmd = app.add_subcommand(
      "auto",
      "Bake what each object of a scene needs: the texture always, a light field only for view-dependent "
      "materials, a BRDF fit only for light-dependent ones, at the resolution the closest camera resolves");
  addAutoOptions(cmd, o);
  cmd->callback([&o, &exitCode] { exitCode = runAuto(o); });
  return cmd;
}

bake::Plan planAuto(const AutoOptions& o) {
  bake::Plan plan;
  std::vector<ObjectDecisions> objects;
  // 1. Read and check everything, and decide, before anything is written.
  plan.scene = io::readScene(o.scene);
  plan.out = o.out;
  plan.keepOtherObjects = !o.only.empty();
  plan.fromAuto = true;
  const io::Scene& scene = plan.scene;
  std::vector<const io::Model*> models = selectModels(scene, o.only);
  for (const io::Model* m : models) {
    ObjectDecisions p{makeSceneObject(scene, *m), {}, {}, {}, {}, {}};
    const io::BakeSettings b = m->bake.over(scene.bake);
    if (b.resolution) p.requested = *b.resolution;
    objects.push_back(std::move(p));
  }
  io::BakeSettings autoLayer;  // the command line's settings of the texture
  if (o.tol) autoLayer.tolerance = parseTolerance("--tol", *o.tol);
  if (o.arith) {
    if (*o.arith != "aa" && *o.arith != "ia" && *o.arith != "ps")
      badArgument("--arith: expected aa, ia or ps, got \"" + *o.arith + "\"");
    autoLayer.arith = *o.arith;
  }
  LightFieldJob lightField;  // the light fields' settings, the same for every object
  lightField.surfaceRes = o.lightField.surfaceRes;
  lightField.viewRes = o.lightField.viewRes;
  const auto cam = parseSize("--lightfield-camera-res", o.lightField.cameraRes, 2, 4096);
  const auto img = parseSize("--lightfield-image-res", o.lightField.imageRes, 2, 16384);
  lightField.cameraRes = {static_cast<int>(cam[0]), static_cast<int>(cam[1])};
  lightField.imageRes = {static_cast<int>(img[0]), static_cast<int>(img[1])};
  lightField.meshResolution = o.lightField.meshResolution;
  if (autoLayer.tolerance) lightField.tolerance = *autoLayer.tolerance;
  if (o.arith && *o.arith == "ia") lightField.arith = "ia";  // point sampling has no light-field acquisition: AA
  lightField.symbols = std::max(o.symbols, 5);
  lightField.bruteForce = false;   // the comparison with brute force is `bake lightfield`'s diagnostic
  lightField.writesModel = false;  // the texture job writes the proxy, at the light field's mesh resolution
  checkSettings(lightField);

  DirectionAnalysisSettings analysis = o.analysis;
  analysis.symbols = o.symbols;
  analysis.threads = o.threads;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    ObjectDecisions& p = objects[k];
    const io::Model& model = *models[k];
    p.view = analyseDirectionDependence(p.object, aa::Group::View, analysis);
    p.light = analyseDirectionDependence(p.object, aa::Group::Light, analysis);
    p.cap = resolutionCap(p.object, scene.camera);
    p.resolution = p.requested;
    if (p.cap.applies && !o.noCap) {
      p.resolution[0] = std::min(p.resolution[0], p.cap.width);
      p.resolution[1] = std::min(p.resolution[1], p.cap.height);
    }
    const shaders::Inputs inputs = p.object.material->inputs();
    std::printf("%s (%s, shader %s, declared inputs %s):\n", p.object.name.c_str(), p.object.materialName.c_str(),
                p.object.material->shader_name().c_str(), shaders::inputs_to_string(inputs).c_str());
    if (p.view.verdict == Verdict::Dependent && !(inputs & shaders::kView))
      std::fprintf(stderr, "bake: warning: %s: shader %s declares no view input but depends on the view (%s)\n",
                   p.object.name.c_str(), p.object.material->shader_name().c_str(), p.view.witness.c_str());
    if (p.light.verdict == Verdict::Dependent && !(inputs & shaders::kLights))
      std::fprintf(stderr, "bake: warning: %s: shader %s declares no light input but depends on the light (%s)\n",
                   p.object.name.c_str(), p.object.material->shader_name().c_str(), p.light.witness.c_str());
    std::printf("  %-10s %s (%s)\n", "texture", resolutionText(p.resolution).c_str(),
                p.resolution != p.requested
                    ? ("capped from " + resolutionText(p.requested) + ": " + p.cap.reason).c_str()
                : o.noCap ? "--no-cap"
                          : p.cap.reason.c_str());

    // 2. The jobs: the texture always, then the products the object needs.
    const bool needLf = p.view.verdict != Verdict::Independent, needBrdf = p.light.verdict != Verdict::Independent;
    ProductBuild lf, brdf;
    if (needLf) {
      lf = o.noLightField
               ? ProductBuild{false, "not built: --no-lightfield"}
               : ProductBuild{true, "built: " + p.object.name + "/lightfield/lightfield.sblf (camera plane " +
                                        o.lightField.cameraRes + ", image plane " + o.lightField.imageRes + ")"};
    }
    SvbrdfJob svbrdf;
    // The maps need no more texels than the texture the camera resolves.
    svbrdf.width = static_cast<int>(std::min<std::int64_t>(o.svbrdfRes, p.resolution[0]));
    svbrdf.height = static_cast<int>(std::min<std::int64_t>(o.svbrdfRes, p.resolution[1]));
    const io::BakeSettings layers = model.bake.over(scene.bake);
    svbrdf.dilate = layers.dilate ? static_cast<int>(*layers.dilate) : 4;
    if (needBrdf) {
      brdf = o.noSvbrdf ? ProductBuild{false, "not built: --no-svbrdf"}
                        : ProductBuild{true, "built: " + p.object.name + "/svbrdf/ (" +
                                                 resolutionText({svbrdf.width, svbrdf.height}) + " parameter maps)"};
    }
    io::BakeSettings textureLayer = autoLayer;
    textureLayer.resolution = p.resolution;
    TextureJob texture = textureJob(textureLayer.over(layers));
    texture.symbols = o.symbols;
    texture.keepUnbounded = o.keepUnbounded;
    if (lf.built) texture.meshResolution = lightField.meshResolution;  // model.gltf is the light field's proxy
    checkSettings(texture);
    const io::OrderedJson decisions = planJson(p, o, lf, brdf);
    Job textureJob = planJob(scene, model, o.out, texture);
    textureJob.decisions = decisions;
    plan.jobs.push_back(std::move(textureJob));
    if (lf.built) plan.jobs.push_back(planJob(scene, model, o.out, lightField));
    if (brdf.built) {
      checkSettings(svbrdf);
      plan.jobs.push_back(planJob(scene, model, o.out, svbrdf));
    }
    printDecision("lightfield", needLf, p.view.reason, &lf);
    printDecision("svbrdf", needBrdf, p.light.reason, &brdf);
    for (const auto& s : decisions["skipped"]) std::printf("  skipped %s\n", s["what"].get<std::string>().c_str());
    std::fflush(stdout);
  }
  return plan;
}

int runAuto(const AutoOptions& o) {
  bake::Plan plan;
  const int rc = withExitCode([&] { plan = planAuto(o); });
  if (rc != 0) return rc;
  return runPlan(plan, {o.threads, o.quiet});
}

}  // namespace bake
