// The confinement cases of issue 12, shared by bake's glTF reader (tests/surface) and the viewer's
// loader (tests/render) so that both programs face the same files. The including file defines,
// before including this one:
//   std::string load_error(const fs::path& gltf)       the loader's error message, "" if it loaded
//   std::vector<fs::path> load_opened(const fs::path& gltf)  every file the loader opened
// and has `namespace fs = std::filesystem;`, <gtest/gtest.h>, <fstream>, <string>, <vector> and
// "test_folder.hpp". Each case writes only into its own folder (test_support::test_folder):
// <case>/model/ (the model's folder) and <case>/outside/ (a valid copy of the same files, which a
// loader without the rule would happily read).

namespace confinement {

// One triangle: 3 float3 positions then 3 float2 texcoords (60 bytes).
inline std::string triangle_bin() {
  const float data[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};
  return std::string(reinterpret_cast<const char*>(data), sizeof data);
}

// A 1x1 RGB PNG (written by zlib; any decoder reads it).
inline std::string pixel_png() {
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
      0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00, 0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00,
      0x0c, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8, 0xdf, 0xc0, 0x00, 0x00, 0x04, 0x01, 0x01, 0x80, 0xc5,
      0x2a, 0x18, 0x5d, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  return std::string(reinterpret_cast<const char*>(png), sizeof png);
}

inline std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= unsigned(static_cast<unsigned char>(bytes[i + 2]));
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[v & 63] : '=';
  }
  return out;
}

inline void write_file(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

// A fresh folder `name` of the running test case, with model/tri.bin, model/pixel.png and the same
// files in outside/.
inline fs::path case_dir(const std::string& name) {
  const fs::path dir = test_support::test_folder(name);
  for (const char* sub : {"model", "outside"}) {
    write_file(dir / sub / "tri.bin", triangle_bin());
    write_file(dir / sub / "pixel.png", pixel_png());
  }
  return dir;
}

// model/model.gltf naming `buffer_uri` for the triangle and, if given, `image_uri` as the base
// colour texture of its material.
inline fs::path write_model(const fs::path& dir, const std::string& buffer_uri, const std::string& image_uri = "") {
  auto quoted = [](const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    return q + "\"";
  };
  std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "buffers": [{"uri": )" + quoted(buffer_uri) + R"(, "byteLength": 60}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1})";
  if (!image_uri.empty()) {
    json += R"(, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
  "textures": [{"source": 0}],
  "images": [{"uri": )" + quoted(image_uri) + "}]}";
  } else {
    json += "}]}]}";
  }
  const fs::path gltf = dir / "model" / "model.gltf";
  write_file(gltf, json);
  return gltf;
}

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The error's way of naming a path: in single quotes (appended, not `"'" + s`, which GCC 12's
// -Wrestrict misreads).
inline std::string quoted_name(const std::string& s) {
  std::string q(1, '\'');
  q.append(s);
  q.push_back('\'');
  return q;
}

}  // namespace confinement

// The refusal must be an error that says what was refused and why.
#define EXPECT_REFUSED(error, uri_shown, why)                                           \
  do {                                                                                  \
    const std::string e_ = (error);                                                     \
    EXPECT_TRUE(confinement::has(e_, confinement::quoted_name(uri_shown))) << e_;       \
    EXPECT_TRUE(confinement::has(e_, why)) << e_;                                       \
  } while (0)

TEST(GltfConfinement, BufferDotDotUriIsRefused) {
  const fs::path dir = confinement::case_dir("buffer_dotdot");
  const std::string e = load_error(confinement::write_model(dir, "../outside/tri.bin"));
  EXPECT_REFUSED(e, "../outside/tri.bin", "outside the folder '" + fs::canonical(dir / "model").string() + "'");
}

TEST(GltfConfinement, BufferPercentEncodedUriIsRefused) {
  // tinygltf percent-decodes before joining: %2E%2E is `..`.
  const fs::path dir = confinement::case_dir("buffer_percent");
  const std::string e = load_error(confinement::write_model(dir, "%2E%2E/outside/tri.bin"));
  EXPECT_REFUSED(e, "../outside/tri.bin", "outside the folder");
}

TEST(GltfConfinement, BufferAbsoluteUriIsRefused) {
  const fs::path dir = confinement::case_dir("buffer_absolute");
  const std::string target = fs::canonical(dir / "outside" / "tri.bin").string();
  const std::string e = load_error(confinement::write_model(dir, target));
  EXPECT_REFUSED(e, target, "is an absolute path");
}

TEST(GltfConfinement, BufferSymlinkOutOfTheFolderIsRefused) {
  const fs::path dir = confinement::case_dir("buffer_symlink");
  fs::create_symlink(fs::canonical(dir / "outside" / "tri.bin"), dir / "model" / "link.bin");
  const std::string e = load_error(confinement::write_model(dir, "link.bin"));
  EXPECT_REFUSED(e, "link.bin", "resolves to '" + fs::canonical(dir / "outside" / "tri.bin").string() + "', outside");
}

TEST(GltfConfinement, ImageDotDotUriIsRefused) {
  const fs::path dir = confinement::case_dir("image_dotdot");
  const std::string e = load_error(confinement::write_model(dir, "tri.bin", "../outside/pixel.png"));
  EXPECT_REFUSED(e, "../outside/pixel.png", "outside the folder");
}

TEST(GltfConfinement, ImagePercentEncodedUriIsRefused) {
  const fs::path dir = confinement::case_dir("image_percent");
  const std::string e = load_error(confinement::write_model(dir, "tri.bin", "%2E%2E/outside/pixel.png"));
  EXPECT_REFUSED(e, "../outside/pixel.png", "outside the folder");
}

TEST(GltfConfinement, ImageAbsoluteUriIsRefused) {
  const fs::path dir = confinement::case_dir("image_absolute");
  const std::string target = fs::canonical(dir / "outside" / "pixel.png").string();
  const std::string e = load_error(confinement::write_model(dir, "tri.bin", target));
  EXPECT_REFUSED(e, target, "is an absolute path");
}

TEST(GltfConfinement, ImageSymlinkOutOfTheFolderIsRefused) {
  const fs::path dir = confinement::case_dir("image_symlink");
  // A symlinked folder: the escape is in a directory component, not the file itself.
  fs::create_directory_symlink(fs::canonical(dir / "outside"), dir / "model" / "textures");
  const std::string e = load_error(confinement::write_model(dir, "tri.bin", "textures/pixel.png"));
  EXPECT_REFUSED(e, "textures/pixel.png", "', outside the folder");
}

TEST(GltfConfinement, DataUrisStillLoadAndOpenNothingElse) {
  const fs::path dir = confinement::case_dir("data_uris");
  const fs::path gltf = confinement::write_model(
      dir, "data:application/octet-stream;base64," + confinement::base64(confinement::triangle_bin()),
      "data:image/png;base64," + confinement::base64(confinement::pixel_png()));
  EXPECT_EQ(load_error(gltf), "");
  const std::vector<fs::path> opened = load_opened(gltf);
  ASSERT_EQ(opened.size(), 1u);
  EXPECT_EQ(opened[0], fs::canonical(gltf));
}

TEST(GltfConfinement, EveryOpenedPathIsInsideTheFolder) {
  // Recorded by the loader's own file callbacks: what it really opened, not what it was given.
  // Names that wander but stay inside (`sub/../`, a symlink to a file in the folder) still load.
  const fs::path dir = confinement::case_dir("opened_inside");
  fs::create_directories(dir / "model" / "sub");
  fs::create_symlink("../pixel.png", dir / "model" / "sub" / "pixel_link.png");
  const fs::path gltf = confinement::write_model(dir, "sub/../tri.bin", "sub/pixel_link.png");
  EXPECT_EQ(load_error(gltf), "");
  const std::vector<fs::path> opened = load_opened(gltf);
  const fs::path folder = fs::canonical(dir / "model");
  EXPECT_EQ(opened, (std::vector<fs::path>{folder / "model.gltf", folder / "tri.bin", folder / "pixel.png"}));
  for (const fs::path& p : opened) {
    const auto rel = p.lexically_relative(folder);
    EXPECT_FALSE(rel.empty() || *rel.begin() == "..") << p << " is outside " << folder;
  }
}
