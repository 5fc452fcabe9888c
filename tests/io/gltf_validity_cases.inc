// glTF checks both loaders make, shared by bake's reader (tests/surface) and the
// viewer's loader (tests/render). Included after gltf_confinement_cases.inc, with the same
// load_error(), and load_notes() (the loader's notes and the largest x of the loaded geometry);
// needs <nlohmann/json.hpp> and <cmath>.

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

// tinygltf 2.7 reads a negative size as 0: the file would be read from other bytes than meant.
TEST(GltfValidity, NegativeOffsetsLengthsStridesAndCountsAreRefused) {
  struct Case {
    const char* name;
    void (*edit)(nlohmann::json&);
    const char* expected;
  };
  const Case cases[] = {
      {"accessor_offset", [](nlohmann::json& d) { d["accessors"][2]["byteOffset"] = -8; },
       "accessors[2].byteOffset is -8: a byte offset, length, stride or count cannot be negative"},
      {"view_offset", [](nlohmann::json& d) { d["bufferViews"][1]["byteOffset"] = -36; },
       "bufferViews[1].byteOffset is -36"},
      {"view_length", [](nlohmann::json& d) { d["bufferViews"][0]["byteLength"] = -1; }, "bufferViews[0].byteLength is -1"},
      {"view_stride", [](nlohmann::json& d) { d["bufferViews"][0]["byteStride"] = -12; }, "bufferViews[0].byteStride is -12"},
      {"accessor_count", [](nlohmann::json& d) { d["accessors"][0]["count"] = -3; }, "accessors[0].count is -3"},
      {"fractional_offset", [](nlohmann::json& d) { d["accessors"][0]["byteOffset"] = 0.5; },
       "accessors[0].byteOffset is 0.5, not a non-negative integer"},
      {"sparse_offset",
       [](nlohmann::json& d) {
         d["accessors"][0]["sparse"] = {{"count", 1},
                                        {"indices", {{"bufferView", 3}, {"byteOffset", -2}, {"componentType", 5123}}},
                                        {"values", {{"bufferView", 0}}}};
       },
       "accessors[0].sparse.indices.byteOffset is -2"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    nlohmann::json doc = validity::document();
    c.edit(doc);
    const std::string e = load_error(validity::write(std::string("negative_") + c.name, doc));
    EXPECT_TRUE(confinement::has(e, c.expected)) << e;
  }
}

// Neither program applies morph targets: a shape at non-zero default weights is refused by name.
TEST(GltfValidity, NonZeroMorphTargetWeightsAreRefusedByName) {
  auto with_target = [] {
    nlohmann::json doc = validity::document();
    doc["meshes"][0]["name"] = "blob";
    doc["meshes"][0]["primitives"][0]["targets"] = nlohmann::json::array({{{"POSITION", 1}}});
    return doc;
  };
  nlohmann::json mesh = with_target();
  mesh["meshes"][0]["weights"] = {0.5};
  std::string e = load_error(validity::write("morph_mesh", mesh));
  EXPECT_TRUE(confinement::has(e, "meshes[0] ('blob') has morph target weights [0.5]: applying morph targets is not supported")) << e;
  nlohmann::json node = with_target();
  node["nodes"][0]["weights"] = {1.0};
  node["nodes"][0]["name"] = "face";
  e = load_error(validity::write("morph_node", node));
  EXPECT_TRUE(confinement::has(e, "nodes[0] ('face') has morph target weights [1.0]")) << e;
  // Zero weights are the base shape: loaded.
  nlohmann::json zero = with_target();
  zero["meshes"][0]["weights"] = {0.0};
  EXPECT_EQ(load_error(validity::write("morph_zero", zero)), "");
}

// A skinned mesh is read in its bind pose (its node's translation is not applied), and said so.
TEST(GltfValidity, SkinnedMeshIsReadInItsBindPoseWithANote) {
  nlohmann::json doc = validity::document();
  doc["nodes"] = nlohmann::json::array({{{"mesh", 0}, {"skin", 0}, {"name", "body"}, {"translation", {5, 0, 0}}},
                                        {{"name", "root_joint"}}});
  doc["scenes"][0]["nodes"] = {0, 1};
  doc["skins"] = nlohmann::json::array({{{"joints", {1}}}});
  const fs::path file = validity::write("skinned", doc);
  ASSERT_EQ(load_error(file), "");
  const auto loaded = load_notes(file);
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_TRUE(confinement::has(loaded.notes[0], "nodes[0] ('body') is a skinned mesh: read in its bind pose")) << loaded.notes[0];
  EXPECT_DOUBLE_EQ(loaded.max_x, 1.0);  // the stored positions, not moved by 5
  // The same node without the skin is moved by its translation, and no note is given.
  doc["nodes"][0].erase("skin");
  doc.erase("skins");
  const auto plain = load_notes(validity::write("unskinned", doc));
  EXPECT_TRUE(plain.notes.empty());
  EXPECT_DOUBLE_EQ(plain.max_x, 6.0);
}
