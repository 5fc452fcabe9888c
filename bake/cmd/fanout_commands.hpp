#pragma once
// `bake plan`, `bake run` and `bake merge`: `bake auto` taken apart so that a batch engine runs the
// jobs (jobs/plan.hpp; README "Baking on many machines").
#include <CLI/App.hpp>
#include <string>

#include "cmd/auto_command.hpp"

namespace bake {

struct RunOptions {
  std::string job;  // a job file
  int threads = 0;
  bool quiet = false;
};

// `bake plan SCENE --out DIR [auto's options]`: DIR/plan.json and DIR/jobs/*.json.
CLI::App* add_plan_command(CLI::App& app, AutoOptions& options, int& exit_code);
// `bake run JOB.json`: bakes one job (its outputs under the plan folder the job names).
CLI::App* add_run_command(CLI::App& app, RunOptions& options, int& exit_code);
// `bake merge DIR`: the manifest (and auto.json) of a plan whose jobs have all run.
CLI::App* add_merge_command(CLI::App& app, std::string& plan_folder, int& exit_code);

}  // namespace bake
