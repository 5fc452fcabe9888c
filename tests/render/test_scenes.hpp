// Test inputs written from scratch: a UV sphere as glTF (JSON + .bin, written directly so that
// malformed variants are easy to make), procedural textures as EXR, and bake output folders in
// the format of bake/io/README.md.
#pragma once

#include "cpu_reference.hpp"

#include "render/image.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace reftest {

struct TestMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<std::uint32_t> indices;
};

// Counter-clockwise seen from outside; u around (+X towards -Z), v from the north pole (t = 0).
TestMesh uv_sphere(int segments, int rings, float radius);

enum class Indices { U8, U16, U32, None };

struct GltfOptions {
  Indices indices = Indices::U16;
  bool normals = true;
  std::string base_color_uri;  // relative to the glTF file; empty: no texture
  bool blend = false;          // alphaMode BLEND
  bool double_sided = false;
  glm::vec3 translation{0.0f};  // of the one node
};

// The glTF JSON for `mesh` (buffers in <stem>.bin beside it). Returned, not written, so a test can
// break it before writing; write_gltf writes it and the .bin.
nlohmann::json gltf_json(const std::filesystem::path& file, const TestMesh& mesh, const GltfOptions& options,
                         std::vector<std::uint8_t>& bin);
void write_gltf(const std::filesystem::path& file, const TestMesh& mesh, const GltfOptions& options);
void write_text(const std::filesystem::path& file, const std::string& text);
void write_bytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes);

std::vector<RefTriangle> triangles_of(const TestMesh& mesh, bool double_sided,
                                      glm::dvec3 translation = glm::dvec3(0.0));

// Opaque, colourful, with detail from a few texels (so mip levels matter) to the whole texture.
render::Image test_pattern(int width, int height);
// Premultiplied, with holes (alpha 0), opaque bands and soft ramps between them.
render::Image holes_pattern(int width, int height);
// One channel: 0 on the top half (t < 0.5), then 2^-12 rising geometrically to 1 at t = 1.
render::Image error_pattern(int width, int height);

void write_exr(const std::filesystem::path& file, const render::Image& image);

struct BakeObject {
  std::string name = "ball";
  TestMesh mesh;
  render::Image value;  // RGBA premultiplied
  render::Image error;  // optional
  bool blend = false;
  GltfOptions gltf;  // base_color_uri and blend are filled in
};

// <dir>/manifest.json and one folder per object (model.gltf + model.bin, texture/value.exr,
// error.exr, stats.json, preview.png). Returns the manifest path.
std::filesystem::path write_bake_folder(const std::filesystem::path& dir, const std::vector<BakeObject>& objects,
                                        const nlohmann::json& camera = nullptr);

// A fresh, empty folder of the running test case, <build>/test-output/<case>/<name>
// (test_support::test_folder): never shared with another case. Throws outside a running test.
std::filesystem::path fresh_dir(const std::string& name);

}  // namespace reftest
