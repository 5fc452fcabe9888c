// Replays every kept fuzz input (tests/fuzz/regressions/<target>/: inputs that once crashed a
// loader or made it fail uncleanly) and every seed through the loaders, without the fuzzer: each
// must load, or be rejected with the loader's own error type and a one-line message. A crash or
// another exception fails the test (under the debug preset, so does any ASan/UBSan report).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_entries.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const fs::path& dir, bool recursive) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  auto keep = [&](const fs::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() != ".md") files.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir)) keep(e);
  else
    for (const auto& e : fs::directory_iterator(dir)) keep(e);
  std::sort(files.begin(), files.end());
  return files;
}

// Kept inputs of a kind ("seeds", "regressions") for a target. The glTF seeds also take the shared
// Khronos samples (test inputs read where they are, as the fuzz script's corpus does).
std::vector<fs::path> inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> files = files_in(fs::path(SHADEBAKE_FUZZ_DIR) / kind / target, false);
  if (kind == "seeds" && target == "gltf")
    for (const fs::path& p : files_in(fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples", true))
      if (p.extension() == ".gltf" || p.extension() == ".glb") files.push_back(p);
  return files;
}

std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using Loader = shadebake::fuzz::Outcome (*)(const std::uint8_t*, std::size_t);

int replay(const std::string& kind, const std::string& target, Loader load) {
  int n = 0;
  for (const fs::path& p : inputs(kind, target)) {
    SCOPED_TRACE(p.string());
    const std::vector<std::uint8_t> b = bytes(p);
    shadebake::fuzz::Outcome o;
    EXPECT_NO_THROW(o = load(b.data(), b.size()));
    if (!o.loaded) {
      EXPECT_TRUE(shadebake::fuzz::clean_message(o.message)) << "unclean rejection: '" << o.message << "'";
    }
    ++n;
  }
  return n;
}

// Seeds and regressions are kept per format (seeds/gltf, regressions/manifest, ...): an input kept
// for one loader of a format is replayed through every loader of that format.
TEST(FuzzRegressions, GltfInputsLoadOrAreRejectedCleanly) {
  for (Loader load : {Loader{shadebake::fuzz::load_gltf_bake}, Loader{shadebake::fuzz::load_gltf_viewer}}) {
    EXPECT_GT(replay("seeds", "gltf", load), 0);
    replay("regressions", "gltf", load);
  }
}

TEST(FuzzRegressions, SceneInputsLoadOrAreRejectedCleanly) {
  EXPECT_GT(replay("seeds", "scene", shadebake::fuzz::load_scene), 0);
  replay("regressions", "scene", shadebake::fuzz::load_scene);
}

TEST(FuzzRegressions, ManifestInputsLoadOrAreRejectedCleanly) {
  for (Loader load : {Loader{shadebake::fuzz::load_manifest_bake}, Loader{shadebake::fuzz::load_manifest_viewer}}) {
    EXPECT_GT(replay("seeds", "manifest", load), 0);
    replay("regressions", "manifest", load);
  }
}

TEST(FuzzRegressions, LightFieldInputsLoadOrAreRejectedCleanly) {
  EXPECT_GT(replay("seeds", "lightfield", shadebake::fuzz::load_light_field), 0);
  replay("regressions", "lightfield", shadebake::fuzz::load_light_field);
  for (const fs::path& p : inputs("seeds", "lightfield")) {  // the seeds are valid containers
    const std::vector<std::uint8_t> b = bytes(p);
    EXPECT_TRUE(shadebake::fuzz::load_light_field(b.data(), b.size()).loaded) << p;
  }
}

// The seeds hold good files too: the entry points really load them (the replay would pass
// vacuously if every input were rejected).
TEST(FuzzRegressions, GoodSeedsLoad) {
  const fs::path seeds = fs::path(SHADEBAKE_FUZZ_DIR) / "seeds",
                 shared = fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples";
  for (const auto& [file, load] :
       {std::pair{shared / "BoxTextured/glTF-Binary/BoxTextured.glb", Loader{shadebake::fuzz::load_gltf_bake}},
        std::pair{shared / "BoxTextured/glTF-Embedded/BoxTextured.gltf", Loader{shadebake::fuzz::load_gltf_bake}},
        std::pair{seeds / "gltf/quad.gltf", Loader{shadebake::fuzz::load_gltf_bake}},
        std::pair{seeds / "gltf/quad.gltf", Loader{shadebake::fuzz::load_gltf_viewer}},
        std::pair{shared / "BoxTextured/glTF-Binary/BoxTextured.glb", Loader{shadebake::fuzz::load_gltf_viewer}},
        std::pair{seeds / "scene/demo.json", Loader{shadebake::fuzz::load_scene}},
        std::pair{seeds / "manifest/texture.json", Loader{shadebake::fuzz::load_manifest_bake}},
        std::pair{seeds / "manifest/texture.json", Loader{shadebake::fuzz::load_manifest_viewer}},
        std::pair{seeds / "manifest/all_modes.json", Loader{shadebake::fuzz::load_manifest_bake}},
        std::pair{seeds / "manifest/all_modes.json", Loader{shadebake::fuzz::load_manifest_viewer}}}) {
    const std::vector<std::uint8_t> b = bytes(file);
    ASSERT_FALSE(b.empty()) << file;
    const shadebake::fuzz::Outcome o = load(b.data(), b.size());
    EXPECT_TRUE(o.loaded) << file << ": " << o.message;
  }
}

}  // namespace
