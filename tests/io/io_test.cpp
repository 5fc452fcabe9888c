// bake_io: atomic writes, images through OpenImageIO, previews and heat maps, scene files with
// their validation messages, and the manifest.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/colour.hpp"
#include "io/image_io.hpp"
#include "io/json_io.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "test_folder.hpp"

namespace fs = std::filesystem;
using namespace io;

namespace {

fs::path scratch(const std::string& name) { return test_support::test_folder(name); }

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// The message a scene document is rejected with ("" when it is accepted).
std::string rejection(const std::string& text, const fs::path& file = "scene.json") {
  try {
    parse_scene(Json::parse(text), file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"({"format": "shadebake-scene", "version": 1, "name": "t",
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "lights": [],
  "models": [{"name": "a", "surface": "sphere", "material": {"shader": "matte"}}]})";

std::string with_model(const std::string& model) {
  return R"({"format": "shadebake-scene", "version": 1, "name": "t",
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "lights": [], "models": [)" +
         model + "]}";
}

}  // namespace

TEST(AtomicFile, ReplacesOnlyWhenComplete) {
  const fs::path dir = scratch("atomic");
  const fs::path f = dir / "out.json";
  write_file_atomically(f, "old");
  EXPECT_EQ(read_file(f), "old");
  {
    AtomicFile pending(f);
    std::ofstream(pending.temporary()) << "half";
    EXPECT_EQ(read_file(f), "old");  // not committed: the old file is intact
  }
  EXPECT_EQ(read_file(f), "old");
  EXPECT_EQ(files_in(dir), 1u);  // and the temporary file is gone
  write_file_atomically(f, "new");
  EXPECT_EQ(read_file(f), "new");
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(Images, ExrRoundTripKeepsFloatsExactly) {
  const fs::path dir = scratch("exr");
  Image img(5, 3, 4);
  for (std::size_t k = 0; k < img.pixels.size(); ++k) img.pixels[k] = 0.1f * static_cast<float>(k) - 2.5f + 1e-7f;
  img.at(4, 2, 3) = -std::numeric_limits<float>::infinity();
  write_exr(dir / "a.exr", img);
  const Image back = read_image(dir / "a.exr");
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  ASSERT_EQ(back.channels, 4);
  EXPECT_EQ(back.pixels, img.pixels);
  Image one(4, 4, 1);
  one.at(1, 2, 0) = 0.25f;
  write_exr(dir / "e.exr", one);
  EXPECT_EQ(read_image(dir / "e.exr").at(1, 2, 0), 0.25f);
  EXPECT_EQ(files_in(dir), 2u);
}

TEST(Images, FailedWriteLeavesTheOldFile) {
  const fs::path dir = scratch("fail");
  Image img(2, 2, 4);
  img.at(0, 0, 0) = 0.5f;
  write_exr(dir / "v.exr", img);
  Image bad;  // zero size: the writer refuses it
  EXPECT_THROW(write_exr(dir / "v.exr", bad), std::runtime_error);
  EXPECT_EQ(read_image(dir / "v.exr").at(0, 0, 0), 0.5f);
  EXPECT_EQ(files_in(dir), 1u);
  EXPECT_THROW(write_exr(dir / "missing-folder" / "v.exr", img), std::runtime_error);
}

TEST(Images, PreviewIsStraightAlphaSrgb) {
  const fs::path dir = scratch("png");
  Image v(3, 1, 4);
  // premultiplied: colour 0.5 at alpha 0.5 is straight colour 1.0
  v.at(0, 0, 0) = 0.5f, v.at(0, 0, 3) = 0.5f;
  v.at(1, 0, 1) = 0.21586f, v.at(1, 0, 3) = 1.0f;  // linear 0.21586 is sRGB 128/255
  v.at(2, 0, 2) = 0.3f;                            // alpha 0: colour dropped
  const Image8 p = preview_from_premultiplied(v);
  EXPECT_EQ(p.pixels[0], 255);
  EXPECT_EQ(p.pixels[3], 128);
  EXPECT_EQ(p.pixels[5], 128);
  EXPECT_EQ(p.pixels[7], 255);
  EXPECT_EQ(p.pixels[10], 0);
  EXPECT_EQ(p.pixels[11], 0);
  write_png(dir / "p.png", p);
  const Image back = read_image(dir / "p.png");  // stored straight, read back raw
  EXPECT_NEAR(back.at(0, 0, 0), 1.0f, 1e-6);
  EXPECT_NEAR(back.at(0, 0, 3), 128 / 255.0f, 1e-6);
  EXPECT_NEAR(back.at(1, 0, 1), 128 / 255.0f, 1e-6);
}

TEST(Images, HeatMapIsMonotoneAndTransparentOutside) {
  std::uint8_t prev[3] = {0, 0, 0};
  int brighter = 0;
  for (int e = -14; e <= 1; ++e) {
    std::uint8_t rgb[3];
    heat_colour(std::ldexp(1.0, e), rgb);
    const int sum = rgb[0] + rgb[1] + rgb[2], prev_sum = prev[0] + prev[1] + prev[2];
    EXPECT_GE(sum, prev_sum);
    brighter += sum > prev_sum;
    std::copy(rgb, rgb + 3, prev);
  }
  EXPECT_GE(brighter, 10);
  Image err(2, 1, 1);
  err.at(0, 0, 0) = 0.1f;
  const Image8 h = heat_map(err, {1, 0});
  EXPECT_EQ(h.pixels[3], 255);
  EXPECT_EQ(h.pixels[7], 0);
}

TEST(Scene, DemoSceneParses) {
  const Scene s = read_scene(fs::path(SHADEBAKE_SOURCE_DIR) / "assets/scenes/demo.json");
  EXPECT_EQ(s.name, "demo");
  ASSERT_EQ(s.models.size(), 4u);
  EXPECT_EQ(s.models[0].surface, "teapot");
  EXPECT_EQ(s.models[0].material.shader, "marble");
  EXPECT_EQ(s.models[0].material.params.at("txtscale"), 2.0);
  EXPECT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[1].type, LightType::Distant);
  ASSERT_TRUE(s.bake.resolution);
  EXPECT_EQ((*s.bake.resolution)[0], 256);
  // Per-model overrides win over the scene's settings.
  const BakeSettings floor = s.models[3].bake.over(s.bake);
  EXPECT_EQ((*floor.resolution)[0], 512);
  EXPECT_EQ(*floor.arith, "aa");
  // translate(-1.2, 0, 0) * scale(0.5)
  EXPECT_DOUBLE_EQ(s.models[0].world_from_object[0][0], 0.5);
  EXPECT_DOUBLE_EQ(s.models[0].world_from_object[3][0], -1.2);
}

TEST(Scene, TransformsComposeTranslateRotateScale) {
  const Json j = Json::parse(R"({"translate": [1, 2, 3], "rotate": [90, 0, 0, 1], "scale": [2, 1, 1]})");
  const glm::dmat4 m = parse_transform(JsonNode(j, "f", "t"));
  const glm::dvec4 p = m * glm::dvec4(1, 0, 0, 1);  // scaled to (2,0,0), rotated to (0,2,0), moved
  EXPECT_NEAR(p.x, 1, 1e-12);
  EXPECT_NEAR(p.y, 4, 1e-12);
  EXPECT_NEAR(p.z, 3, 1e-12);
}

TEST(Scene, RejectsBadInputWithOneLineMessages) {
  EXPECT_EQ(rejection(kMinimal), "");
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {R"({"format": "shadebake-scene", "version": 1})", "scene.json: (top level): missing required key 'name'"},
      {R"({"format": "other", "version": 1})", "scene.json: format: expected \"shadebake-scene\""},
      {R"({"format": "shadebake-scene", "version": 2})", "scene.json: version: unsupported version"},
      {with_model(R"({"name": "a", "surface": "sphere", "material": {"shader": "matte"}, "transfrom": {}})"),
       "scene.json: models[0].transfrom: unknown key (expected one of: name, surface, gltf, transform, material, "
       "bake)"},
      {with_model(R"({"name": "a", "material": {"shader": "matte"}})"),
       "scene.json: models[0]: give exactly one of \"surface\""},
      {with_model(R"({"name": "a", "surface": "sphere", "gltf": "x.gltf", "material": {"shader": "matte"}})"),
       "scene.json: models[0]: give exactly one of"},
      {with_model(R"({"name": "a", "gltf": "nowhere.gltf", "material": {"shader": "matte"}})"),
       "scene.json: models[0].gltf: no such file: nowhere.gltf"},
      // A model path stays inside the scene file's folder, like every path an input names.
      {with_model(R"({"name": "a", "gltf": "../outside.gltf", "material": {"shader": "matte"}})"),
       "scene.json: models[0].gltf: '../outside.gltf' resolves to"},
      {with_model(R"({"name": "a", "gltf": "/etc/passwd", "material": {"shader": "matte"}})"),
       "scene.json: models[0].gltf: '/etc/passwd' is an absolute path"},
      {with_model(R"({"name": "a/b", "surface": "sphere", "material": {"shader": "matte"}})"),
       "scene.json: models[0].name: names may use"},
      {with_model(R"({"name": "a", "surface": "sphere", "material": {"shader": 3}})"),
       "scene.json: models[0].material.shader: expected a string, got number"},
      {with_model(R"({"name": "a", "surface": "sphere", "material": {"shader": "m", "params": {"Kd": "x"}}})"),
       "scene.json: models[0].material.params.Kd: expected a number or an array of numbers"},
      {with_model(R"({"name": "a", "surface": "sphere", "material": {"shader": "m", "opacity": [1, 2, 1]}})"),
       "scene.json: models[0].material.opacity: unknown key (expected one of: name, shader, params, shader_transform)"},
      {with_model(R"({"name": "a", "surface": "s", "material": {"shader": "m"}, "bake": {"resolution": 0}})"),
       "scene.json: models[0].bake.resolution: resolution must be between 1 and 16384 texels"},
      {with_model(R"({"name": "a", "surface": "s", "material": {"shader": "m"}, "bake": {"arith": "fp"}})"),
       "scene.json: models[0].bake.arith: expected \"aa\", \"ia\" or \"ps\", got \"fp\""},
      {with_model(R"({"name": "a", "surface": "s", "material": {"shader": "m"}, "bake": {"tolerance": -1}})"),
       "scene.json: models[0].bake.tolerance: tolerance must be > 0"},
      {with_model(R"({"name": "a", "surface": "s", "material": {"shader": "m"}, "transform": {"scale": 0}})"),
       "scene.json: models[0].transform.scale: scale factors must not be zero"},
      {with_model(
           R"({"name": "a", "surface": "s", "material": {"shader": "m"}}, {"name": "a", "surface": "s", "material": {"shader": "m"}})"),
       "scene.json: models[1].name: duplicate model name \"a\""},
      {with_model(""), "scene.json: models: a scene needs at least one model"},
      {R"({"format": "shadebake-scene", "version": 1, "name": "t", "camera": {"eye": [0, 0, 5], "target": [0, 0, 5]}, "lights": [], "models": []})",
       "scene.json: camera: eye and target must differ"},
      {R"({"format": "shadebake-scene", "version": 1, "name": "t", "camera": {"eye": [0, 5, 0], "target": [0, 0, 0]}, "lights": [], "models": []})",
       "scene.json: camera: the default up [0, 1, 0] is parallel to the view direction"},
      {R"({"format": "shadebake-scene", "version": 1, "name": "t", "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
          "lights": [{"type": "spot"}], "models": []})",
       "scene.json: lights[0].type: unknown light type \"spot\" (expected ambient, distant or point)"},
      {R"({"format": "shadebake-scene", "version": 1, "name": "t", "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
          "lights": [{"type": "distant", "direction": [0, 0, 0]}], "models": []})",
       "scene.json: lights[0].direction: direction must not be zero"},
      {R"({"format": "shadebake-scene", "version": 1, "name": "t", "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
          "lights": [{"type": "point", "position": [0, 0, 1], "color": [1, -1, 0]}], "models": []})",
       "scene.json: lights[0].color: colour components must be >= 0"},
  };
  for (const Case& c : cases) {
    const std::string got = rejection(c.text);
    EXPECT_EQ(got.substr(0, c.message.size()), c.message) << "got: " << got;
    EXPECT_EQ(got.find('\n'), std::string::npos);
  }
}

TEST(Scene, SyntaxErrorsNameLineAndColumn) {
  const fs::path dir = scratch("syntax");
  write_file_atomically(dir / "bad.json", "{\n  \"name\": \"x\",\n  \"version\" 1\n}\n");
  try {
    read_scene(dir / "bad.json");
    FAIL() << "accepted a broken file";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.json:3:"), std::string::npos) << m;
    EXPECT_NE(m.find("invalid JSON"), std::string::npos) << m;
  }
  EXPECT_THROW(read_scene(dir / "absent.json"), InputError);
}

TEST(Manifest, RoundTrip) {
  const fs::path dir = scratch("manifest");
  Manifest m;
  m.scene = "demo";
  m.camera = default_camera();
  m.lights = default_lights();
  ManifestObject o;
  o.name = "teapot";
  o.material = "blue_marble";
  o.shader = "marble";
  o.gltf = "teapot/model.gltf";
  o.texture = {"teapot/texture/value.exr", "teapot/texture/error.exr", "teapot/texture/stats.json"};
  m.objects.push_back(o);
  write_manifest(dir / "manifest.json", m);
  const Json j = read_json_file(dir / "manifest.json");
  EXPECT_EQ(j["format"], "shadebake-bake");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["lights"][1]["type"], "distant");
  EXPECT_EQ(j["lights"][1]["direction"].size(), 3u);
  EXPECT_FALSE(j["lights"][0].contains("direction"));
  EXPECT_EQ(j["objects"][0]["display"], "texture");
  const Manifest back = read_manifest(dir / "manifest.json");
  EXPECT_EQ(back.objects.at(0).texture.error, "teapot/texture/error.exr");
  EXPECT_EQ(back.lights.at(1).direction, m.lights.at(1).direction);
  EXPECT_EQ(back.camera.eye, m.camera.eye);
  // A missing required key is an error naming it.
  write_file_atomically(dir / "broken.json",
                        R"({"format": "shadebake-bake", "version": 1, "scene": "x", "lights": []})");
  try {
    read_manifest(dir / "broken.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing required key 'objects'"), std::string::npos) << e.what();
  }
}

// The one reader of the format serves the viewer too: camera, lights, material, shader and
// display are optional (the viewer frames the scene itself, "texture" is the default display),
// and what the viewer could not show is an error naming the object.
TEST(Manifest, OptionalKeysTakeTheirDefaultsAndDisplayModesNeedTheirEntries) {
  const fs::path dir = scratch("manifest-optional");
  write_file_atomically(dir / "manifest.json",
                        R"({"format": "shadebake-bake", "version": 1,
                          "objects": [{"name": "a", "gltf": "a/model.gltf", "texture": {"value": "a/value.exr"}},
                                      {"name": "b", "gltf": "b/model.gltf", "display": "gltf"}]})");
  const Manifest m = read_manifest(dir / "manifest.json");
  EXPECT_FALSE(m.has_camera);
  EXPECT_TRUE(m.lights.empty());
  EXPECT_EQ(m.scene, dir.filename().string());
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(m.objects[0].display, "texture");
  EXPECT_EQ(m.objects[0].texture.value, "a/value.exr");
  EXPECT_TRUE(m.objects[0].texture.error.empty());
  EXPECT_EQ(m.objects[1].display, "gltf");
  const std::pair<const char*, const char*> bad[] = {
      {R"({"name": "c", "gltf": "c.gltf"})", "object 'c' is shown as \"texture\" but has no \"texture\" entry"},
      {R"({"name": "c", "gltf": "c.gltf", "display": "lightfield"})", "has no \"lightfield\" entry"},
      {R"({"name": "c", "gltf": "c.gltf", "display": "hologram"})", "unknown display mode 'hologram'"},
  };
  for (const auto& [object, message] : bad) {
    write_file_atomically(dir / "bad.json",
                          std::string(R"({"format": "shadebake-bake", "version": 1, "objects": [)") + object + "]}");
    try {
      read_manifest(dir / "bad.json");
      ADD_FAILURE() << object;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  write_file_atomically(dir / "fov.json", R"({"format": "shadebake-bake", "version": 1, "camera": {"eye": [0, 0, 1],
      "target": [0, 0, 0], "fov_y_deg": 180}, "objects": [{"name": "b", "gltf": "b.gltf", "display": "gltf"}]})");
  EXPECT_THROW(read_manifest(dir / "fov.json"), InputError);
}
