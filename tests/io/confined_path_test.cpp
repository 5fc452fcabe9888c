// The rule itself (bake/io/confined_path): paths a file names stay inside its folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/confined_path.hpp"
#include "test_folder.hpp"

namespace {

namespace fs = std::filesystem;
using namespace io;

// A fresh folder `name` of the running test case, with an empty folder/ in it.
fs::path case_dir(const std::string& name) {
  const fs::path dir = test_support::test_folder(name);
  fs::create_directories(dir / "folder");
  return fs::canonical(dir);
}

std::string refusal(const fs::path& folder, const std::string& uri) {
  try {
    resolve_uri(folder, uri);
    return "";
  } catch (const ConfinementError& e) {
    return e.what();
  }
}

TEST(ConfinedPath, PercentDecoding) {
  EXPECT_EQ(percent_decode("%2E%2e/a%20b"), "../a b");
  EXPECT_EQ(percent_decode("100%"), "100%");  // a lone '%' stays
  EXPECT_EQ(percent_decode("%zz%4"), "%zz%4");
  EXPECT_EQ(percent_decode("a+b"), "a+b");  // '+' is not a space in a URI path
}

TEST(ConfinedPath, DataUris) {
  EXPECT_TRUE(is_data_uri("data:application/octet-stream;base64,AAAA"));
  EXPECT_FALSE(is_data_uri("data.bin"));
}

TEST(ConfinedPath, InsideNamesResolveInside) {
  const fs::path dir = case_dir("inside");
  EXPECT_EQ(resolve_uri(dir / "folder", "a/../b.bin"), dir / "folder" / "b.bin");
  EXPECT_EQ(resolve_uri(dir / "folder", "sub%2Fc.bin"), dir / "folder" / "sub" / "c.bin");
}

TEST(ConfinedPath, EscapesAreRefusedNamingTheUriAndTheFolder) {
  const fs::path dir = case_dir("escapes");
  const fs::path folder = dir / "folder";
  const std::string named = "outside the folder '" + folder.string() + "'";
  EXPECT_NE(refusal(folder, "../x.bin").find("'../x.bin' resolves to '" + (dir / "x.bin").string() + "', " + named),
            std::string::npos);
  EXPECT_NE(refusal(folder, "%2E%2E/x.bin").find("'%2E%2E/x.bin' resolves"), std::string::npos);
  EXPECT_NE(refusal(folder, "/etc/passwd").find("'/etc/passwd' is an absolute path"), std::string::npos);
  EXPECT_NE(refusal(folder, "%2Fetc/passwd").find("is an absolute path"), std::string::npos);
  EXPECT_NE(refusal(folder, "a%00b").find("NUL"), std::string::npos);
  // A sibling whose name starts with the folder's is not inside it.
  EXPECT_NE(refusal(folder, "../folder2/x.bin").find("outside the folder"), std::string::npos);
  // A name that does not exist yet still cannot climb out.
  EXPECT_NE(refusal(folder, "missing/../../x.bin").find("outside the folder"), std::string::npos);
}

TEST(ConfinedPath, SymlinksAreFollowedBeforeTheTest) {
  const fs::path dir = case_dir("symlinks");
  std::ofstream(dir / "secret.bin") << "x";
  fs::create_symlink(dir / "secret.bin", dir / "folder" / "link.bin");
  fs::create_directory_symlink(dir, dir / "folder" / "up");
  EXPECT_NE(refusal(dir / "folder", "link.bin").find("resolves to '" + (dir / "secret.bin").string() + "'"),
            std::string::npos);
  EXPECT_NE(refusal(dir / "folder", "up/secret.bin").find("outside the folder"), std::string::npos);
}

TEST(ConfinedPath, ConfinedFilesReadsTheFileAndInsideOnly) {
  const fs::path dir = case_dir("files");
  std::ofstream(dir / "folder" / "m.gltf") << "{}";
  std::ofstream(dir / "folder" / "b.bin") << "bb";
  std::ofstream(dir / "secret.bin") << "s";
  ConfinedFiles files(dir / "folder" / "m.gltf");
  EXPECT_EQ(files.base(), (dir / "folder").string());
  std::vector<unsigned char> bytes;
  std::string error;
  EXPECT_TRUE(files.read(files.file(), bytes, error)) << error;
  EXPECT_TRUE(files.exists(files.base() + "/b.bin"));
  EXPECT_TRUE(files.read(files.base() + "/b.bin", bytes, error)) << error;
  EXPECT_EQ(bytes.size(), 2u);
  EXPECT_EQ(files.first_refusal(), "");
  // tinygltf's fallback relative to the current directory is not the naming file's folder.
  EXPECT_FALSE(files.exists("./b.bin"));
  EXPECT_EQ(files.first_refusal(), "");
  EXPECT_FALSE(files.exists(files.base() + "/../secret.bin"));
  EXPECT_FALSE(files.read(files.base() + "/../secret.bin", bytes, error));
  EXPECT_NE(error.find("'../secret.bin' resolves to"), std::string::npos) << error;
  EXPECT_NE(files.first_refusal().find("outside the folder"), std::string::npos);
  EXPECT_EQ(files.opened(), (std::vector<fs::path>{dir / "folder" / "m.gltf", dir / "folder" / "b.bin"}));
}

}  // namespace
