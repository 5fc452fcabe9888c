// `bake auto` taken apart: `bake plan` writes the jobs, GNU parallel runs them (as any batch engine
// would: the job files are the only interface), `bake merge` writes the manifest; the outputs are
// those of `bake auto` on the same scene, file by file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "../bake/bake_runner.hpp"

namespace bake::testing {
namespace {

// The demo scene, its light fields and BRDF maps small (the products are there to be compared,
// not looked at) and a coarse tolerance: the fan-out, not the bake, is what this test is about.
const std::string kScene = (fs::path(SHADEBAKE_SOURCE_DIR) / "assets/scenes/demo.json").string();
const std::string kSettings =
    " --lightfield-camera-res 4 --lightfield-image-res 8 --lightfield-surface-res 4 --lightfield-view-res 1"
    " --lightfield-mesh-resolution 2 --svbrdf-res 8 --tol 0.0625 --quiet";

// What differs between two runs of the same bake and says nothing about its outputs: how long
// each step took and on how many threads.
bool is_timing(const std::string& key) {
  return key == "threads" || key == "time_s" || (key.size() >= 7 && key.compare(key.size() - 7, 7, "seconds") == 0);
}

nlohmann::json without_timing(const nlohmann::json& j) {
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : j) out.push_back(without_timing(e));
    return out;
  }
  if (!j.is_object()) return j;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : j.items())
    if (!is_timing(key)) out[key] = without_timing(value);
  return out;
}

// Every file under `dir` (relative paths), lock files included.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).string());
  return files;
}

TEST(FanOut, PlanThenParallelRunsThenMergeGiveWhatBakeAutoGives) {
  const fs::path dir = scratch("fan-out");
  const RunResult automatic = run_bake("auto '" + kScene + "' --out auto --threads 2" + kSettings, dir);
  ASSERT_EQ(automatic.code, 0) << automatic.err;

  const RunResult plan = run_bake("plan '" + kScene + "' --out plan --threads 2" + kSettings, dir);
  ASSERT_EQ(plan.code, 0) << plan.err;
  const std::set<std::string> jobs = files_under(dir / "plan" / "jobs");
  // The demo: four textures, light fields for marble and wood, BRDF maps for everything lit.
  EXPECT_EQ(jobs, (std::set<std::string>{"floor.texture.json", "pebble.svbrdf.json", "pebble.texture.json",
                                         "sphere.lightfield.json", "sphere.svbrdf.json", "sphere.texture.json",
                                         "teapot.lightfield.json", "teapot.svbrdf.json", "teapot.texture.json"}));

  // Before every job has run, the merge refuses and names a job that has not.
  const RunResult early = run_bake("merge plan", dir);
  EXPECT_EQ(early.code, 2);
  EXPECT_NE(early.err.find("has not run"), std::string::npos) << early.err;
  EXPECT_FALSE(fs::exists(dir / "plan" / "demo" / "manifest.json"));

  // One process per job, in parallel, one thread each.
  const RunResult run = run_shell(
      "parallel --halt now,fail=1 '" + bake_executable().string() + "' run --quiet --threads 1 ::: plan/jobs/*.json",
      dir);
  ASSERT_EQ(run.code, 0) << "GNU parallel (scripts/setup.sh installs it): " << run.err;
  const RunResult merge = run_bake("merge plan", dir);
  ASSERT_EQ(merge.code, 0) << merge.err;

  const fs::path a = dir / "auto" / "demo", b = dir / "plan" / "demo";
  ASSERT_EQ(files_under(a), files_under(b));
  for (const std::string& file : files_under(a)) {
    if (fs::path(file).extension() == ".json") {
      EXPECT_EQ(without_timing(nlohmann::json::parse(slurp(a / file))),
                without_timing(nlohmann::json::parse(slurp(b / file))))
          << file;
    } else {
      EXPECT_TRUE(slurp(a / file) == slurp(b / file)) << file << " differs";
    }
  }
  EXPECT_EQ(slurp(a / "manifest.json"), slurp(b / "manifest.json"));  // not even a timing in it

  // A job record from another plan is refused: the merge checks that the outputs are this plan's.
  nlohmann::json record = nlohmann::json::parse(slurp(b / "teapot" / "svbrdf" / "job.json"));
  record["settings"]["uniform"] = 5;
  std::ofstream(b / "teapot" / "svbrdf" / "job.json") << record.dump();
  const RunResult stale = run_bake("merge plan", dir);
  EXPECT_EQ(stale.code, 2);
  EXPECT_NE(stale.err.find("teapot.svbrdf.json"), std::string::npos) << stale.err;
}

// A job file is checked like any input: its product, its settings' names and ranges.
TEST(FanOut, ABadJobFileIsOneClearLineAndExitTwo) {
  const fs::path dir = scratch("bad-job");
  const RunResult plan = run_bake("plan '" + kScene + "' --only floor --out plan --threads 2" + kSettings, dir);
  ASSERT_EQ(plan.code, 0) << plan.err;
  const fs::path file = dir / "plan" / "jobs" / "floor.texture.json";
  const nlohmann::json good = nlohmann::json::parse(slurp(file));
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> cases = {
      {"product", [](nlohmann::json& j) { j["product"] = "hologram"; }},
      {"spp", [](nlohmann::json& j) { j["settings"]["spp"] = -3; }},
      {"unknown key \"sp\"", [](nlohmann::json& j) { j["settings"]["sp"] = 4; }},
      {"width", [](nlohmann::json& j) { j["settings"].erase("width"); }},
      {"scene", [](nlohmann::json& j) { j["scene"] = "relative.json"; }},
      {"object", [](nlohmann::json& j) { j["object"] = "../escape"; }},
  };
  for (const auto& [what, spoil] : cases) {
    nlohmann::json bad = good;
    spoil(bad);
    std::ofstream(file) << bad.dump();
    const RunResult r = run_bake("run plan/jobs/floor.texture.json", dir);
    EXPECT_EQ(r.code, 2) << what;
    EXPECT_EQ(r.err.rfind("bake: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "plan" / "demo" / "floor" / "texture")) << what;
  }

  // A job of another scene, outputs and all, is not this plan's: the merge names its scene.
  std::ofstream(file) << good.dump();
  ASSERT_EQ(run_bake("run --quiet plan/jobs/floor.texture.json", dir).code, 0);
  ASSERT_EQ(run_bake("merge plan", dir).code, 0);
  const std::string other = (fs::path(SHADEBAKE_SOURCE_DIR) / "tests/auto/scenes/demo_like.json").string();
  nlohmann::json foreign = good;
  foreign["scene"] = other;
  std::ofstream(file) << foreign.dump();
  const fs::path record = dir / "plan" / "demo" / "floor" / "texture" / "job.json";
  nlohmann::json foreign_record = nlohmann::json::parse(slurp(record));
  foreign_record["scene"] = other;
  std::ofstream(record) << foreign_record.dump();
  const RunResult merge = run_bake("merge plan", dir);
  EXPECT_EQ(merge.code, 2);
  EXPECT_NE(merge.err.find("is not this plan's scene"), std::string::npos) << merge.err;
}

}  // namespace
}  // namespace bake::testing
