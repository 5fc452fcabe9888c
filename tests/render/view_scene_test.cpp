// Reading bake output folders, manifests and scene files (bake/io/README.md).
#include "test_scenes.hpp"

#include "render/load_error.hpp"
#include "render/view_scene.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

reftest::BakeObject ball(const std::string& name, bool holes) {
  reftest::BakeObject o;
  o.name = name;
  o.mesh = reftest::uv_sphere(16, 8, 0.5f);
  o.value = holes ? reftest::holes_pattern(32, 16) : reftest::test_pattern(32, 16);
  o.error = reftest::error_pattern(32, 16);
  o.blend = holes;
  return o;
}

TEST(ViewScene, ReadsABakeOutputFolder) {
  const auto dir = reftest::fresh_dir("scene-folder");
  reftest::write_bake_folder(dir, {ball("solid", false), ball("screen", true)},
                             json{{"eye", {0, 1, 3}}, {"target", {0, 0.5, 0}}, {"up", {0, 1, 0}}, {"fov_y_deg", 40}});
  const render::ViewScene s = render::load_view_scene(dir);
  ASSERT_EQ(s.objects.size(), 2u);
  const auto& solid = s.objects[0];
  EXPECT_EQ(solid.name, "solid");
  EXPECT_EQ(solid.display, render::DisplayMode::Texture);
  ASSERT_TRUE(solid.texture);
  EXPECT_EQ(solid.texture->value.width, 32);
  EXPECT_NEAR(solid.texture->max_error, std::exp2(-12.0f + 12.0f * (15.5f / 16.0f - 0.5f) * 2.0f), 1e-6f);
  EXPECT_FALSE(solid.translucent(render::DisplayMode::Texture));
  EXPECT_TRUE(solid.texture->fully_opaque);
  EXPECT_TRUE(s.objects[1].translucent(render::DisplayMode::Texture));
  EXPECT_FALSE(s.objects[1].texture->fully_opaque);
  auto stat = [&](const std::string& key) {
    for (const auto& [k, v] : solid.texture->stats)
      if (k == key) return v;
    return std::string("(missing)");
  };
  EXPECT_EQ(stat("tolerance"), "0.001");
  EXPECT_EQ(stat("area_samples_per_level"), "[1, 4, 16, 40]");
  EXPECT_EQ(stat("levels[1]"), "level 1, area_samples 4");  // a table: one line per row, file order
  ASSERT_TRUE(s.camera);
  EXPECT_DOUBLE_EQ(s.camera->fov_y_deg, 40.0);
  EXPECT_EQ(solid.available_modes(), (std::vector{render::DisplayMode::Texture, render::DisplayMode::Gltf}));
}

TEST(ViewScene, SceneFileFindsItsBakeOutputByName) {
  const auto dir = reftest::fresh_dir("scene-file");
  reftest::write_bake_folder(dir / "out" / "demo2", {ball("b", false)});
  reftest::write_text(dir / "demo2.json", json{{"name", "demo2"}, {"objects", json::array()}}.dump());
  const render::ViewScene s = render::load_view_scene(dir / "demo2.json", dir / "out");
  EXPECT_EQ(s.objects.size(), 1u);
  EXPECT_THROW(render::load_view_scene(dir / "demo2.json", dir / "elsewhere"), render::LoadError);
}

// Every display mode is implemented now: an object shown in a mode whose entry is missing is a
// one-line error naming the mode, and unknown keys are still ignored.
TEST(ViewScene, DisplayModeWithoutItsEntryIsAOneLineError) {
  for (const char* mode : {"lightfield", "svbrdf"}) {
    SCOPED_TRACE(mode);
    const auto dir = reftest::fresh_dir(std::string("scene-") + mode);
    const auto manifest = reftest::write_bake_folder(dir, {ball("b", false)});
    json m = json::parse(std::ifstream(manifest));
    m["objects"][0]["display"] = mode;
    m["objects"][0]["unknown_key"] = 3;  // ignored
    reftest::write_text(manifest, m.dump());
    try {
      render::load_view_scene(dir);
      FAIL() << "no error";
    } catch (const render::LoadError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("shown as \"") + mode + "\" but has no"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

TEST(ViewScene, UnknownKeysAreIgnored) {
  const auto dir = reftest::fresh_dir("scene-unknown-key");
  const auto manifest = reftest::write_bake_folder(dir, {ball("b", false)});
  json m = json::parse(std::ifstream(manifest));
  m["objects"][0]["unknown_key"] = 3;
  m["unknown_top_level"] = {1, 2};
  reftest::write_text(manifest, m.dump());
  const render::ViewScene s = render::load_view_scene(dir);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].display, render::DisplayMode::Texture);
  EXPECT_TRUE(s.warnings.empty());
}

// The BRDF mode shows a fixed number of distant and point lights (glsl::kSvbrdfMaxLights, the
// size the GLSL is compiled with): a scene with more loads them all, without a warning of its own
// (the renderer warns once when it draws them: svbrdf_lights_test).
TEST(ViewScene, LightsBeyondWhatTheBrdfModeShowsAreAllLoaded) {
  const auto dir = reftest::fresh_dir("scene-many-lights");
  const auto manifest = reftest::write_bake_folder(dir, {ball("b", false)});
  json m = json::parse(std::ifstream(manifest));
  m["lights"] = json::array({{{"type", "ambient"}, {"intensity", 0.2}}});
  for (int i = 0; i < 9; ++i) m["lights"].push_back({{"type", "distant"}, {"direction", {0.0, -1.0, -0.1 * i}}});
  reftest::write_text(manifest, m.dump());
  const render::ViewScene nine = render::load_view_scene(dir);
  EXPECT_TRUE(nine.warnings.empty());
  ASSERT_EQ(nine.lights.size(), 10u);
  EXPECT_EQ(nine.lights[0].type, render::SceneLight::Type::Ambient);
  EXPECT_EQ(nine.lights[9].type, render::SceneLight::Type::Distant);
}

TEST(ViewScene, MissingRequiredKeysAreOneLineErrors) {
  const auto dir = reftest::fresh_dir("scene-bad");
  const auto manifest = reftest::write_bake_folder(dir, {ball("b", false)});
  json m = json::parse(std::ifstream(manifest));
  m["objects"][0].erase("gltf");
  reftest::write_text(manifest, m.dump());
  try {
    render::load_view_scene(dir);
    FAIL() << "no error";
  } catch (const render::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("missing required key 'gltf'"), std::string::npos) << e.what();
  }
}

// Paths a manifest names stay inside its folder, under the same rule as glTF URIs: a
// valid bake folder beside it ("elsewhere") would load without the rule.
TEST(ViewScene, ManifestPathsOutsideTheFolderAreRefused) {
  struct Case {
    std::string name;
    std::function<void(json&, const fs::path&)> edit;
    std::string shown;  // the refused path as the error names it
  };
  const std::vector<Case> cases = {
      {"gltf-dotdot", [](json& o, const fs::path&) { o["gltf"] = "../elsewhere/b/model.gltf"; },
       "../elsewhere/b/model.gltf"},
      {"gltf-absolute",
       [](json& o, const fs::path& dir) { o["gltf"] = (dir / "elsewhere" / "b" / "model.gltf").string(); },
       "is an absolute path"},
      {"gltf-symlink",
       [](json& o, const fs::path& dir) {
         fs::create_directory_symlink(dir / "elsewhere" / "b", dir / "scene" / "link");
         o["gltf"] = "link/model.gltf";
       },
       "link/model.gltf"},
      {"texture-dotdot", [](json& o, const fs::path&) { o["texture"]["value"] = "../elsewhere/b/texture/value.exr"; },
       "../elsewhere/b/texture/value.exr"},
      {"texture-stats", [](json& o, const fs::path&) { o["texture"]["stats"] = "../elsewhere/b/texture/stats.json"; },
       "../elsewhere/b/texture/stats.json"},
      {"lightfield-container",
       [](json& o, const fs::path&) {
         o["lightfield"] = {{"container", "../elsewhere/lightfield.sblf"}};
       },
       "../elsewhere/lightfield.sblf"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto dir = fs::canonical(reftest::fresh_dir("manifest-confined-" + c.name));
    const auto manifest = reftest::write_bake_folder(dir / "scene", {ball("b", false)});
    reftest::write_bake_folder(dir / "elsewhere", {ball("b", false)});
    json m = json::parse(std::ifstream(manifest));
    c.edit(m["objects"][0], dir);
    reftest::write_text(manifest, m.dump());
    try {
      render::load_view_scene(dir / "scene");
      ADD_FAILURE() << "no error";
    } catch (const render::LoadError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("refused path"), std::string::npos) << what;
      EXPECT_NE(what.find(c.shown), std::string::npos) << what;
      EXPECT_NE(what.find("the folder '" + (dir / "scene").string() + "'"), std::string::npos) << what;
    }
  }
}

}  // namespace

// A texture's files from two different bakes (an interrupted copy, a hand-mixed folder) are
// refused by name, not drawn.
TEST(ViewScene, TextureFilesFromDifferentBakesAreRefused) {
  struct Case {
    std::string name;
    std::function<void(const fs::path& texture)> mix;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"error-size", [](const fs::path& t) { reftest::write_exr(t / "error.exr", reftest::error_pattern(16, 8)); },
       "error.exr is 16x8 but"},
      {"stats-resolution",
       [](const fs::path& t) {
         reftest::write_text(t / "stats.json", json{{"resolution", {64, 32}}, {"tolerance", 0.001}}.dump());
       },
       "stats.json records 64x32 but"},
      {"stats-resolution-malformed",
       [](const fs::path& t) {
         reftest::write_text(t / "stats.json", json{{"resolution", "32x16"}}.dump());
       },
       "\"resolution\" must be [width, height]"}};
  for (const Case& c : cases) {
    const auto dir = reftest::fresh_dir("mixed-" + c.name);
    reftest::write_bake_folder(dir, {ball("b", false)});
    EXPECT_NO_THROW(render::load_view_scene(dir)) << c.name << ": the unmixed folder loads";
    c.mix(dir / "b" / "texture");
    try {
      render::load_view_scene(dir);
      ADD_FAILURE() << c.name << ": a mixed folder was accepted";
    } catch (const render::LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << c.name << ": " << e.what();
    }
  }
  // The recorded resolution that matches is accepted.
  const auto dir = reftest::fresh_dir("mixed-none");
  reftest::write_bake_folder(dir, {ball("b", false)});
  reftest::write_text(dir / "b" / "texture" / "stats.json", json{{"resolution", {32, 16}}}.dump());
  EXPECT_NO_THROW(render::load_view_scene(dir));
}
