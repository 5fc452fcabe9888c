#pragma once
// Plans: the jobs one command makes (job.hpp), run in this process or written out as files, and
// the one step that writes the manifest. Every bake command is plan + run + merge:
//   bake texture|lightfield|svbrdf|auto SCENE  = plan, run_plan (each job here, then the merge);
//   bake plan SCENE --out DIR                  = plan (auto's), write_plan: DIR/plan.json, DIR/jobs/*.json;
//   bake run DIR/jobs/X.json                   = run_job, anywhere, in any order, in parallel;
//   bake merge DIR                             = merge_plan: DIR/<scene>/manifest.json (and auto.json).
// Jobs of a plan never write the same file: each writes its product's folder (and a texture job
// the object's model.gltf), under the object's lock (io/staged_folder.hpp).
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "jobs/job.hpp"

namespace bake {

// How this process runs jobs (not part of a job: a batch engine's node decides).
struct RunSettings {
  int threads = 0;  // 0: all cores
  bool quiet = false;
};

// What one job adds to the manifest: its object's entry for that product.
struct ObjectResult {
  Product product = Product::Texture;
  io::ManifestObject entry;
};

// A texture job whose texels are unbounded or non-finite (exit code 3; nothing written).
struct UnboundedTexels : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The result of a job, from the job and its model alone: the same whether the job ran in this
// process or on another machine.
ObjectResult result_of(const Job& job, const io::Model& model);
// A texture replaces the object's entry; a light field or BRDF maps update it (keeping its texture).
void merge_result(io::Manifest& manifest, const ObjectResult& result);

// The scene's model that the job names; InputError otherwise.
const io::Model& job_model(const io::Scene& scene, const Job& job);

// Bakes the job's product and writes <out>/<scene>/<object>/<product>/ (job.json included) as a
// whole. Throws io::InputError (bad input), UnboundedTexels, or another exception (a failure).
ObjectResult run_job(const Job& job, const io::Scene& scene, const RunSettings& run);

struct Plan {
  io::Scene scene;
  std::filesystem::path out;        // the outputs go to <out>/<scene name>/
  std::vector<Job> jobs;            // in the order their results merge: per object texture, lightfield, svbrdf
  bool keep_other_objects = false;  // the manifest keeps what no job of the plan makes (--only, one product)
  bool from_auto = false;           // the merge also writes auto.json (the texture jobs carry the decisions)
};

// A job of the plan: the model's product with these settings, its outputs under `out`.
Job plan_job(const io::Scene& scene, const io::Model& model, const std::filesystem::path& out, JobSettings settings);

// Runs every job in this process, then merges. Returns the exit code (with_exit_code).
int run_plan(const Plan& plan, const RunSettings& run);

// `bake plan`: <dir>/plan.json and one file per job in <dir>/jobs/; the outputs go to
// <dir>/<scene name>/. The plan's scene must be a file (jobs name it by its absolute path).
void write_plan(const std::filesystem::path& dir, const Plan& plan);

// `bake merge`: reads <dir>/plan.json, checks that every job has run (its product folder holds
// its job.json, equal to the job file, whose scene is the plan's), and writes the manifest (and
// auto.json) from their results. Throws io::InputError naming the first job that has not run.
void merge_plan(const std::filesystem::path& dir);

// Runs `f`, printing what it throws as one "bake: error: ..." line, and returns the exit code:
// 0 ok, 2 bad input (io::InputError), 3 unbounded texels, 1 any other failure.
template <class F>
int with_exit_code(F&& f);

namespace detail {
int report_exception(std::exception_ptr e);
}

template <class F>
int with_exit_code(F&& f) {
  try {
    f();
    return 0;
  } catch (...) {
    return detail::report_exception(std::current_exception());
  }
}

}  // namespace bake
