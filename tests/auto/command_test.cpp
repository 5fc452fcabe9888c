// `bake auto` through the real executable on a demo-like scene: what it skips, and why, in its
// statistics, and its handling of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../bake/bake_runner.hpp"

namespace bake::testing {
namespace {

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

const nlohmann::json& object_in(const nlohmann::json& auto_json, const std::string& name) {
  for (const auto& o : auto_json["objects"])
    if (o["object"] == name) return o;
  throw std::runtime_error("no object " + name + " in auto.json");
}

bool skipped_list_names(const nlohmann::json& stats, const std::string& what) {
  for (const auto& s : stats["skipped"])
    if (s["what"].get<std::string>().rfind(what, 0) == 0) return true;
  return false;
}

// The products the teapot needs are built at their defaults, except in sanitizer builds (minutes
// each there): a light field and BRDF maps of a few samples still show that they were built. The
// light field's budget is small (8 MiB instead of 128) so that the five bakes of this suite stay
// quick: it binds, which is what the resolution test below checks.
#ifdef SHADEBAKE_SANITIZE
const std::string kProductSizes =
    " --lightfield-camera-res 4 --lightfield-image-res 8 --lightfield-surface-res 4 --lightfield-view-res 1"
    " --lightfield-mesh-resolution 2 --svbrdf-res 8";
#else
const std::string kProductSizes = " --lightfield-budget 8";
#endif

class AutoCommand : public ::testing::Test {
 protected:
  // Each test bakes into its own folder: ctest runs each test of this suite as its own process, in
  // parallel, so a bake shared by the suite would be made once per test anyway.
  void SetUp() override {
    dir_ = scratch("demo-like");
    const fs::path scene = fs::path(SHADEBAKE_SOURCE_DIR) / "tests/auto/scenes/demo_like.json";
    result_ = run_bake("auto '" + scene.string() + "' --out out --quiet --threads 2" + kProductSizes, dir_);
  }
  fs::path dir_;
  RunResult result_;
  fs::path scene() const { return dir_ / "out" / "demo_like"; }
};

TEST_F(AutoCommand, SkipsTheLightFieldOfAViewIndependentMaterialAndTheBrdfFitOfALightIndependentOne) {
  ASSERT_EQ(result_.code, 0) << result_.err;
  const nlohmann::json all = read_json(scene() / "auto.json");
  EXPECT_EQ(all["format"], "shadebake-auto");
  ASSERT_EQ(all["objects"].size(), 4u);

  // matte: no light field (proved view-independent), but a BRDF fit (it is lit).
  const auto& floor = object_in(all, "floor")["products"];
  EXPECT_FALSE(floor["lightfield"]["needed"].get<bool>());
  EXPECT_EQ(floor["lightfield"]["analysis"]["verdict"], "independent");
  EXPECT_GT(floor["lightfield"]["analysis"]["area_samples"].get<int>(), 0);
  EXPECT_TRUE(floor["svbrdf"]["needed"].get<bool>());
  EXPECT_EQ(floor["svbrdf"]["analysis"]["verdict"], "dependent");
  EXPECT_FALSE(floor["svbrdf"]["analysis"]["witness"].get<std::string>().empty());

  // checker: neither.
  const auto& ball = object_in(all, "ball")["products"];
  EXPECT_FALSE(ball["lightfield"]["needed"].get<bool>());
  EXPECT_FALSE(ball["svbrdf"]["needed"].get<bool>());
  EXPECT_EQ(ball["svbrdf"]["analysis"]["verdict"], "independent");

  // marble: both, built.
  const auto& teapot = object_in(all, "teapot")["products"];
  for (const char* product : {"lightfield", "svbrdf"}) {
    EXPECT_TRUE(teapot[product]["needed"].get<bool>()) << product;
    EXPECT_EQ(teapot[product]["analysis"]["verdict"], "dependent") << product;
    EXPECT_TRUE(teapot[product]["planned"].get<bool>()) << product;
    EXPECT_TRUE(fs::exists(scene() / "teapot" / product / "job.json")) << product;
  }
#ifndef SHADEBAKE_SANITIZE
  // The light field's resolution: the image plane from the closest camera (one sample per pixel),
  // thinned with the camera plane to the budget; the bake has those sizes.
  const auto& lf = teapot["lightfield"];
  EXPECT_EQ(lf["arith"], "ps");
  EXPECT_TRUE(lf["budget_binds"].get<bool>()) << lf.dump();
  EXPECT_EQ(lf["budget_bytes"].get<std::uint64_t>(), 8u << 20);
  EXPECT_LE(lf["gpu_bytes"].get<std::uint64_t>(), 8u << 20);
  EXPECT_EQ(lf["camera_resolution"], nlohmann::json::array({8, 8}));
  const int image = lf["image_resolution"][0].get<int>();
  EXPECT_GT(lf["resolvable_image_resolution"].get<int>(), image);
  // Block-compressed (the default): budgeted at BC3 + BC4's 12 bits a sample, image planes whole
  // blocks; the largest multiple of 4 that fits.
  EXPECT_EQ(image % 4, 0);
  EXPECT_EQ(6ull * 8 * 8 * image * image * 12 / 8, lf["gpu_bytes"].get<std::uint64_t>());
  EXPECT_GT(6ull * 8 * 8 * (image + 4) * (image + 4) * 12 / 8, 8u << 20);
  const nlohmann::json lf_stats = read_json(scene() / "teapot/lightfield/stats.json");
  EXPECT_EQ(lf_stats["camera_resolution"], lf["camera_resolution"]);
  EXPECT_EQ(lf_stats["image_resolution"], lf["image_resolution"]);
  EXPECT_EQ(lf_stats["acquisition"]["acquired"], false);
  EXPECT_EQ(lf_stats["value_format"], "bc1_srgb");  // marble is opaque
  EXPECT_EQ(lf_stats["compression"]["format"], "bc1_srgb");
#endif
  const nlohmann::json manifest = read_json(scene() / "manifest.json");
  for (const auto& o : manifest["objects"])
    if (o["name"] == "teapot") {
      EXPECT_TRUE(o.contains("lightfield"));
      EXPECT_TRUE(o.contains("svbrdf"));
    }

  // The texture statistics record the same, in their "skipped" list and an "auto" section.
  const nlohmann::json floor_stats = read_json(scene() / "floor/texture/stats.json");
  EXPECT_TRUE(skipped_list_names(floor_stats, "light field"));
  EXPECT_FALSE(skipped_list_names(floor_stats, "BRDF fit"));
  EXPECT_FALSE(floor_stats["auto"]["products"]["lightfield"]["needed"].get<bool>());
  const nlohmann::json ball_stats = read_json(scene() / "ball/texture/stats.json");
  EXPECT_TRUE(skipped_list_names(ball_stats, "light field"));
  EXPECT_TRUE(skipped_list_names(ball_stats, "BRDF fit"));
  const nlohmann::json teapot_stats = read_json(scene() / "teapot/texture/stats.json");
  EXPECT_FALSE(skipped_list_names(teapot_stats, "light field"));
  EXPECT_TRUE(skipped_list_names(teapot_stats, "texels outside the UV charts"));

  // And says so on stdout.
  EXPECT_NE(result_.out.find("skipped: view-independent"), std::string::npos) << result_.out;
  EXPECT_NE(result_.out.find("skipped: light-independent"), std::string::npos) << result_.out;
}

TEST_F(AutoCommand, CapsTheTextureOfAFarObjectAtWhatTheClosestCameraResolves) {
  ASSERT_EQ(result_.code, 0) << result_.err;
  // moon: a sphere of radius 0.3, 30 from the target; the eye stays within 12 of the target, so
  // it is at least 17.7 away: a pixel is 2 * 17.7 * tan(22.5 deg) / 720 = 0.0204; 2 pi 0.3 / 0.0204
  // = 93 texels around (128), pi 0.3 / 0.0204 = 46 from pole to pole (64). It asked for 512.
  const nlohmann::json all = read_json(scene() / "auto.json");
  const auto& texture = object_in(all, "moon")["products"]["texture"];
  EXPECT_EQ(texture["requested_resolution"], nlohmann::json::array({512, 512}));
  EXPECT_EQ(texture["resolution"], nlohmann::json::array({128, 64}));
  EXPECT_TRUE(texture["cap"]["applies"].get<bool>());
  const nlohmann::json stats = read_json(scene() / "moon/texture/stats.json");
  EXPECT_EQ(stats["resolution"], nlohmann::json::array({128, 64}));
  EXPECT_TRUE(skipped_list_names(stats, "texture levels finer than 128x64"));
  // Objects the camera can come close to keep their resolution.
  EXPECT_EQ(object_in(all, "floor")["products"]["texture"]["resolution"], nlohmann::json::array({32, 32}));
  // Every object is in the manifest, shown as a texture.
  const nlohmann::json manifest = read_json(scene() / "manifest.json");
  EXPECT_EQ(manifest["objects"].size(), 4u);
}

TEST(AutoCommandInput, BadInputIsOneClearLineAndANonZeroExitWithoutOutputs) {
  const fs::path dir = scratch("bad-input");
  RunResult r = run_bake("auto no-such-scene.json --out out", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("bake: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const fs::path scene = fs::path(SHADEBAKE_SOURCE_DIR) / "tests/auto/scenes/demo_like.json";
  r = run_bake("auto '" + scene.string() + "' --only nobody --out out", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nobody"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace bake::testing
