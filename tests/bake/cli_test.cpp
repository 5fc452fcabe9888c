// The `bake texture` command as a user meets it: help, the outputs of bake/io/README.md,
// and bad input rejected with one clear line and a non-zero exit, without touching old outputs.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include "bake_runner.hpp"
#include "io/image_io.hpp"
#include "io/manifest.hpp"

using namespace bake::testing;

namespace {
const char* kArith = "aa";
}  // namespace

TEST(Cli, Help) {
  const fs::path dir = scratch("help");
  const RunResult top = run_bake("--help", dir);
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("texture"), std::string::npos);
  const RunResult sub = run_bake("texture --help", dir);
  EXPECT_EQ(sub.code, 0);
  for (const char* option :
       {"--model", "--shader", "--param", "--res", "--tol", "--arith", "--spp", "--threads", "--out"})
    EXPECT_NE(sub.out.find(option), std::string::npos) << option;
}

// --param repeats, one name=value per occurrence (CLI11's expected(1) once allowed only one in all).
// Kd = 0 leaves matte's constant ambient term only, so every texel's bound is only the outward
// rounding to float (about 1e-8) instead of the diffuse term's variation (about 0.1); the second
// occurrence must have reached the shader for that.
TEST(Cli, ParamRepeats) {
  const fs::path dir = scratch("params");
  const RunResult r =
      run_bake("texture --model sphere --shader matte --res 16 --quiet --param Ka=0.5 --param Kd=0 --out o", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto stats = nlohmann::json::parse(slurp(dir / "o" / "sphere-matte" / "sphere" / "texture" / "stats.json"));
  EXPECT_LT(stats["largest_bound"].get<double>(), 1e-6);
  const RunResult lit =
      run_bake("texture --model sphere --shader matte --res 16 --quiet --param Ka=0.5 --out lit", dir);
  ASSERT_EQ(lit.code, 0) << lit.err;
  const auto lit_stats =
      nlohmann::json::parse(slurp(dir / "lit" / "sphere-matte" / "sphere" / "texture" / "stats.json"));
  EXPECT_GT(lit_stats["largest_bound"].get<double>(), 1e-3);  // the diffuse term varies: the test can tell
}

TEST(Cli, WritesTheBakeOutputs) {
  const fs::path dir = scratch("outputs");
  // A small refinement budget: the screen's hole edges are jumps, which would take the default
  // budget on every texel they cross (minutes under the sanitizers).
  const RunResult r =
      run_bake(std::string("texture --model sphere --shader screen --res 128 --spp 4 --quiet --arith ") + kArith +
                   " --param density=0.5 --subtexel 4 --texel-budget 32 --out o",
               dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("area samples"), std::string::npos);
  EXPECT_NE(r.out.find("largest bound"), std::string::npos);
  const fs::path scene = dir / "o" / "sphere-screen";
  for (const char* f :
       {"manifest.json", "sphere/model.gltf", "sphere/model.bin", "sphere/texture/value.exr",
        "sphere/texture/lower.exr", "sphere/texture/upper.exr", "sphere/texture/error.exr", "sphere/texture/error.png",
        "sphere/texture/preview.png", "sphere/texture/stats.json", "sphere/texture/mean_lower.exr",
        "sphere/texture/mean_upper.exr", "sphere/texture/uncertified.png"})
    EXPECT_TRUE(fs::is_regular_file(scene / f)) << f;
  // No temporary files left behind.
  for (const auto& e : fs::recursive_directory_iterator(scene))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();

  const io::Manifest m = io::read_manifest(scene / "manifest.json");
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].shader, "screen");
  EXPECT_EQ(m.objects[0].gltf, "sphere/model.gltf");
  EXPECT_EQ(m.objects[0].texture.value, "sphere/texture/value.exr");
  EXPECT_EQ(m.lights.size(), 2u);

  const auto value = io::read_image(scene / "sphere/texture/value.exr");
  const auto lower = io::read_image(scene / "sphere/texture/lower.exr");
  const auto upper = io::read_image(scene / "sphere/texture/upper.exr");
  const auto error = io::read_image(scene / "sphere/texture/error.exr");
  const auto mean_lower = io::read_image(scene / "sphere/texture/mean_lower.exr");
  const auto mean_upper = io::read_image(scene / "sphere/texture/mean_upper.exr");
  EXPECT_EQ(value.width, 128);
  EXPECT_EQ(value.channels, 4);
  EXPECT_EQ(error.channels, 1);
  const auto preview = io::read_image(scene / "sphere/texture/preview.png");
  EXPECT_EQ(preview.channels, 4);
  int transparent = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      // error.exr: the guaranteed error of the texel's value, the width of its mean bound.
      float w = 0;
      for (int c = 0; c < 4; ++c) {
        EXPECT_LE(lower.at(x, y, c), value.at(x, y, c));
        EXPECT_GE(upper.at(x, y, c), value.at(x, y, c));
        EXPECT_LE(mean_lower.at(x, y, c), value.at(x, y, c));
        EXPECT_GE(mean_upper.at(x, y, c), value.at(x, y, c));
        EXPECT_LE(mean_upper.at(x, y, c) - mean_lower.at(x, y, c), upper.at(x, y, c) - lower.at(x, y, c));
        w = std::max(w, mean_upper.at(x, y, c) - mean_lower.at(x, y, c));
      }
      EXPECT_NEAR(error.at(x, y, 0), w, 1e-6f * (1.0f + w));
      transparent += value.at(x, y, 3) < 0.25f;
    }
  EXPECT_GT(transparent, 0);  // the screen has holes

  const auto stats = nlohmann::json::parse(slurp(scene / "sphere/texture/stats.json"));
  EXPECT_EQ(stats["arith"], kArith);
  EXPECT_EQ(stats["resolution"][0], 128);
  EXPECT_EQ(stats["max_level"], std::string(kArith) == "ps" ? 7 : 11);
  EXPECT_GT(stats["area_samples"].get<long>(), 0);
  EXPECT_FALSE(stats["levels"].empty());
  if (stats["bounds_guaranteed"].get<bool>()) {
    // Certified texels plus the others are the baked ones; the tolerance is the default 1/256.
    EXPECT_EQ(stats["texels"]["certified"].get<long>() + stats["texels"]["uncertified"].get<long>(),
              stats["texels"]["baked"].get<long>());
    EXPECT_EQ(stats["texel_budget"], 32);
    EXPECT_EQ(stats["sub_levels"], 4);
  }

  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadASCIIFromFile(&model, &err, &warn, (scene / "sphere/model.gltf").string())) << err;
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_TRUE(model.materials[0].extensions.count("KHR_materials_unlit"));
  EXPECT_EQ(model.materials[0].alphaMode, "BLEND");  // the screen is partly transparent
  ASSERT_EQ(model.images.size(), 1u);
  EXPECT_EQ(model.images[0].uri, "texture/preview.png");
  EXPECT_TRUE(model.meshes.at(0).primitives.at(0).attributes.count("TEXCOORD_0"));
}

TEST(Cli, BadInputIsRejectedAndOldOutputsStay) {
  const fs::path dir = scratch("bad");
  const std::string good =
      std::string("texture --model plane --shader checker --res 16 --quiet --out o --arith ") + kArith;
  ASSERT_EQ(run_bake(good, dir).code, 0);
  const auto before = snapshot(dir / "o");
  ASSERT_FALSE(before.empty());
  fs::create_directories(dir / "scenes");
  std::ofstream(dir / "scenes" / "broken.json") << "{ \"format\": \"shadebake-scene\", \"version\": 1,,, }";
  std::ofstream(dir / "scenes" / "typo.json")
      << R"({"format": "shadebake-scene", "version": 1, "name": "plane-checker", "camera": {"eye": [0,1,4], "target": [0,0,0]},
             "lights": [], "models": [{"name": "plane", "surface": "plane", "material": {"shader": "checker"}, "bake": {"resolutoin": 8}}]})";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"texture --out o", "give a scene file, or --model and --shader"},
      {"texture --model plane --shader checker --res 0 --out o", "--res"},
      {"texture --model plane --shader checker --res 12x --out o", "--res"},
      {"texture --model plane --shader checker --res abc --out o", "--res"},
      {"texture --model plane --shader checker --tol -1 --out o", "--tol"},
      {"texture --model plane --shader checker --arith fp --out o", "--arith"},
      {"texture --model plane --shader checker --spp 0 --out o", "--spp"},
      {"texture --model plane --shader checkers --out o", "unknown shader 'checkers'"},
      {"texture --model blob --shader checker --out o", "unknown builtin surface \"blob\""},
      {"texture --model missing.gltf --shader checker --out o", "no such file"},
      {"texture --model plane --shader checker --param frequency=abc --out o", "frequency"},
      {"texture --model plane --shader checker --param nosuch=1 --out o", "nosuch"},
      {"texture --model plane --shader checker --param frequency --out o", "--param"},
      {"texture --model plane --shader checker --threads -1 --out o", "--threads"},
      {"texture --model plane --shader checker --frobnicate --out o", "frobnicate"},
      {"texture scenes/broken.json --out o", "invalid JSON"},
      {"texture scenes/typo.json --out o", "models[0].bake.resolutoin: unknown key"},
      {"texture scenes/absent.json --out o", "absent.json"},
      {"texture scenes/typo.json --model plane --out o", "not both"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_bake(c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("bake: error: ", 0), 0u) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << ": " << r.out;
  }
  EXPECT_EQ(snapshot(dir / "o"), before);
}

// `bake texture --model X.gltf` reads only files inside the model's folder: a buffer
// named `../secret.bin` (a valid buffer, so a reader without the rule would bake it) is refused.
TEST(Cli, ModelBufferOutsideItsFolderIsRefused) {
  const fs::path dir = scratch("confined");
  fs::create_directories(dir / "model");
  const float triangle[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};  // 3 positions, 3 texcoords
  std::ofstream(dir / "secret.bin", std::ios::binary).write(reinterpret_cast<const char*>(triangle), sizeof triangle);
  std::ofstream(dir / "model" / "m.gltf") << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}], "buffers": [{"uri": "../secret.bin", "byteLength": 60}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}]})";
  const std::string args = "texture --model model/m.gltf --shader checker --res 16 --quiet --out o --arith ";
  const RunResult r = run_bake(args + kArith, dir);
  EXPECT_NE(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("'../secret.bin' resolves to"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o")) << "nothing baked";  // (o/m-checker/ without the rule)
}

TEST(Cli, SceneFileBakesEveryModel) {
  const fs::path dir = scratch("scene");
  std::ofstream(dir / "two.json") << R"({"format": "shadebake-scene", "version": 1, "name": "two",
      "camera": {"eye": [0, 1, 4], "target": [0, 0, 0]},
      "lights": [{"type": "ambient", "intensity": 0.3}, {"type": "point", "intensity": 5, "position": [1, 2, 2]}],
      "bake": {"resolution": 16, "tolerance": 0.05},
      "models": [{"name": "ball", "surface": "sphere", "material": {"shader": "matte"}},
                 {"name": "ground", "surface": "plane", "material": {"name": "tiles", "shader": "checker"},
                  "bake": {"resolution": [8, 4]}}]})";
  const RunResult r = run_bake(std::string("texture two.json --quiet --out o --arith ") + kArith, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const io::Manifest m = io::read_manifest(dir / "o/two/manifest.json");
  ASSERT_EQ(m.objects.size(), 2u);
  EXPECT_EQ(m.objects[1].material, "tiles");
  EXPECT_EQ(m.lights.size(), 2u);
  EXPECT_EQ(io::read_image(dir / "o/two/ground/texture/value.exr").width, 8);
  EXPECT_EQ(io::read_image(dir / "o/two/ground/texture/value.exr").height, 4);
  EXPECT_EQ(io::read_image(dir / "o/two/ball/texture/value.exr").width, 16);
  // --only re-bakes one object and keeps the other in the manifest.
  const RunResult again =
      run_bake(std::string("texture two.json --only ball --res 8 --quiet --out o --arith ") + kArith, dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(io::read_manifest(dir / "o/two/manifest.json").objects.size(), 2u);
  EXPECT_EQ(io::read_image(dir / "o/two/ball/texture/value.exr").width, 8);
}
