// glTF checks both loaders make (issue 12), shared by bake's reader (tests/surface) and the
// viewer's loader (tests/render). Included after gltf_confinement_cases.inc, with the same
// load_error(); needs <nlohmann/json.hpp> and <cmath>.

namespace validity {

// One indexed triangle with normals: positions (0..36), normals (36..72), texcoords (72..96), four
// u16 indices 0 1 2 0 (96..104; the indices accessor uses the first three unless a case says not).
struct Triangle {
  float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  float normals[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  float uvs[6] = {0, 0, 1, 0, 0, 1};
  std::uint16_t indices[4] = {0, 1, 2, 0};

  std::string bytes() const {
    std::string b;
    b.append(reinterpret_cast<const char*>(positions), sizeof positions);
    b.append(reinterpret_cast<const char*>(normals), sizeof normals);
    b.append(reinterpret_cast<const char*>(uvs), sizeof uvs);
    b.append(reinterpret_cast<const char*>(indices), sizeof indices);
    return b;
  }
};

inline nlohmann::json document() {
  using nlohmann::json;
  return json{
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", {0}}}})},
      {"nodes", json::array({{{"mesh", 0}}})},
      {"buffers", json::array({{{"uri", "tri.bin"}, {"byteLength", 104}}})},
      {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                                   {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 36}},
                                   {{"buffer", 0}, {"byteOffset", 72}, {"byteLength", 24}},
                                   {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 8}}})},
      {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                 {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                                 {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}},
                                 {{"bufferView", 3}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}})},
      {"meshes", json::array({{{"primitives", json::array({{{"attributes",
                                                              {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                                                             {"indices", 3}}})}}})}};
}

// A case folder with model/model.gltf (`doc`) and model/tri.bin (`tri`).
inline fs::path write(const std::string& name, const nlohmann::json& doc, const Triangle& tri = {}) {
  const fs::path dir = confinement::case_dir(name);
  confinement::write_file(dir / "model" / "tri.bin", tri.bytes());
  confinement::write_file(dir / "model" / "model.gltf", doc.dump(1));
  return dir / "model" / "model.gltf";
}

}  // namespace validity

TEST(GltfValidity, TheValidTriangleLoads) {
  // The control: every case below changes one thing of this file.
  EXPECT_EQ(load_error(validity::write("valid", validity::document())), "");
}

TEST(GltfValidity, MisalignedByteOffsetIsRefused) {
  nlohmann::json doc = validity::document();
  doc["accessors"][0]["byteOffset"] = 2;  // floats must start on a multiple of 4
  doc["bufferViews"][0]["byteLength"] = 40;
  const std::string e = load_error(validity::write("misaligned", doc));
  EXPECT_TRUE(confinement::has(e, "starts at byte 2 of its buffer, not a multiple of its component size 4")) << e;
}

TEST(GltfValidity, IndexCountThatIsNotAMultipleOfThreeIsRefused) {
  nlohmann::json doc = validity::document();
  doc["accessors"][3]["count"] = 4;
  const std::string e = load_error(validity::write("four_indices", doc));
  EXPECT_TRUE(confinement::has(e, "4 vertices do not make whole triangles")) << e;
}

TEST(GltfValidity, VertexCountThatIsNotAMultipleOfThreeIsRefused) {
  // Non-indexed: four positions, texcoords and normals (the fourth read from the next view's bytes).
  nlohmann::json doc = validity::document();
  doc["meshes"][0]["primitives"][0].erase("indices");
  doc["accessors"].erase(3);
  for (int a = 0; a < 3; ++a) doc["accessors"][a]["count"] = 4;
  doc["bufferViews"][0]["byteLength"] = 48;
  doc["bufferViews"][1]["byteLength"] = 48;
  doc["bufferViews"][2]["byteLength"] = 32;
  const std::string e = load_error(validity::write("four_vertices", doc));
  EXPECT_TRUE(confinement::has(e, "4 vertices do not make whole triangles")) << e;
}

TEST(GltfValidity, NonFinitePositionsNormalsAndTexcoordsAreRefused) {
  const float nan = std::nanf(""), inf = INFINITY;
  struct Case {
    const char* name;
    void (*poison)(validity::Triangle&, float);
    float value;
    const char* attribute;
  };
  const Case cases[] = {
      {"position_nan", [](validity::Triangle& t, float v) { t.positions[4] = v; }, nan, "POSITION"},
      {"position_inf", [](validity::Triangle& t, float v) { t.positions[8] = v; }, -inf, "POSITION"},
      {"normal_nan", [](validity::Triangle& t, float v) { t.normals[2] = v; }, nan, "NORMAL"},
      {"normal_inf", [](validity::Triangle& t, float v) { t.normals[7] = v; }, inf, "NORMAL"},
      {"uv_nan", [](validity::Triangle& t, float v) { t.uvs[5] = v; }, nan, "TEXCOORD_0"},
      {"uv_inf", [](validity::Triangle& t, float v) { t.uvs[0] = v; }, inf, "TEXCOORD_0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    validity::Triangle tri;
    c.poison(tri, c.value);
    const std::string e = load_error(validity::write(c.name, validity::document(), tri));
    EXPECT_TRUE(confinement::has(e, std::string(c.attribute) + ": not a finite number")) << e;
  }
}

TEST(GltfValidity, UnsupportedRequiredExtensionIsNamed) {
  nlohmann::json doc = validity::document();
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const std::string e = load_error(validity::write("draco", doc));
  EXPECT_TRUE(confinement::has(e, "requires the glTF extension KHR_draco_mesh_compression")) << e;
}
