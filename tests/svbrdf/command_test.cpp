// `bake svbrdf` as a command: the default acquisition is the uniform one (bake/svbrdf/README.md,
// "Acquisition": it wins at equal fit error) with 2 x 2 texel points per sample, `--acquisition
// adaptive` still runs, `--param`
// repeats, and a wrong acquisition name is a one-line error with a non-zero exit.
#include "test_scenes.hpp"
#include "viewer_process.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

// Runs `bake svbrdf --model sphere --shader matte --res N --quiet ARGS` into a fresh folder and
// returns its stats.json (an empty object when the command failed).
nlohmann::json bake_sphere(const std::string& name, const std::string& res, std::vector<std::string> args,
                           ProcessResult* result = nullptr) {
  const fs::path out = fresh_dir("svbrdf-command-" + name);
  std::vector<std::string> argv{BAKE_EXECUTABLE, "svbrdf", "--model", "sphere",     "--shader", "matte",
                                "--res",         res,      "--out",   out.string(), "--quiet"};
  argv.insert(argv.end(), args.begin(), args.end());
  const ProcessResult r = run_process(argv);
  if (result) *result = r;
  const fs::path stats = out / "sphere-matte" / "sphere" / "svbrdf" / "stats.json";
  if (r.exit_code != 0 || !fs::exists(stats)) return nlohmann::json::object();
  std::ifstream in(stats);
  return nlohmann::json::parse(in);
}

TEST(SvbrdfCommand, DefaultAcquisitionIsUniform) {
  ProcessResult r;
  const nlohmann::json s = bake_sphere("default", "8", {"--uniform", "2"}, &r);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(s["acquisition"]["strategy"], "uniform");
  EXPECT_EQ(s["acquisition"]["area_evaluations"], 0);
  EXPECT_DOUBLE_EQ(s["acquisition"]["samples_per_texel"].get<double>(), 64.0);  // 2x4 lights x 2x4 views
  // Default --texel-grid 2: each sample the mean of 2 x 2 points of its texel.
  EXPECT_EQ(s["acquisition"]["point_evaluations"].get<long long>(), 4 * s["acquisition"]["samples"].get<long long>());
  EXPECT_LT(s["fit_error"]["max"].get<double>(), 1e-6);  // matte is Lambertian
}

TEST(SvbrdfCommand, AdaptiveAcquisitionStillRuns) {
  ProcessResult r;
  const nlohmann::json s = bake_sphere(
      "adaptive", "4", {"--acquisition", "adaptive", "--cells", "1", "--sub-levels", "0", "--texel-levels", "0"}, &r);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(s["acquisition"]["strategy"], "adaptive");
  EXPECT_GT(s["acquisition"]["area_evaluations"].get<long long>(), 0);  // affine area samples were taken
  EXPECT_LT(s["fit_error"]["max"].get<double>(), 1e-6);
}

TEST(SvbrdfCommand, ParamRepeats) {
  ProcessResult r;
  const nlohmann::json s =
      bake_sphere("params", "8", {"--uniform", "2", "--param", "Kd=0.25", "--param", "Ka=0.5"}, &r);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NEAR(s["parameters"]["rho_d_max"].get<double>(), 0.25, 1e-6);  // Kd reached the shader
}

TEST(SvbrdfCommand, UnknownAcquisitionIsAnError) {
  ProcessResult r;
  bake_sphere("bad", "4", {"--acquisition", "random"}, &r);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--acquisition"), std::string::npos) << r.describe();
}

}  // namespace
