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

fs::path sceneFolderOf(const fs::path& out, const io::Scene& scene) { return out / scene.name; }

// <out>/<scene name>, created, and cleared of the temporaries that killed bakes left behind.
void createSceneFolder(const fs::path& out, const io::Scene& scene) {
  const fs::path folder = sceneFolderOf(out, scene);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw io::InputError("--out: cannot create " + folder.string() + ": " + ec.message());
  io::removeStaleTemporaries(folder);
}

// The manifest the results go into: the one already in the folder (so that what no job of the plan
// makes stays) or an empty one when there is none, it cannot be read or `keepExisting` is false;
// then the scene's name, camera and lights.
io::Manifest manifestToExtend(const fs::path& manifestPath, const io::Scene& scene, bool keepExisting) {
  io::Manifest manifest;
  if (keepExisting && fs::exists(manifestPath)) {
    try {
      manifest = io::readManifest(manifestPath);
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
io::OrderedJson readOrdered(const fs::path& path) {
  io::readJsonFile(path);  // syntax errors with line and column
  std::ifstream in(path);
  return io::OrderedJson::parse(in);
}

}  // namespace

namespace detail {
int reportException(std::exception_ptr e) {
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

ObjectResult resultOf(const Job& job, const io::Model& model) {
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

void mergeResult(io::Manifest& manifest, const ObjectResult& r) {
  io::ManifestObject& e = io::objectEntry(manifest, r.entry.name);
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

const io::Model& jobModel(const io::Scene& scene, const Job& job) {
  for (const io::Model& m : scene.models)
    if (m.name == job.object) return m;
  throw io::InputError((job.scene.empty() ? std::string("the scene") : job.scene.string()) + ": has no object \"" +
                       job.object + "\"");
}

ObjectResult runJob(const Job& job, const io::Scene& scene, const RunSettings& run) {
  const io::Model& model = jobModel(scene, job);
  const SceneObject object = makeSceneObject(scene, model);
  const fs::path sceneFolder = sceneFolderOf(job.out, scene);
  std::error_code ec;
  fs::create_directories(sceneFolder, ec);
  if (ec) throw io::InputError("cannot create " + sceneFolder.string() + ": " + ec.message());
  std::visit(
      [&](const auto& settings) {
        using S = std::decay_t<decltype(settings)>;
        if constexpr (std::is_same_v<S, TextureJob>)
          runTextureJob(job, settings, scene, object, sceneFolder, run);
        else if constexpr (std::is_same_v<S, LightFieldJob>)
          runLightFieldJob(job, settings, scene, object, sceneFolder, run);
        else
          runSvbrdfJob(job, settings, object, sceneFolder, run);
      },
      job.settings);
  return resultOf(job, model);
}

Job planJob(const io::Scene& scene, const io::Model& model, const fs::path& out, JobSettings settings) {
  Job job;
  if (!scene.file.empty()) job.scene = fs::absolute(scene.file).lexically_normal();
  job.object = model.name;
  job.out = out;
  job.settings = std::move(settings);
  return job;
}

namespace {

// The manifest and auto.json from the results, in the plan's order.
void writeMerged(const Plan& plan, const std::vector<ObjectResult>& results) {
  const fs::path sceneFolder = sceneFolderOf(plan.out, plan.scene);
  const fs::path manifestPath = sceneFolder / "manifest.json";
  io::Manifest manifest = manifestToExtend(manifestPath, plan.scene, plan.keepOtherObjects);
  for (const ObjectResult& r : results) mergeResult(manifest, r);
  io::writeManifest(manifestPath, manifest);
  std::printf("wrote %s\n", manifestPath.string().c_str());
  if (!plan.fromAuto) return;
  // auto.json: each object's decisions as its texture job recorded them (with the texel counts).
  io::OrderedJson all;
  all["format"] = "shadebake-auto";
  all["version"] = 1;
  all["scene"] = plan.scene.name;
  all["objects"] = io::OrderedJson::array();
  for (const Job& job : plan.jobs)
    if (job.product() == Product::Texture)
      all["objects"].push_back(readOrdered(sceneFolder / job.object / "texture" / "stats.json")["auto"]);
  io::writeJsonAtomically(sceneFolder / "auto.json", all);
  std::printf("wrote %s\n", (sceneFolder / "auto.json").string().c_str());
}

}  // namespace

int runPlan(const Plan& plan, const RunSettings& run) {
  return withExitCode([&] {
    createSceneFolder(plan.out, plan.scene);
    std::vector<ObjectResult> results;
    for (const Job& job : plan.jobs) results.push_back(runJob(job, plan.scene, run));
    writeMerged(plan, results);
  });
}

void writePlan(const fs::path& dir, const Plan& plan) {
  if (plan.scene.file.empty()) throw io::InputError("bake plan: the scene must be a file");
  std::error_code ec;
  fs::create_directories(dir / "jobs", ec);
  if (ec) throw io::InputError("--out: cannot create " + (dir / "jobs").string() + ": " + ec.message());
  io::OrderedJson p;
  p["format"] = kPlanFormat;
  p["version"] = 1;
  p["scene"] = fs::absolute(plan.scene.file).lexically_normal().string();
  p["keep_other_objects"] = plan.keepOtherObjects;
  p["auto"] = plan.fromAuto;
  p["jobs"] = io::OrderedJson::array();
  for (const Job& job : plan.jobs) {
    Job j = job;
    j.out = dir;
    writeJobFile(dir / "jobs" / jobFileName(job), j);
    p["jobs"].push_back("jobs/" + jobFileName(job));
  }
  io::writeJsonAtomically(dir / "plan.json", p);
}

void mergePlan(const fs::path& dir) {
  const fs::path planFile = dir / "plan.json";
  const io::Json p = io::readJsonFile(planFile);
  const io::JsonNode root(p, planFile.string(), "");
  root.requireObject({"format", "version", "scene", "keep_other_objects", "auto", "jobs"});
  if (root.at("format").string() != kPlanFormat)
    root.at("format").fail("expected \"" + std::string(kPlanFormat) + "\"");
  if (root.at("version").integer() != 1) root.at("version").fail("expected 1");
  Plan plan;
  plan.scene = io::readScene(root.at("scene").string());
  plan.out = dir;
  plan.keepOtherObjects = root.at("keep_other_objects").boolean();
  plan.fromAuto = root.at("auto").boolean();
  const io::JsonNode jobs = root.at("jobs");
  jobs.requireArray();
  std::vector<ObjectResult> results;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const std::string name = jobs[k].string();
    if (name.find('/') != name.rfind('/') || name.rfind("jobs/", 0) != 0 || name.find("..") != std::string::npos)
      jobs[k].fail("expected jobs/<file>");
    const fs::path jobFile = dir / name;
    Job job = readJobFile(jobFile);
    std::error_code ec;
    if (!fs::equivalent(job.out, dir, ec)) throw io::InputError(jobFile.string() + ": out: not this plan's folder");
    const fs::path record = sceneFolderOf(dir, plan.scene) / job.object / productName(job.product()) / "job.json";
    if (!fs::exists(record))
      throw io::InputError("job " + name + " has not run (no " + record.string() + "); run it with `bake run " +
                           jobFile.string() + "`");
    if (io::readJsonFile(record) != io::Json::parse(jobJson(job).dump()))
      throw io::InputError("job " + name + ": " + record.string() +
                           " was made by another job (an earlier plan?); run this one again");
    results.push_back(resultOf(job, jobModel(plan.scene, job)));
    plan.jobs.push_back(std::move(job));
  }
  writeMerged(plan, results);
}

}  // namespace bake
