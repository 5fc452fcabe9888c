// The glTF loader against an independent reading of the same files, and the facts each sample
// model exercises (node matrices, instancing, sparse accessors, computed normals, index types).
#include "reference_gltf.hpp"
#include "test_scenes.hpp"

#include "render/gltf_model.hpp"
#include "render/load_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

namespace fs = std::filesystem;

fs::path samples() { return fs::path(SHADEBAKE_SHARED_DIR) / "gltf-samples"; }

std::vector<reftest::RefTriangle> loaded_triangles(const render::Model& m) {
  std::vector<reftest::RefTriangle> out;
  for (const auto& inst : m.instances)
    for (const auto& p : m.meshes[std::size_t(inst.mesh)].primitives) {
      const std::size_t n = p.index_width == render::IndexWidth::None ? p.vertices.size() : p.indices.size();
      for (std::size_t t = 0; t + 2 < n; t += 3) {
        reftest::RefTriangle tri;
        for (int k = 0; k < 3; ++k) {
          const auto& v = p.vertices[p.index_width == render::IndexWidth::None ? t + k : p.indices[t + k]];
          tri.p[k] = glm::dvec3(inst.world * glm::dvec4(glm::dvec3(v.position), 1.0));
          tri.uv[k] = glm::dvec2(v.uv);
        }
        out.push_back(tri);
      }
    }
  return out;
}

void expect_same_triangles(const std::vector<reftest::RefTriangle>& a, const std::vector<reftest::RefTriangle>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(glm::length(a[i].p[k] - b[i].p[k]), 0.0, 1e-5) << "triangle " << i << " vertex " << k;
      EXPECT_NEAR(glm::length(a[i].uv[k] - b[i].uv[k]), 0.0, 1e-6) << "triangle " << i << " vertex " << k;
    }
}

std::vector<fs::path> sample_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(samples()))
    if (e.path().extension() == ".gltf" || e.path().extension() == ".glb") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GltfModel, EverySampleMatchesTheIndependentReader) {
  const auto files = sample_files();
  ASSERT_GE(files.size(), 7u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const render::Model m = render::load_gltf(f);
    expect_same_triangles(loaded_triangles(m), reftest::reference_triangles(f));
    const render::Bounds ref = reftest::bounds_of(reftest::reference_triangles(f));
    EXPECT_NEAR(glm::length(m.bounds.min - ref.min), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(m.bounds.max - ref.max), 0.0, 1e-5);
  }
}

TEST(GltfModel, SimpleMeshesInstancesOneMeshTwice) {
  const render::Model m = render::load_gltf(samples() / "SimpleMeshes/glTF-Embedded/SimpleMeshes.gltf");
  ASSERT_EQ(m.instances.size(), 2u);
  EXPECT_EQ(m.instances[0].mesh, m.instances[1].mesh);
  EXPECT_NE(m.instances[0].world, m.instances[1].world);
}

TEST(GltfModel, BoxAppliesItsNodeMatrixAndKeepsU16Indices) {
  const render::Model m = render::load_gltf(samples() / "Box/glTF-Embedded/Box.gltf");
  ASSERT_EQ(m.instances.size(), 1u);
  EXPECT_NE(m.instances[0].world, glm::dmat4(1.0));
  const auto& p = m.meshes[0].primitives[0];
  EXPECT_EQ(p.index_width, render::IndexWidth::U16);
  EXPECT_FALSE(p.normals_computed);
  EXPECT_EQ(p.triangle_count(), 12u);
  EXPECT_NEAR(m.materials[0].base_color_factor.r, 0.8f, 1e-6f);
}

TEST(GltfModel, SparseAccessorSubstitutesPositions) {
  const render::Model m = render::load_gltf(samples() / "SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf");
  // The base positions are a 7 x 2 grid with y in {0, 1}; the sparse accessor moves vertices 8, 10
  // and 12 to y = 2, 3 and 4.
  EXPECT_DOUBLE_EQ(m.bounds.max.y, 4.0);
  int raised = 0;
  for (const auto& v : m.meshes[0].primitives[0].vertices) raised += v.position.y > 1.5f ? 1 : 0;
  EXPECT_GT(raised, 0);
  const auto& p = m.meshes[0].primitives[0];
  EXPECT_TRUE(p.normals_computed);  // the file has no normals
}

TEST(GltfModel, MissingNormalsAreFlat) {
  const render::Model m =
      render::load_gltf(samples() / "TriangleWithoutIndices/glTF-Embedded/TriangleWithoutIndices.gltf");
  const auto& p = m.meshes[0].primitives[0];
  ASSERT_TRUE(p.normals_computed);
  ASSERT_EQ(p.vertices.size(), 3u);
  EXPECT_EQ(p.index_width, render::IndexWidth::None);
  for (const auto& v : p.vertices) EXPECT_NEAR(glm::length(v.normal - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

TEST(GltfModel, GlbAndEmbeddedAndSeparateFilesLoadTheSameBox) {
  const auto a = loaded_triangles(render::load_gltf(samples() / "BoxTextured/glTF/BoxTextured.gltf"));
  expect_same_triangles(a, loaded_triangles(render::load_gltf(samples() / "BoxTextured/glTF-Binary/BoxTextured.glb")));
  expect_same_triangles(a,
                        loaded_triangles(render::load_gltf(samples() / "BoxTextured/glTF-Embedded/BoxTextured.gltf")));
  const render::Model m = render::load_gltf(samples() / "BoxTextured/glTF-Binary/BoxTextured.glb");
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].width, 211);  // decoded through OpenImageIO from the GLB's buffer view
}

TEST(GltfModel, EveryIndexTypeGivesTheSameTriangles) {
  const auto mesh = reftest::uv_sphere(12, 8, 1.0f);  // few enough vertices for u8 indices
  const auto dir = reftest::fresh_dir("index-types");
  std::vector<std::vector<reftest::RefTriangle>> results;
  for (auto [type, name, width] : {std::tuple{reftest::Indices::U8, "u8", render::IndexWidth::U16},
                                   std::tuple{reftest::Indices::U16, "u16", render::IndexWidth::U16},
                                   std::tuple{reftest::Indices::U32, "u32", render::IndexWidth::U32},
                                   std::tuple{reftest::Indices::None, "none", render::IndexWidth::None}}) {
    reftest::GltfOptions o;
    o.indices = type;
    const auto file = dir / (std::string(name) + ".gltf");
    reftest::write_gltf(file, mesh, o);
    const render::Model m = render::load_gltf(file);
    EXPECT_EQ(m.meshes[0].primitives[0].index_width, width) << name;
    results.push_back(loaded_triangles(m));
  }
  for (std::size_t i = 1; i < results.size(); ++i) expect_same_triangles(results[0], results[i]);
  expect_same_triangles(results[0], reftest::triangles_of(mesh, false));
}

TEST(GltfModel, StripsAndFansBecomeTrianglesWithTheirWinding) {
  const auto dir = reftest::fresh_dir("strip");
  reftest::TestMesh quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  quad.normals.assign(4, {0, 0, 1});
  quad.uvs = {{0, 1}, {1, 1}, {0, 0}, {1, 0}};
  quad.indices = {0, 1, 2, 3};
  std::vector<std::uint8_t> bin;
  auto g = reftest::gltf_json(dir / "strip.gltf", quad, {}, bin);
  g["meshes"][0]["primitives"][0]["mode"] = 5;  // TRIANGLE_STRIP
  reftest::write_text(dir / "strip.gltf", g.dump());
  reftest::write_bytes(dir / "strip.bin", bin);
  const render::Model m = render::load_gltf(dir / "strip.gltf");
  const auto tris = loaded_triangles(m);
  ASSERT_EQ(tris.size(), 2u);
  for (const auto& t : tris)  // both face +Z, like the strip's first triangle
    EXPECT_GT(glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]).z, 0.0);
}

TEST(GltfModel, ErrorsNameTheFile) {
  try {
    render::load_gltf("/nonexistent/model.gltf");
    FAIL() << "no error";
  } catch (const render::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.gltf"), std::string::npos);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

}  // namespace
