#include "auto_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "auto_resolution.hpp"
#include "command_args.hpp"
#include "io/json_io.hpp"
#include "io/scene.hpp"
#include "scene_object.hpp"
#include "shaders/shader.hpp"
#include "lightfield_command.hpp"
#include "svbrdf_command.hpp"
#include "texture_command.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

// What one object gets.
struct Plan {
  SceneObject object;
  std::array<std::int64_t, 2> requested{256, 256};   // the scene's (or default) resolution
  std::array<std::int64_t, 2> resolution{256, 256};  // after the cap
  ResolutionCap cap;
  DirectionAnalysis view, light;
};

std::string resolutionText(const std::array<std::int64_t, 2>& r) {
  return std::to_string(r[0]) + "x" + std::to_string(r[1]);
}

// A product that was needed: built through its own command's code (`bake lightfield`,
// `bake svbrdf`), with the auto command's settings, or left out on request.
struct ProductBuild {
  bool built = false;
  std::string note;
  int exitCode = 0;
};

ProductBuild buildLightField(const Plan& p, const AutoOptions& o) {
  if (o.noLightField) return {false, "not built: --no-lightfield"};
  LightFieldOptions l;
  l.scene = o.scene;
  l.only = {p.object.name};
  l.surfaceRes = o.lightField.surfaceRes;
  l.viewRes = o.lightField.viewRes;
  l.cameraRes = o.lightField.cameraRes;
  l.imageRes = o.lightField.imageRes;
  l.meshResolution = o.lightField.meshResolution;
  if (o.tol) l.tol = *o.tol;
  if (o.arith && *o.arith == "ia") l.arith = "ia";  // point sampling has no light-field acquisition: AA
  l.symbols = std::max(o.symbols, 5);
  l.threads = o.threads;
  l.noBruteForce = true;  // the comparison with brute force is `bake lightfield`'s diagnostic, not a product
  l.out = o.out;
  l.quiet = o.quiet;
  const int rc = runLightField(l);
  if (rc != 0) return {false, "failed: `bake lightfield` exited with " + std::to_string(rc), rc};
  return {true, "built: " + p.object.name + "/lightfield/lightfield.sblf (camera plane " + l.cameraRes +
                    ", image plane " + l.imageRes + ")"};
}

ProductBuild buildSvbrdf(const Plan& p, const AutoOptions& o) {
  if (o.noSvbrdf) return {false, "not built: --no-svbrdf"};
  SvbrdfOptions b;
  b.scene = o.scene;
  b.only = {p.object.name};
  // The maps need no more texels than the texture the camera resolves.
  const std::int64_t w = std::min<std::int64_t>(o.svbrdfRes, p.resolution[0]);
  const std::int64_t h = std::min<std::int64_t>(o.svbrdfRes, p.resolution[1]);
  b.res = resolutionText({w, h});
  b.threads = o.threads;
  b.out = o.out;
  b.quiet = o.quiet;
  const int rc = runSvbrdf(b);
  if (rc != 0) return {false, "failed: `bake svbrdf` exited with " + std::to_string(rc), rc};
  return {true, "built: " + p.object.name + "/svbrdf/ (" + *b.res + " parameter maps)"};
}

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

// The decisions of one object as JSON (stats.json "auto" and auto.json), with the products built.
io::OrderedJson planJson(const Plan& p, const AutoOptions& o, const ProductBuild& lf, const ProductBuild& brdf,
                         const io::OrderedJson* textureStats) {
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
  if (textureStats && textureStats->contains("texels")) {
    const auto& t = (*textureStats)["texels"];
    skipped.push_back({{"what", "texels outside the UV charts"},
                       {"count", t["total"].get<std::int64_t>() - t["in_charts"].get<std::int64_t>()},
                       {"why", "no surface there: the sampler's chart mask never evaluates them"}});
  }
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

CLI::App* addAutoCommand(CLI::App& app, AutoOptions& o, int& exitCode) {
  CLI::App* cmd = app.add_subcommand(
      "auto",
      "Bake what each object of a scene needs: the texture always, a light field only for view-dependent "
      "materials, a BRDF fit only for light-dependent ones, at the resolution the closest camera resolves");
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
  cmd->callback([&o, &exitCode] { exitCode = runAuto(o); });
  return cmd;
}

int runAuto(const AutoOptions& o) {
  std::vector<Plan> plans;
  io::Scene scene;
  fs::path sceneFolder;
  // 1. Read and check everything, and decide, before anything is written.
  try {
    scene = io::readScene(o.scene);
    for (const io::Model* model : selectModels(scene, o.only)) {
      const io::Model& m = *model;
      Plan p{makeSceneObject(scene, m), {}, {}, {}, {}, {}};
      const io::BakeSettings b = m.bake.over(scene.bake);
      if (b.resolution) p.requested = *b.resolution;
      plans.push_back(std::move(p));
    }
    sceneFolder = fs::path(o.out) / scene.name;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "bake: error: %s\n", e.what());
    return 2;
  }

  DirectionAnalysisSettings analysis = o.analysis;
  analysis.symbols = o.symbols;
  analysis.threads = o.threads;
  for (Plan& p : plans) {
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
    std::fflush(stdout);
  }

  // 2. Bake: the texture of every object through `bake texture`'s code, then the other products.
  io::OrderedJson all;
  all["format"] = "shadebake-auto";
  all["version"] = 1;
  all["scene"] = scene.name;
  all["objects"] = io::OrderedJson::array();
  for (const Plan& p : plans) {
    TextureOptions t;
    t.scene = o.scene;
    t.only = {p.object.name};
    t.res = resolutionText(p.resolution);
    t.tol = o.tol;
    t.arith = o.arith;
    t.threads = o.threads;
    t.symbols = o.symbols;
    t.out = o.out;
    t.quiet = o.quiet;
    t.keepUnbounded = o.keepUnbounded;
    const int rc = runTexture(t);
    if (rc != 0) return rc;
    const bool needLf = p.view.verdict != Verdict::Independent, needBrdf = p.light.verdict != Verdict::Independent;
    const ProductBuild lf = needLf ? buildLightField(p, o) : ProductBuild{};
    if (lf.exitCode != 0) return lf.exitCode;
    const ProductBuild brdf = needBrdf ? buildSvbrdf(p, o) : ProductBuild{};
    if (brdf.exitCode != 0) return brdf.exitCode;
    std::printf("%s: products\n", p.object.name.c_str());
    printDecision("lightfield", needLf, p.view.reason, &lf);
    printDecision("svbrdf", needBrdf, p.light.reason, &brdf);
    try {
      // The texture's statistics gain the decisions (stats.json "auto", and its "skipped" list).
      const fs::path statsPath = sceneFolder / p.object.name / "texture" / "stats.json";
      std::ifstream in(statsPath);
      io::OrderedJson stats = io::OrderedJson::parse(in);  // keeps the file's key order
      const io::OrderedJson decisions = planJson(p, o, lf, brdf, &stats);
      for (const auto& s : decisions["skipped"])
        if (!s.contains("count")) stats["skipped"].push_back(s);  // chart texels are there already
      stats["auto"] = decisions;
      io::writeJsonAtomically(statsPath, stats);
      all["objects"].push_back(decisions);
      for (const auto& s : decisions["skipped"])
        std::printf(
            "  skipped %s%s\n", s["what"].get<std::string>().c_str(),
            s.contains("count") ? (": " + std::to_string(s["count"].get<std::int64_t>()) + " texels").c_str() : "");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bake: error: %s\n", e.what());
      return 1;
    }
  }
  try {
    io::writeJsonAtomically(sceneFolder / "auto.json", all);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bake: error: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", (sceneFolder / "auto.json").string().c_str());
  return 0;
}

}  // namespace bake
