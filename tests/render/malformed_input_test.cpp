// Malformed inputs are rejected with a clear one-line message and a
// non-zero exit status, never a crash, and no output image is written.
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>

namespace {

namespace fs = std::filesystem;
using namespace reftest;
using nlohmann::json;

fs::path samples() { return fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples"; }

struct Case {
  std::string name;
  std::function<fs::path(const fs::path& dir)> make;  // builds the input in `dir`, returns what to open
  std::string expected;                               // a phrase the message must contain
};

// A small valid glTF, broken by `edit` (JSON and/or the .bin).
fs::path broken_gltf(const fs::path& dir, const std::function<void(json&, std::vector<std::uint8_t>&)>& edit) {
  const fs::path file = dir / "model.gltf";
  std::vector<std::uint8_t> bin;
  json g = gltf_json(file, uv_sphere(8, 4, 1.0f), GltfOptions{}, bin);
  edit(g, bin);
  write_text(file, g.dump(1));
  write_bytes(dir / "model.bin", bin);
  return file;
}

fs::path copy_box_textured(const fs::path& dir) {
  for (const char* f : {"BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"})
    fs::copy_file(samples() / "BoxTextured/glTF" / f, dir / f);
  return dir / "BoxTextured.gltf";
}

fs::path bake_folder(const fs::path& dir) {
  BakeObject o;
  o.mesh = uv_sphere(8, 4, 1.0f);
  o.value = test_pattern(16, 8);
  write_bake_folder(dir, {o});
  return dir;
}

void truncate(const fs::path& file, std::uintmax_t size) { fs::resize_file(file, size); }

std::vector<Case> cases() {
  return {
      {"missing_gltf", [](const fs::path& d) { return d / "nothing.gltf"; }, "file not found"},
      {"malformed_json",
       [](const fs::path& d) {
         write_text(d / "bad.gltf", R"({"asset": {"version": "2.0"}, "meshes": [ )");
         return d / "bad.gltf";
       },
       "malformed glTF"},
      {"truncated_bin",
       [](const fs::path& d) {
         const auto f = copy_box_textured(d);
         truncate(d / "BoxTextured0.bin", 200);
         return f;
       },
       "BoxTextured0.bin"},
      {"missing_bin",
       [](const fs::path& d) {
         const auto f = copy_box_textured(d);
         fs::remove(d / "BoxTextured0.bin");
         return f;
       },
       "BoxTextured0.bin"},
      {"truncated_glb",
       [](const fs::path& d) {
         fs::copy_file(samples() / "BoxTextured/glTF-Binary/BoxTextured.glb", d / "box.glb");
         truncate(d / "box.glb", fs::file_size(d / "box.glb") / 2);
         return d / "box.glb";
       },
       "malformed glTF"},
      {"buffer_view_past_buffer",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>& bin) {
           // The file is cut, but its header still claims the full length: tinygltf checks the
           // file size; make the JSON agree so only the view bounds are wrong.
           bin.resize(bin.size() / 2);
           g["buffers"][0]["byteLength"] = bin.size();
         });
       },
       "truncated"},
      {"index_out_of_range",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>& bin) {
           const int acc = g["meshes"][0]["primitives"][0]["indices"];
           const std::size_t offset = g["bufferViews"][int(g["accessors"][acc]["bufferView"])]["byteOffset"];
           const std::uint16_t bad = 60000;
           std::memcpy(&bin[offset + 2], &bad, 2);
         });
       },
       "out of range"},
      {"sparse_index_out_of_range",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>& bin) {
           // Substitute one position through a sparse accessor whose index is past the end.
           const std::size_t at = bin.size();
           const std::uint32_t index = 9999;
           const float value[3] = {0, 2, 0};
           bin.resize(at + 16);
           std::memcpy(&bin[at], &index, 4);
           std::memcpy(&bin[at + 4], value, 12);
           g["buffers"][0]["byteLength"] = bin.size();
           g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", 4}});
           g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at + 4}, {"byteLength", 12}});
           const int n = int(g["bufferViews"].size());
           g["accessors"][0]["sparse"] = {{"count", 1},
                                          {"indices", {{"bufferView", n - 2}, {"componentType", 5125}}},
                                          {"values", {{"bufferView", n - 1}}}};
         });
       },
       "sparse index"},
      {"position_wrong_type",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>&) { g["accessors"][0]["type"] = "VEC2"; });
       },
       "expected VEC3"},
      {"position_wrong_component_type",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>&) { g["accessors"][0]["componentType"] = 5121; });
       },
       "component type"},
      {"accessor_past_view",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>&) {
           g["accessors"][0]["count"] = int(g["accessors"][0]["count"]) * 4;
         });
       },
       "runs past the end"},
      {"missing_buffer_view",
       [](const fs::path& d) {
         return broken_gltf(d, [](json& g, std::vector<std::uint8_t>&) { g["accessors"][0]["bufferView"] = 42; });
       },
       "does not exist"},
      {"missing_texture",
       [](const fs::path& d) {
         const auto f = copy_box_textured(d);
         fs::remove(d / "CesiumLogoFlat.png");
         return f;
       },
       "missing texture"},
      {"corrupt_texture",
       [](const fs::path& d) {
         const auto f = copy_box_textured(d);
         write_text(d / "CesiumLogoFlat.png", "this is not a PNG file at all");
         return f;
       },
       "corrupt image"},
      {"folder_without_manifest", [](const fs::path& d) { return d; }, "no manifest.json"},
      {"manifest_without_gltf_key",
       [](const fs::path& d) {
         bake_folder(d);
         json m = json::parse(std::ifstream(d / "manifest.json"));
         m["objects"][0].erase("gltf");
         write_text(d / "manifest.json", m.dump());
         return d;
       },
       "missing required key 'gltf'"},
      {"manifest_wrong_format",
       [](const fs::path& d) {
         bake_folder(d);
         json m = json::parse(std::ifstream(d / "manifest.json"));
         m["format"] = "something-else";
         write_text(d / "manifest.json", m.dump());
         return d;
       },
       "not a shadebake bake manifest"},
      {"missing_value_exr",
       [](const fs::path& d) {
         bake_folder(d);
         fs::remove(d / "ball" / "texture" / "value.exr");
         return d;
       },
       "value.exr: image file not found"},
      {"scene_without_bake_output",
       [](const fs::path& d) {
         write_text(d / "lonely.json", R"({"name": "lonely-scene-without-output", "objects": []})");
         return d / "lonely.json";
       },
       "no bake output for scene"},
  };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class MalformedInput : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedInput, IsRejectedWithOneClearLine) {
  const Case& c = GetParam();
  const fs::path dir = fresh_dir("malformed-" + c.name);
  const fs::path input = c.make(dir);
  const fs::path out = dir / "never.png";
  const ProcessResult r = run_viewer({input.string(), "--headless", "--validate", "--out", out.string()});
  ASSERT_FALSE(r.signaled) << r.describe();
  EXPECT_EQ(r.exit_code, 2) << r.describe();  // bad input
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.describe();
  EXPECT_EQ(err[0].rfind("viewer: error: ", 0), 0u) << err[0];
  EXPECT_NE(err[0].find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << err[0];
  EXPECT_FALSE(fs::exists(out));
  std::printf("%s -> %s\n", c.name.c_str(), err[0].c_str());
}

INSTANTIATE_TEST_SUITE_P(Cases, MalformedInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
