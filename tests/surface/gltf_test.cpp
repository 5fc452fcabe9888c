// glTF meshes in UV space (real files: the shared Khronos samples and files written here), the
// UV-space queries against brute force, and glTF output read back.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "surface/gltf_io.hpp"
#include "surface/mesh_surface.hpp"
#include "surface/teapot.hpp"
#include "test_folder.hpp"

namespace {

using namespace surface;
using shading::Vec3;
namespace fs = std::filesystem;

const std::string kSamples = std::string(SHADEBAKE_SHARED_DIR) + "/gltf-samples/";

fs::path temp_dir(const std::string& name) { return test_support::test_folder(name); }

TEST(GltfRead, BoxTexturedAllThreeContainers) {
  for (const char* f : {"BoxTextured/glTF/BoxTextured.gltf", "BoxTextured/glTF-Binary/BoxTextured.glb",
                        "BoxTextured/glTF-Embedded/BoxTextured.gltf"}) {
    TriangleMesh m = load_gltf_mesh(kSamples + f);
    EXPECT_EQ(m.triangle_count(), 12u) << f;
    EXPECT_EQ(m.positions.size(), 24u) << f;
    double lo = 1e9, hi = -1e9;
    for (size_t i = 0; i < m.positions.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        lo = std::min(lo, m.positions[i][c]);
        hi = std::max(hi, m.positions[i][c]);
      }
      EXPECT_NEAR(shading::length(m.normals[i]), 1.0, 1e-6);
    }
    EXPECT_NEAR(lo, -0.5, 1e-6);
    EXPECT_NEAR(hi, 0.5, 1e-6);
    // Winding agrees with the normals after the node matrix.
    for (size_t t = 0; t < m.triangle_count(); ++t) {
      auto a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
           c = m.positions[m.indices[3 * t + 2]];
      EXPECT_GT(shading::dot(shading::cross(b - a, c - a), m.normals[m.indices[3 * t]]), 0) << f << " tri " << t;
    }
  }
}

TEST(GltfRead, ClearErrors) {
  try {
    load_gltf_mesh(kSamples + "Box/glTF-Embedded/Box.gltf");
    FAIL() << "Box has no TEXCOORD_0";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("TEXCOORD_0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_gltf_mesh("/nonexistent/file.gltf"), std::runtime_error);
}

// A small model written here: a quad as a triangle strip with u8 indices, no normals, texcoords
// as normalised u16, under a parent node with translation/rotation/scale, and a sparse accessor
// moving one position.
fs::path write_custom_model() {
  fs::path dir = temp_dir("custom");
  std::vector<unsigned char> bin;
  auto put = [&](const void* p, size_t n) {
    const unsigned char* c = static_cast<const unsigned char*>(p);
    bin.insert(bin.end(), c, c + n);
    while (bin.size() % 4) bin.push_back(0);
  };
  float pos[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  uint16_t uv[] = {0, 65535, 65535, 65535, 0, 0, 65535, 0};  // (0,1) (1,1) (0,0) (1,0)
  uint8_t idx[] = {0, 1, 2, 3};
  uint8_t sparse_idx[] = {3};
  float sparse_val[] = {2, 1, 0};  // moves vertex 3 to (2, 1, 0)
  size_t o_pos = bin.size();
  put(pos, sizeof pos);
  size_t o_uv = bin.size();
  put(uv, sizeof uv);
  size_t o_idx = bin.size();
  put(idx, sizeof idx);
  size_t o_si = bin.size();
  put(sparse_idx, sizeof sparse_idx);
  size_t o_sv = bin.size();
  put(sparse_val, sizeof sparse_val);
  std::ofstream(dir / "custom.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
  using nlohmann::json;
  json j = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes",
       {{{"children", {1}}, {"translation", {0, 0, 5}}, {"scale", {2, 2, 2}}},
        {{"mesh", 0}, {"rotation", {0, 0.7071067811865476, 0, 0.7071067811865476}}}}},
      {"meshes",
       {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}, {"mode", 5}}}}}}},
      {"buffers", {{{"uri", "custom.bin"}, {"byteLength", bin.size()}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", o_pos}, {"byteLength", sizeof pos}},
        {{"buffer", 0}, {"byteOffset", o_uv}, {"byteLength", sizeof uv}},
        {{"buffer", 0}, {"byteOffset", o_idx}, {"byteLength", sizeof idx}},
        {{"buffer", 0}, {"byteOffset", o_si}, {"byteLength", sizeof sparse_idx}},
        {{"buffer", 0}, {"byteOffset", o_sv}, {"byteLength", sizeof sparse_val}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {2, 1, 0}},
         {"sparse",
          {{"count", 1}, {"indices", {{"bufferView", 3}, {"componentType", 5121}}}, {"values", {{"bufferView", 4}}}}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}},
        {{"bufferView", 2}, {"componentType", 5121}, {"count", 4}, {"type", "SCALAR"}}}}};
  std::ofstream(dir / "custom.gltf") << j.dump(1);
  return dir / "custom.gltf";
}

TEST(GltfRead, StripsU8IndicesSparseTransformsAndFlatNormals) {
  TriangleMesh m = load_gltf_mesh(write_custom_model().string());
  ASSERT_EQ(m.triangle_count(), 2u);  // strip of 4 indices
  ASSERT_EQ(m.positions.size(), 6u);  // flat normals: corners per triangle
  // Rotation of 90 degrees about +Y maps x to -z; then scale 2 and translate z by 5.
  bool found = false;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    if (std::abs(p.y - 2.0) < 1e-9 && std::abs(p.z - (5.0 - 4.0)) < 1e-9) found = true;  // sparse vertex (2,1,0)
    EXPECT_NEAR(std::abs(m.normals[i].x), 1.0, 1e-12);  // the quad's face normal, now along x
    EXPECT_GE(m.texcoords[i][0], 0.0);
    EXPECT_LE(m.texcoords[i][0], 1.0);
  }
  EXPECT_TRUE(found) << "the sparse accessor's moved vertex";
  // Strip winding keeps both triangles facing the same way.
  auto face = [&](size_t t) {
    auto a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
         c = m.positions[m.indices[3 * t + 2]];
    return shading::cross(b - a, c - a);
  };
  EXPECT_GT(shading::dot(face(0), face(1)), 0);
}

TEST(MeshSurface, AffineInsideTrianglesReproducesVertices) {
  MeshSurface surf(load_gltf_mesh(kSamples + "Cube/Cube.gltf"));
  ASSERT_GT(surf.piece_count(), 0u);
  const TriangleMesh& m = surf.mesh();
  for (PieceId p = 0; p < surf.piece_count(); ++p) {
    const MeshPiece& T = surf.piece(p);
    for (int k = 0; k < 3; ++k) {
      uint32_t vi = m.indices[3 * T.source_triangle + k];
      Geometry<double> g = surf.geometry(p, T.uv[k][0], T.uv[k][1]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(g.P[c].v, m.positions[vi][c], 1e-9);
        EXPECT_NEAR(g.N[c].v, m.normals[vi][c], 1e-9);
      }
    }
    // dP/du, dP/dv are the constant coefficients.
    Geometry<double> g = surf.geometry(p, 0.3, 0.4);
    EXPECT_EQ(g.P.x.du, T.Pa.x);
    EXPECT_EQ(g.P.y.dv, T.Pb.y);
    EXPECT_EQ(g.s.du, 1.0);
  }
}

TEST(MeshSurface, QueriesMatchBruteForce) {
  // The teapot's tessellation as a mesh: thousands of triangles in 32 charts.
  MeshSurface surf(make_teapot()->tessellate(12));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-0.05, 1.05), w(0.0, 0.05);
  int inside = 0, outside = 0;
  for (int k = 0; k < 3000; ++k) {
    double s = d(rng), t = d(rng);
    std::optional<PieceId> hit = surf.piece_at(s, t);
    bool brute = false;
    for (PieceId p = 0; p < surf.piece_count(); ++p) brute = brute || triangle_contains(surf.piece(p).uv, s, t);
    EXPECT_EQ(hit.has_value(), brute) << s << " " << t;
    if (hit) {
      EXPECT_TRUE(triangle_contains(surf.piece(*hit).uv, s, t));
    }
    (brute ? inside : outside)++;
    Rect r{s, t, s + w(rng), t + w(rng)};
    std::vector<PieceId> got;
    surf.pieces_overlapping(r, got);
    std::vector<PieceId> want;
    for (PieceId p = 0; p < surf.piece_count(); ++p)
      if (triangle_overlaps_rect(surf.piece(p).uv, r)) want.push_back(p);
    EXPECT_EQ(got, want);
    EXPECT_EQ(surf.outside_all_charts(r), want.empty());
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 100);  // gutters, empty atlas cells, beyond [0, 1]
}

TEST(TriangleRect, OverlapCases) {
  std::array<std::array<double, 2>, 3> tri = {{{0, 0}, {1, 0}, {0, 1}}};
  EXPECT_TRUE(triangle_overlaps_rect(tri, {0.1, 0.1, 0.2, 0.2}));
  EXPECT_TRUE(triangle_overlaps_rect(tri, {-1, -1, 2, 2}));         // contains the triangle
  EXPECT_FALSE(triangle_overlaps_rect(tri, {0.6, 0.6, 0.9, 0.9}));  // beyond the hypotenuse
  EXPECT_TRUE(triangle_overlaps_rect(tri, {0.5, 0.5, 0.9, 0.9}));   // touches it
  EXPECT_FALSE(triangle_overlaps_rect(tri, {1.1, 0, 1.2, 0.1}));
}

TEST(GltfWrite, RoundTripWithUnlitTexture) {
  auto teapot = make_teapot();
  TriangleMesh m = teapot->tessellate(6);
  fs::path dir = temp_dir("write");
  GltfWriteOptions opt;
  opt.base_color_uri = "texture/preview.png";
  opt.unlit = true;
  opt.blend = true;
  opt.name = "teapot";
  write_gltf(m, (dir / "model.gltf").string(), opt);
  ASSERT_TRUE(fs::exists(dir / "model.bin"));
  EXPECT_FALSE(fs::exists(dir / "model.gltf.tmp"));
  nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "model.gltf"));
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["images"][0]["uri"], "texture/preview.png");
  EXPECT_TRUE(j["materials"][0]["extensions"].contains("KHR_materials_unlit"));
  EXPECT_EQ(j["materials"][0]["alphaMode"], "BLEND");
  EXPECT_EQ(j["extensionsUsed"][0], "KHR_materials_unlit");
  // tinygltf reads it back (the image is referenced, not needed for the mesh).
  TriangleMesh back = load_gltf_mesh((dir / "model.gltf").string());
  ASSERT_EQ(back.positions.size(), m.positions.size());
  ASSERT_EQ(back.indices, m.indices);
  for (size_t i = 0; i < m.positions.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(back.positions[i][c], m.positions[i][c], 1e-6);
      EXPECT_NEAR(back.normals[i][c], m.normals[i][c], 1e-6);
    }
  for (size_t i = 0; i < m.texcoords.size(); ++i) EXPECT_NEAR(back.texcoords[i][1], m.texcoords[i][1], 1e-6);
}

TEST(GltfWrite, FailureLeavesExistingFileAlone) {
  fs::path dir = temp_dir("keep");
  std::ofstream(dir / "model.gltf") << "old";
  TriangleMesh empty;
  EXPECT_THROW(write_gltf(empty, (dir / "model.gltf").string()), std::runtime_error);
  std::ifstream f(dir / "model.gltf");
  std::string s;
  f >> s;
  EXPECT_EQ(s, "old");
}

}  // namespace
