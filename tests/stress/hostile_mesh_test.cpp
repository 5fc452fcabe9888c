// Stress: hostile glTF meshes (degenerate and zero-UV-area triangles, NaN and infinite
// positions, texture coordinates and normals, indices out of range) through the real `bake
// texture` command with several shaders and arithmetics, and through both glTF loaders (bake's
// surface::load_gltf_mesh and the viewer's render::load_gltf). Each must give a clear one-line
// error and exit 2, or bake sound texels (texel_checks.hpp) with what went wrong flagged; never
// crash. Under the debug preset the children are sanitised builds too.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <nlohmann/json.hpp>

#include "../bake/bake_runner.hpp"
#include "hostile_gltf.hpp"
#include "render/gltf_model.hpp"
#include "render/load_error.hpp"
#include "surface/gltf_io.hpp"

namespace {

using bake::testing::fs::path;
namespace fs = std::filesystem;

// The four planes of a texture folder back in TextureBuffers form (states from the error map is
// not possible, so a texel counts as baked where its value or bounds are not all zero).
std::vector<float> read_rgba(const fs::path& p, int& w, int& h) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) throw std::runtime_error("cannot open " + p.string());
  const OIIO::ImageSpec& spec = in->spec();
  w = spec.width;
  h = spec.height;
  std::vector<float> px(static_cast<std::size_t>(w) * h * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data());
  return px;
}

void check_texture_folder(const fs::path& folder) {
  int w = 0, h = 0;
  const std::vector<float> value = read_rgba(folder / "value.exr", w, h);
  const std::vector<float> lower = read_rgba(folder / "lower.exr", w, h);
  const std::vector<float> upper = read_rgba(folder / "upper.exr", w, h);
  const nlohmann::json stats = nlohmann::json::parse(bake::testing::slurp(folder / "stats.json"));
  std::int64_t unbounded = 0;
  for (std::size_t q = 0; q < value.size(); ++q) {
    ASSERT_FALSE(std::isnan(value[q]) || std::isnan(lower[q]) || std::isnan(upper[q])) << folder << " texel " << q / 4;
    ASSERT_TRUE(std::isfinite(value[q])) << folder << " texel " << q / 4;
    ASSERT_LE(lower[q], value[q]) << folder << " texel " << q / 4;
    ASSERT_LE(value[q], upper[q]) << folder << " texel " << q / 4;
    unbounded += !std::isfinite(lower[q]) || !std::isfinite(upper[q]);
  }
  if (unbounded > 0) {
    EXPECT_FALSE(stats["flags"].empty()) << folder << ": unbounded texels without a flag";
    EXPECT_GT(stats["texels"]["non_finite"].get<std::int64_t>(), 0) << folder;
  }
}

// Each test writes the catalogue into its own folder (bake::testing::scratch): ctest runs the tests
// as parallel processes, and a shared folder would be wiped by one test's set-up under the other's
// feet.
class HostileMeshes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = bake::testing::scratch("meshes");
    for (const auto& m : shadebake::stress::hostile_meshes())
      shadebake::stress::write_gltf(m, dir_ / (m.name + ".gltf"));
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(HostileMeshes, BakeRejectsWithOneLineOrBakesSoundTexels) {
  int rejected = 0, baked = 0;
  for (const auto& m : shadebake::stress::hostile_meshes()) {
    // bumpmap (normals and their derivatives: the most exposed to bad geometry) with every
    // arithmetic, and one arithmetic each for the other shaders (each run is a bake process).
    const std::pair<const char*, const char*> runs[] = {{"bumpmap", "aa"}, {"bumpmap", "ia"}, {"bumpmap", "ps"},
                                                        {"matte", "aa"},   {"marble", "ia"},  {"checker", "ps"}};
    for (const auto& [shader, arith] : runs) {
      SCOPED_TRACE(m.name + " " + shader + " " + arith);
      const std::string out = std::string("out-") + m.name + "-" + shader + "-" + arith;
      const auto r = bake::testing::run_bake("texture --model " + m.name + ".gltf --shader " + shader + " --arith " +
                                                 arith + " --res 16 --spp 4 --quiet --out " + out,
                                             dir_);
      ASSERT_TRUE(r.code == 0 || r.code == 2) << "exit " << r.code << "\n" << r.err;
      if (r.code == 2) {
        EXPECT_EQ(r.err.rfind("bake: error: ", 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        ++rejected;
        continue;
      }
      ++baked;
      check_texture_folder(dir_ / out / (m.name + "-" + shader) / m.name / "texture");
      fs::remove_all(dir_ / out);
    }
  }
  // Both outcomes occur: the catalogue holds files that must be rejected (an index out of range)
  // and files that bake around their bad triangles.
  EXPECT_GT(rejected, 0);
  EXPECT_GT(baked, 0);
}

TEST_F(HostileMeshes, BothLoadersRejectWithOneLineOrLoad) {
  for (const auto& m : shadebake::stress::hostile_meshes()) {
    SCOPED_TRACE(m.name);
    const fs::path p = dir_ / (m.name + ".gltf");
    try {
      const surface::TriangleMesh mesh = surface::load_gltf_mesh(p.string());
      for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size());
      EXPECT_EQ(mesh.texcoords.size(), mesh.positions.size());
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    try {
      const render::Model model = render::load_gltf(p);
      for (const auto& mesh : model.meshes)
        for (const auto& prim : mesh.primitives)
          for (std::uint32_t i : prim.indices) ASSERT_LT(i, prim.vertices.size());
    } catch (const render::LoadError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
