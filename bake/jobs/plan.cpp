#include "jobs/plan.hpp"

#include <cstdio>
#include <fstream>

#include "io/json_io.hpp"
#include "io/temporaries.hpp"
#include "jobs/lightfield_job.hpp"
#include "jobs/svbrdf_job.hpp"
#include "jobs/texture_job.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

constexpr const char* kPlanFormat = "shadebake-plan";

fs::path scene_folder_of(const fs::path& out, const io::Scene& scene) { return out / scene.name; }

// <out>/<scene name>, created, and cleared of the temporaries that killed bakes left behind.
void create_scene_folder(const fs::path& out, const io::Scene& scene) {
  const fs::path folder = scene_folder_of(out, scene);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw io::InputError("--out: cannot create " + folder.string() + ": " + ec.message());
  io::remove_stale_temporaries(folder);
}

// The manifest the results go into: the one already in the folder (so that what no job of the plan
// makes stays) or an empty one when there is none, it cannot be read or `keep_existing` is false;
// then the scene's name, camera and lights.
io::Manifest manifest_to_extend(const fs::path& manifest_path, const io::Scene& scene, bool keep_existing) {
  io::Manifest manifest;
  if (keep_existing && fs::exists(manifest_path)) {
    try {
      manifest = io::read_manifest(manifest_path);
    } catch (const io::InputError&) {
      manifest = io::Manifest{};
    }
  }
  manifest.scene = scene.name;
  manifest.camera = scene.camera;
  manifest.lights = scene.lights;
  return manifest;
}

// Reads an OrderedJson file (key order kept), or InputError naming it.
io::OrderedJson read_ordered(const fs::path& path) {
  io::read_json_file(path);  // syntax errors with line and column
  std::ifstream in(path);
  return io::OrderedJson::parse(in);
}

}  // namespace

namespace detail {
int report_exception(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const io::InputError& x) {
    std::fprintf(stderr, "bake: error: %s\n", x.what());
    return 2;
  } catch (const UnboundedTexels& x) {
    std::fprintf(stderr, "bake: error: %s\n", x.what());
    return 3;
  } catch (const std::exception& x) {
    std::fprintf(stderr, "bake: error: %s\n", x.what());
    return 1;
  }
}
}  // namespace detail

ObjectResult result_of(const Job& job, const io::Model& model) {
  ObjectResult r;
  r.product = job.product();
  io::ManifestObject& e = r.entry;
  const std::string& n = model.name;
  e.name = n;
  e.material = model.material.name;
  e.shader = model.material.shader;
  switch (r.product) {
    case Product::Texture:
      e.gltf = n + "/model.gltf";
      e.texture = {n + "/texture/value.exr", n + "/texture/error.exr", n + "/texture/stats.json"};
      break;
    case Product::LightField:
      e.gltf = n + "/model.gltf";
      e.display = "lightfield";
      e.lightfield = {n + "/lightfield/lightfield.sblf", n + "/lightfield/stats.json",
                      n + "/lightfield/contact_sheet.png"};
      break;
    case Product::Svbrdf:
      e.gltf = n + "/svbrdf/model.gltf";  // used only by an object that has no other glTF copy
      e.display = "svbrdf";
      e.svbrdf = io::ManifestSvbrdf{n + "/svbrdf/diffuse.exr", n + "/svbrdf/specular.exr", n + "/svbrdf/lobe.exr",
                                    n + "/svbrdf/normal.exr",  n + "/svbrdf/ambient.exr",  n + "/svbrdf/fit_error.exr",
                                    n + "/svbrdf/stats.json"};
      break;
  }
  return r;
}

void merge_result(io::Manifest& manifest, const ObjectResult& r) {
  io::ManifestObject& e = io::object_entry(manifest, r.entry.name);
  if (r.product == Product::Texture) {
    e = r.entry;
    return;
  }
  if (r.product == Product::LightField || e.gltf.empty()) e.gltf = r.entry.gltf;
  e.material = r.entry.material;
  e.shader = r.entry.shader;
  e.display = r.entry.display;
  if (r.product == Product::LightField) e.lightfield = r.entry.lightfield;
  if (r.product == Product::Svbrdf) e.svbrdf = r.entry.svbrdf;
}

const io::Model& job_model(const io::Scene& scene, const Job& job) {
  for (const io::Model& m : scene.models)
    if (m.name == job.object) return m;
  throw io::InputError((job.scene.empty() ? std::string("the scene") : job.scene.string()) + ": has no object \"" +
                       job.object + "\"");
}

ObjectResult run_job(const Job& job, const io::Scene& scene, const RunSettings& run) {
  const io::Model& model = job_model(scene, job);
  const BakeObject object = make_bake_object(scene, model);
  const fs::path scene_folder = scene_folder_of(job.out, scene);
  std::error_code ec;
  fs::create_directories(scene_folder, ec);
  if (ec) throw io::InputError("cannot create " + scene_folder.string() + ": " + ec.message());
  std::visit(
      [&](const auto& settings) {
        using S = std::decay_t<decltype(settings)>;
        if constexpr (std::is_same_v<S, TextureJob>)
          run_texture_job(job, settings, scene, object, scene_folder, run);
        else if constexpr (std::is_same_v<S, LightFieldJob>)
          run_light_field_job(job, settings, scene, object, scene_folder, run);
        else
          run_svbrdf_job(job, settings, object, scene_folder, run);
      },
      job.settings);
  return result_of(job, model);
}

Job plan_job(const io::Scene& scene, const io::Model& model, const fs::path& out, JobSettings settings) {
  Job job;
  if (!scene.file.empty()) job.scene = fs::absolute(scene.file).lexically_normal();
  job.object = model.name;
  job.out = out;
  job.settings = std::move(settings);
  return job;
}

namespace {

// The manifest and auto.json from the results, in the plan's order.
void write_merged(const Plan& plan, const std::vector<ObjectResult>& results) {
  const fs::path scene_folder = scene_folder_of(plan.out, plan.scene);
  const fs::path manifest_path = scene_folder / "manifest.json";
  io::Manifest manifest = manifest_to_extend(manifest_path, plan.scene, plan.keep_other_objects);
  for (const ObjectResult& r : results) merge_result(manifest, r);
  io::write_manifest(manifest_path, manifest);
  std::printf("wrote %s\n", manifest_path.string().c_str());
  if (!plan.from_auto) return;
  // auto.json: each object's decisions as its texture job recorded them (with the texel counts).
  io::OrderedJson all;
  all["format"] = "shadebake-auto";
  all["version"] = 1;
  all["scene"] = plan.scene.name;
  all["objects"] = io::OrderedJson::array();
  for (const Job& job : plan.jobs)
    if (job.product() == Product::Texture)
      all["objects"].push_back(read_ordered(scene_folder / job.object / "texture" / "stats.json")["auto"]);
  io::write_json_atomically(scene_folder / "auto.json", all);
  std::printf("wrote %s\n", (scene_folder / "auto.json").string().c_str());
}

}  // namespace

int run_plan(const Plan& plan, const RunSettings& run) {
  return with_exit_code([&] {
    create_scene_folder(plan.out, plan.scene);
    std::vector<ObjectResult> results;
    for (const Job& job : plan.jobs) results.push_back(run_job(job, plan.scene, run));
    write_merged(plan, results);
  });
}

void write_plan(const fs::path& dir, const Plan& plan) {
  if (plan.scene.file.empty()) throw io::InputError("bake plan: the scene must be a file");
  std::error_code ec;
  fs::create_directories(dir / "jobs", ec);
  if (ec) throw io::InputError("--out: cannot create " + (dir / "jobs").string() + ": " + ec.message());
  io::OrderedJson p;
  p["format"] = kPlanFormat;
  p["version"] = 1;
  p["scene"] = fs::absolute(plan.scene.file).lexically_normal().string();
  p["keep_other_objects"] = plan.keep_other_objects;
  p["auto"] = plan.from_auto;
  p["jobs"] = io::OrderedJson::array();
  for (const Job& job : plan.jobs) {
    Job j = job;
    j.out = dir;
    write_job_file(dir / "jobs" / job_file_name(job), j);
    p["jobs"].push_back("jobs/" + job_file_name(job));
  }
  io::write_json_atomically(dir / "plan.json", p);
}

void merge_plan(const fs::path& dir) {
  const fs::path plan_file = dir / "plan.json";
  const io::Json p = io::read_json_file(plan_file);
  const io::JsonNode root(p, plan_file.string(), "");
  root.require_object({"format", "version", "scene", "keep_other_objects", "auto", "jobs"});
  if (root.at("format").string() != kPlanFormat)
    root.at("format").fail("expected \"" + std::string(kPlanFormat) + "\"");
  if (root.at("version").integer() != 1) root.at("version").fail("expected 1");
  Plan plan;
  plan.scene = io::read_scene(root.at("scene").string());
  plan.out = dir;
  plan.keep_other_objects = root.at("keep_other_objects").boolean();
  plan.from_auto = root.at("auto").boolean();
  const io::JsonNode jobs = root.at("jobs");
  jobs.require_array();
  std::vector<ObjectResult> results;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const std::string name = jobs[k].string();
    if (name.find('/') != name.rfind('/') || name.rfind("jobs/", 0) != 0 || name.find("..") != std::string::npos)
      jobs[k].fail("expected jobs/<file>");
    const fs::path job_file = dir / name;
    Job job = read_job_file(job_file);
    std::error_code ec;
    if (!fs::equivalent(job.out, dir, ec)) throw io::InputError(job_file.string() + ": out: not this plan's folder");
    if (job.scene != fs::path(root.at("scene").string()))
      throw io::InputError(job_file.string() + ": scene: " + job.scene.string() + " is not this plan's scene (" +
                           root.at("scene").string() + ")");
    const fs::path record = scene_folder_of(dir, plan.scene) / job.object / product_name(job.product()) / "job.json";
    if (!fs::exists(record))
      throw io::InputError("job " + name + " has not run (no " + record.string() + "); run it with `bake run " +
                           job_file.string() + "`");
    if (io::read_json_file(record) != io::Json::parse(job_json(job).dump()))
      throw io::InputError("job " + name + ": " + record.string() +
                           " was made by another job (an earlier plan?); run this one again");
    results.push_back(result_of(job, job_model(plan.scene, job)));
    plan.jobs.push_back(std::move(job));
  }
  write_merged(plan, results);
}

}  // namespace bake
