#include "cmd/auto_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "auto/auto_resolution.hpp"
#include "auto/lightfield_resolution.hpp"
#include "cmd/command_args.hpp"
#include "io/json_io.hpp"
#include "io/scene.hpp"
#include "scene/bake_object.hpp"
#include "shaders/shader.hpp"
#include "jobs/texture_job.hpp"
#include "lightfield/container.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

// What one object gets, and why.
struct ObjectDecisions {
  BakeObject object;
  std::array<std::int64_t, 2> requested{256, 256};   // the scene's (or default) resolution
  std::array<std::int64_t, 2> resolution{256, 256};  // after the cap
  ResolutionCap cap;
  LightFieldResolution light_field;  // when a light field is planned
  DirectionAnalysis view, light;
};

std::string resolution_text(const std::array<std::int64_t, 2>& r) {
  return std::to_string(r[0]) + "x" + std::to_string(r[1]);
}

// Whether a needed product is planned, and what the decisions say about it.
struct ProductBuild {
  bool planned = false;
  std::string note;
};

io::OrderedJson analysis_json(const DirectionAnalysis& a, const DirectionAnalysisSettings& s, bool declared) {
  io::OrderedJson j;
  j["verdict"] = verdict_name(a.verdict);
  j["reason"] = a.reason;
  if (!a.witness.empty()) j["witness"] = a.witness;
  j["shader_declares_input"] = declared;
  j["area_samples"] = a.area_samples;
  j["point_samples"] = a.point_samples;
  j["proven_leaves"] = a.proven_leaves;
  j["unproven_leaves"] = a.unproven_leaves;
  j["unproven_fraction"] = a.unproven_fraction;
  j["budget_exhausted"] = a.budget_exhausted;
  j["min_elevation_deg"] = s.min_elevation_deg;
  j["seconds"] = a.seconds;
  return j;
}

// The decisions of one object as JSON (stats.json "auto" and auto.json), with the products planned
// (the texture job adds the count of texels outside the charts).
io::OrderedJson plan_json(const ObjectDecisions& p, const AutoOptions& o, const ProductBuild& lf,
                          const ProductBuild& brdf) {
  const shaders::Inputs inputs = p.object.material->inputs();
  io::OrderedJson j;
  j["object"] = p.object.name;
  j["material"] = p.object.material_name;
  j["shader"] = p.object.material->shader_name();
  j["shader_inputs"] = shaders::inputs_to_string(inputs);
  io::OrderedJson texture;
  texture["planned"] = true;
  texture["requested_resolution"] = {p.requested[0], p.requested[1]};
  texture["resolution"] = {p.resolution[0], p.resolution[1]};
  io::OrderedJson cap;
  cap["applies"] = p.cap.applies && !o.no_cap;
  cap["reason"] = o.no_cap ? "--no-cap" : p.cap.reason;
  cap["closest_distance"] = p.cap.closest_distance;
  cap["pixel_size"] = p.cap.pixel_size;
  cap["world_per_s"] = p.cap.world_per_s;
  cap["world_per_t"] = p.cap.world_per_t;
  if (p.cap.applies) cap["resolvable"] = {p.cap.width, p.cap.height};
  texture["cap"] = cap;
  io::OrderedJson products;
  products["texture"] = texture;
  const bool need_lf = p.view.verdict != Verdict::Independent, need_brdf = p.light.verdict != Verdict::Independent;
  products["lightfield"] = {{"needed", need_lf},
                            {"planned", lf.planned},
                            {"note", need_lf ? lf.note : "skipped"},
                            {"analysis", analysis_json(p.view, o.analysis, (inputs & shaders::kView) != 0)}};
  if (lf.planned) {
    const LightFieldResolution& r = p.light_field;
    products["lightfield"]["arith"] = o.light_field.arith;
    products["lightfield"]["camera_resolution"] = {r.camera[0], r.camera[1]};
    products["lightfield"]["image_resolution"] = {r.image[0], r.image[1]};
    products["lightfield"]["resolvable_image_resolution"] = r.resolvable;
    products["lightfield"]["gpu_bytes"] = r.gpu_bytes;
    products["lightfield"]["budget_bytes"] = std::uint64_t(o.light_field.budget_mib * double(1 << 20));
    products["lightfield"]["budget_binds"] = r.budget_binds;
    products["lightfield"]["resolution_reason"] = r.reason;
  }
  products["svbrdf"] = {{"needed", need_brdf},
                        {"planned", brdf.planned},
                        {"note", need_brdf ? brdf.note : "skipped"},
                        {"analysis", analysis_json(p.light, o.analysis, (inputs & shaders::kLights) != 0)}};
  j["products"] = products;
  io::OrderedJson skipped = io::OrderedJson::array();
  if (!need_lf) skipped.push_back({{"what", "light field"}, {"why", p.view.reason}});
  if (!need_brdf) skipped.push_back({{"what", "BRDF fit"}, {"why", p.light.reason}});
  if (p.resolution != p.requested)
    skipped.push_back({{"what", "texture levels finer than " + resolution_text(p.resolution) + " (asked " +
                                    resolution_text(p.requested) + ")"},
                       {"why", p.cap.reason}});
  j["skipped"] = skipped;
  return j;
}

void print_decision(const char* product, bool needed, const std::string& reason, const ProductBuild& build) {
  if (!needed) {
    std::printf("  %-10s skipped: %s\n", product, reason.c_str());
  } else {
    std::printf("  %-10s needed: %s\n", product, reason.c_str());
    std::printf("  %-10s %s\n", "", build.note.c_str());
  }
}

}  // namespace

void add_auto_options(CLI::App* cmd, AutoOptions& o) {
  cmd->add_option("scene", o.scene, "Scene file (assets/scenes/*.json)")->required();
  cmd->add_option("--out", o.out, "Output folder (default out); writes <out>/<scene>/...");
  cmd->add_option("--only", o.only, "Bake only these objects of the scene (repeatable)")->allow_extra_args(false);
  cmd->add_option(
      "--tol", o.tol,
      "Tolerance on each texel's value (its bound on the box-filtered mean), x or r,g,b,a (default: the scene's)");
  cmd->add_option("--arith", o.arith, "aa, ia or ps for the texture (default: the scene's)");
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(range_of(kSymbolsRange));
  cmd->add_option("--min-elevation", o.analysis.min_elevation_deg,
                  "Directions closer than this to the tangent plane are not analysed (degrees, default 10)")
      ->check(CLI::Range(0.5, 45.0));
  cmd->add_option("--analysis-budget", o.analysis.max_area_samples,
                  "Most affine samples the proof of independence may take per object and direction (default 400000)")
      ->check(CLI::Range(std::uint64_t{64}, std::uint64_t{1} << 40));
  cmd->add_flag("--no-lightfield", o.no_light_field, "Build no light field, even for view-dependent materials");
  cmd->add_flag("--no-svbrdf", o.no_svbrdf, "Fit no BRDF maps, even for light-dependent materials");
  cmd->add_option("--lightfield-arith", o.light_field.arith,
                  "Light field: ps (every slab sample shaded directly, default), aa or ia (the hierarchical "
                  "acquisition)");
  cmd->add_option("--lightfield-camera-res", o.light_field.camera_res,
                  "Light field: camera-plane samples N or NsxNt (default 16; the budget may halve it, down to 8)");
  cmd->add_option("--lightfield-image-res", o.light_field.image_res,
                  "Light field: image-plane samples N or NuxNv, or auto (default: one per pixel of the closest "
                  "camera, within the budget)");
  cmd->add_option("--lightfield-budget", o.light_field.budget_mib,
                  "Light field: most MiB of values and depths on the GPU per object (default 32)")
      ->check(CLI::Range(1.0, 65536.0));
  cmd->add_option("--lightfield-format", o.light_field.format,
                  "Light field: bc (block-compressed as the GPU decodes it, default), rgba16f or rgba32f");
  cmd->add_option("--lightfield-surface-res", o.light_field.surface_res,
                  "Light field: acquisition cells along s and t (default 32)")
      ->check(CLI::Range(1, 8192));
  cmd->add_option("--lightfield-view-res", o.light_field.view_res,
                  "Light field: acquisition cells per view axis of a cube face (default 4)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--lightfield-mesh-resolution", o.light_field.mesh_resolution,
                  "Light field: quads per chart side when tessellating a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--svbrdf-res", o.svbrdf_res,
                  "BRDF maps: at most this many texels along each side (default 128, never more than the texture)")
      ->check(CLI::Range(1, 8192));
  cmd->add_flag("--no-cap", o.no_cap, "Bake at the scene's resolution even where the camera cannot resolve it");
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->add_flag("--keep-unbounded", o.keep_unbounded,
                "Write textures even when texels have unbounded or non-finite bounds (counted in stats.json)");
}

CLI::App* add_auto_command(CLI::App& app, AutoOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "auto",
      "Bake what each object of a scene needs: the texture always, a light field only for view-dependent "
      "materials, a BRDF fit only for light-dependent ones, at the resolution the closest camera resolves");
  add_auto_options(cmd, o);
  cmd->callback([&o, &exit_code] { exit_code = run_auto(o); });
  return cmd;
}

bake::Plan plan_auto(const AutoOptions& o) {
  bake::Plan plan;
  std::vector<ObjectDecisions> objects;
  // 1. Read and check everything, and decide, before anything is written.
  plan.scene = io::read_scene(o.scene);
  plan.out = o.out;
  plan.keep_other_objects = !o.only.empty();
  plan.from_auto = true;
  const io::Scene& scene = plan.scene;
  std::vector<const io::Model*> models = select_models(scene, o.only);
  for (const io::Model* m : models) {
    ObjectDecisions p{make_bake_object(scene, *m), {}, {}, {}, {}, {}, {}};
    const io::BakeSettings b = m->bake.over(scene.bake);
    if (b.resolution) p.requested = *b.resolution;
    objects.push_back(std::move(p));
  }
  io::BakeSettings auto_layer;  // the command line's settings of the texture
  if (o.tol) auto_layer.tolerance = parse_tolerance("--tol", *o.tol);
  if (o.arith) {
    if (*o.arith != "aa" && *o.arith != "ia" && *o.arith != "ps")
      bad_argument("--arith: expected aa, ia or ps, got \"" + *o.arith + "\"");
    auto_layer.arith = *o.arith;
  }
  LightFieldJob light_field;  // the light fields' settings; the resolutions are each object's
  if (o.light_field.arith != "ps" && o.light_field.arith != "aa" && o.light_field.arith != "ia")
    bad_argument("--lightfield-arith: expected ps, aa or ia, got \"" + o.light_field.arith + "\"");
  light_field.arith = o.light_field.arith;
  light_field.surface_res = o.light_field.surface_res;
  light_field.view_res = o.light_field.view_res;
  LightFieldResolutionSettings lf_resolution;
  const auto cam = parse_size("--lightfield-camera-res", o.light_field.camera_res, 2, 4096);
  lf_resolution.camera = {static_cast<int>(cam[0]), static_cast<int>(cam[1])};
  lf_resolution.min_camera = std::min({8, lf_resolution.camera[0], lf_resolution.camera[1]});
  if (o.light_field.image_res != "auto") {
    const auto img = parse_size("--lightfield-image-res", o.light_field.image_res, 2, 16384);
    lf_resolution.image = {static_cast<int>(img[0]), static_cast<int>(img[1])};
  }
  lf_resolution.budget_bytes = std::uint64_t(o.light_field.budget_mib * double(1 << 20));
  if (o.light_field.format != "bc" && o.light_field.format != "rgba16f" && o.light_field.format != "rgba32f")
    bad_argument("--lightfield-format: expected bc, rgba16f or rgba32f, got \"" + o.light_field.format + "\"");
  light_field.format = o.light_field.format;
  // Block compression picks BC1 or BC3 after the acquisition: the budget counts BC3's 12 bits.
  lf_resolution.sample_bits =
      lightfield::gpu_bits_per_sample(light_field.format == "bc" ? lightfield::ValueFormat::Bc3Srgb
                                                                 : *lightfield::parse_value_format(light_field.format));
  lf_resolution.image_multiple = light_field.format == "bc" ? 4 : 1;
  lf_resolution.slabs = 6;
  lf_resolution.mesh_resolution = o.light_field.mesh_resolution;
  light_field.mesh_resolution = o.light_field.mesh_resolution;
  if (auto_layer.tolerance) light_field.tolerance = *auto_layer.tolerance;
  light_field.symbols = std::max(o.symbols, 5);
  light_field.brute_force = false;   // the comparison with brute force is `bake lightfield`'s diagnostic
  light_field.writes_model = false;  // the texture job writes the proxy, at the light field's mesh resolution
  check_settings(light_field);

  DirectionAnalysisSettings analysis = o.analysis;
  analysis.symbols = o.symbols;
  analysis.threads = o.threads;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    ObjectDecisions& p = objects[k];
    const io::Model& model = *models[k];
    p.view = analyse_direction_dependence(p.object, aa::Group::View, analysis);
    p.light = analyse_direction_dependence(p.object, aa::Group::Light, analysis);
    p.cap = resolution_cap(p.object, scene.camera);
    p.resolution = p.requested;
    if (p.cap.applies && !o.no_cap) {
      p.resolution[0] = std::min(p.resolution[0], p.cap.width);
      p.resolution[1] = std::min(p.resolution[1], p.cap.height);
    }
    const shaders::Inputs inputs = p.object.material->inputs();
    std::printf("%s (%s, shader %s, declared inputs %s):\n", p.object.name.c_str(), p.object.material_name.c_str(),
                p.object.material->shader_name().c_str(), shaders::inputs_to_string(inputs).c_str());
    if (p.view.verdict == Verdict::Dependent && !(inputs & shaders::kView))
      std::fprintf(stderr, "bake: warning: %s: shader %s declares no view input but depends on the view (%s)\n",
                   p.object.name.c_str(), p.object.material->shader_name().c_str(), p.view.witness.c_str());
    if (p.light.verdict == Verdict::Dependent && !(inputs & shaders::kLights))
      std::fprintf(stderr, "bake: warning: %s: shader %s declares no light input but depends on the light (%s)\n",
                   p.object.name.c_str(), p.object.material->shader_name().c_str(), p.light.witness.c_str());
    std::printf("  %-10s %s (%s)\n", "texture", resolution_text(p.resolution).c_str(),
                p.resolution != p.requested
                    ? ("capped from " + resolution_text(p.requested) + ": " + p.cap.reason).c_str()
                : o.no_cap ? "--no-cap"
                           : p.cap.reason.c_str());

    // 2. The jobs: the texture always, then the products the object needs.
    const bool need_lf = p.view.verdict != Verdict::Independent, need_brdf = p.light.verdict != Verdict::Independent;
    ProductBuild lf, brdf;
    LightFieldJob object_light_field = light_field;
    if (need_lf && !o.no_light_field) {
      p.light_field = light_field_resolution(p.object, p.cap, lf_resolution);
      object_light_field.camera_res = p.light_field.camera;
      object_light_field.image_res = p.light_field.image;
      check_settings(object_light_field);
    }
    if (need_lf) {
      lf = o.no_light_field ? ProductBuild{false, "not built: --no-lightfield"}
                            : ProductBuild{true, "built: " + p.object.name + "/lightfield/lightfield.sblf (" +
                                                     o.light_field.arith + "; " + p.light_field.reason + ")"};
    }
    SvbrdfJob svbrdf;
    // The maps need no more texels than the texture the camera resolves.
    svbrdf.width = static_cast<int>(std::min<std::int64_t>(o.svbrdf_res, p.resolution[0]));
    svbrdf.height = static_cast<int>(std::min<std::int64_t>(o.svbrdf_res, p.resolution[1]));
    const io::BakeSettings layers = model.bake.over(scene.bake);
    svbrdf.dilate = layers.dilate ? static_cast<int>(*layers.dilate) : 4;
    if (need_brdf) {
      brdf = o.no_svbrdf ? ProductBuild{false, "not built: --no-svbrdf"}
                         : ProductBuild{true, "built: " + p.object.name + "/svbrdf/ (" +
                                                  resolution_text({svbrdf.width, svbrdf.height}) + " parameter maps)"};
    }
    io::BakeSettings texture_layer = auto_layer;
    texture_layer.resolution = p.resolution;
    TextureJob texture = texture_job(texture_layer.over(layers));
    texture.symbols = o.symbols;
    texture.keep_unbounded = o.keep_unbounded;
    if (lf.planned) texture.mesh_resolution = light_field.mesh_resolution;  // model.gltf is the light field's proxy
    check_settings(texture);
    const io::OrderedJson decisions = plan_json(p, o, lf, brdf);
    Job texture_job = plan_job(scene, model, o.out, texture);
    texture_job.decisions = decisions;
    plan.jobs.push_back(std::move(texture_job));
    if (lf.planned) plan.jobs.push_back(plan_job(scene, model, o.out, object_light_field));
    if (brdf.planned) {
      check_settings(svbrdf);
      plan.jobs.push_back(plan_job(scene, model, o.out, svbrdf));
    }
    print_decision("lightfield", need_lf, p.view.reason, lf);
    print_decision("svbrdf", need_brdf, p.light.reason, brdf);
    for (const auto& s : decisions["skipped"]) std::printf("  skipped %s\n", s["what"].get<std::string>().c_str());
    std::fflush(stdout);
  }
  return plan;
}

int run_auto(const AutoOptions& o) {
  bake::Plan plan;
  const int rc = with_exit_code([&] { plan = plan_auto(o); });
  if (rc != 0) return rc;
  return run_plan(plan, {o.threads, o.quiet});
}

}  // namespace bake
