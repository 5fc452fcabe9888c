#include "cmd/fanout_commands.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "io/scene.hpp"
#include "jobs/job.hpp"
#include "jobs/plan.hpp"

namespace bake {

CLI::App* add_plan_command(CLI::App& app, AutoOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Decide as bake auto does, but write one job file per object and product (DIR/jobs/*.json) instead of "
      "baking: run each with `bake run`, anywhere and in any order, then `bake merge DIR`");
  add_auto_options(cmd, o);
  cmd->get_option("--out")->description("Plan folder: DIR/plan.json, DIR/jobs/*.json; the outputs go to DIR/<scene>/");
  cmd->callback([&o, &exit_code] {
    exit_code = with_exit_code([&] {
      const Plan plan = plan_auto(o);
      write_plan(o.out, plan);
      std::printf("wrote %zu jobs to %s/jobs/ (run each with `bake run`, then `bake merge %s`)\n", plan.jobs.size(),
                  o.out.c_str(), o.out.c_str());
    });
  });
  return cmd;
}

CLI::App* add_run_command(CLI::App& app, RunOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("run", "Run one job file of `bake plan` (its product goes to the plan's folder)");
  cmd->add_option("job", o.job, "Job file (DIR/jobs/<object>.<product>.json)")->required();
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->callback([&o, &exit_code] {
    exit_code = with_exit_code([&] {
      const Job job = read_job_file(o.job);
      const io::Scene scene = io::read_scene(job.scene);
      run_job(job, scene, {o.threads, o.quiet});
    });
  });
  return cmd;
}

CLI::App* add_merge_command(CLI::App& app, std::string& plan_folder, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "merge", "Write the manifest (and auto.json) of a plan whose jobs have all run: the last step of `bake plan`");
  cmd->add_option("plan", plan_folder, "Plan folder (bake plan's --out)")->required();
  cmd->callback([&plan_folder, &exit_code] { exit_code = with_exit_code([&] { merge_plan(plan_folder); }); });
  return cmd;
}

}  // namespace bake
