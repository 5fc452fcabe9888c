// `bake svbrdf` as a command: the acquisition is uniform (2 x 4 lights x 2 x 4 views by default)
// with 2 x 2 texel points per sample, `--lobe auto` (default) chooses the lobe model by a trial
// and `--lobe ward` forces one, `--param` repeats, and a wrong lobe name is a one-line error with
// a non-zero exit.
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
  EXPECT_DOUBLE_EQ(s["acquisition"]["samples_per_texel"].get<double>(), 64.0);  // 2x4 lights x 2x4 views
  // Default --texel-grid 2: each sample the mean of 2 x 2 points of its texel.
  EXPECT_EQ(s["acquisition"]["point_evaluations"].get<long long>(), 4 * s["acquisition"]["samples"].get<long long>());
  EXPECT_LT(s["fit_error"]["max"].get<double>(), 1e-6);  // matte is Lambertian
}

TEST(SvbrdfCommand, DefaultsAreTwoByFourDirectionsAndTheLobeChosenByTrial) {
  ProcessResult r;
  const nlohmann::json s = bake_sphere("defaults", "8", {}, &r);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_DOUBLE_EQ(s["acquisition"]["samples_per_texel"].get<double>(), 64.0);
  EXPECT_EQ(s["fit"]["lobe_choice"]["setting"], "auto");
  EXPECT_GT(s["fit"]["lobe_choice"]["texels"].get<int>(), 0);
  // matte is Lambertian: both models are exact, and a tie goes to the RenderMan lobe.
  EXPECT_EQ(s["fit"]["lobe"], "renderman");
  const nlohmann::json ward = bake_sphere("ward", "8", {"--lobe", "ward"}, &r);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(ward["fit"]["lobe"], "ward");
  EXPECT_EQ(ward["fit"]["lobe_choice"]["setting"], "ward");
  EXPECT_EQ(ward["lobes"]["ward"], ward["texels"]["covered"]);
}

TEST(SvbrdfCommand, ParamRepeats) {
  ProcessResult r;
  const nlohmann::json s =
      bake_sphere("params", "8", {"--uniform", "2", "--param", "Kd=0.25", "--param", "Ka=0.5"}, &r);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NEAR(s["parameters"]["rho_d_max"].get<double>(), 0.25, 1e-6);  // Kd reached the shader
}

TEST(SvbrdfCommand, UnknownLobeModelIsAnError) {
  ProcessResult r;
  bake_sphere("bad", "4", {"--lobe", "phong"}, &r);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--lobe"), std::string::npos) << r.describe();
}

}  // namespace
