// The folder of a test case (test_folder.hpp): its own, named after the case, empty on entry, and
// none at all outside a running case.
#include "test_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using test_support::test_case_folder;
using test_support::test_case_name;
using test_support::test_folder;

bool is_empty_folder(const fs::path& dir) { return fs::is_directory(dir) && fs::is_empty(dir); }

// What asking for a folder gave where no test case runs: the message of the exception, or "" when
// there was none.
std::string asked_outside(void (*ask)()) {
  try {
    ask();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

std::string g_environment_said = "not asked";

class AsksInItsSetUp : public ::testing::Environment {
 public:
  void SetUp() override {
    g_environment_said = asked_outside([] { test_folder(); });
  }
};
[[maybe_unused]] ::testing::Environment* const g_environment = ::testing::AddGlobalTestEnvironment(new AsksInItsSetUp);

TEST(TestFolder, NoneOutsideATestCase) {
  EXPECT_NE(g_environment_said.find("outside a running test case"), std::string::npos) << g_environment_said;
}

class SuiteSetUp : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    said_ = asked_outside([] { test_case_folder(); });
  }
  static std::string said_;
};
std::string SuiteSetUp::said_ = "not asked";

TEST_F(SuiteSetUp, HasNoFolderEither) {
  EXPECT_NE(said_.find("outside a running test case"), std::string::npos) << said_;
}

TEST(TestFolder, IsNamedAfterTheExecutableAndTheCase) {
  EXPECT_EQ(test_case_name(), "test_folder_test.TestFolder.IsNamedAfterTheExecutableAndTheCase");
  const fs::path dir = test_folder();
  EXPECT_EQ(dir, fs::path(SHADEBAKE_BINARY_DIR) / "test-output" / test_case_name());
  EXPECT_EQ(dir.filename(), test_case_name());
}

TEST(TestFolder, SubFoldersAreOneLevelBelowAndFresh) {
  const fs::path a = test_folder("a/b c");
  EXPECT_EQ(a, test_case_folder() / "a_b_c");
  std::ofstream(a / "stale") << "x";
  const fs::path b = test_folder("b");
  std::ofstream(b / "kept") << "y";
  EXPECT_TRUE(is_empty_folder(test_folder("a/b c")));          // asked again: emptied
  EXPECT_TRUE(fs::exists(b / "kept"));                         // its sibling is left alone
  EXPECT_TRUE(fs::exists(test_case_folder() / "b" / "kept"));  // and so by test_case_folder()
  EXPECT_TRUE(is_empty_folder(test_folder()));                 // the whole folder of the case: emptied
  EXPECT_THROW(test_folder(".."), std::invalid_argument);
}

// Two cases of one parameterised test: each gets its own folder, empty on entry, though each
// leaves a file behind in it (so a folder shared between them, or one kept from an earlier run,
// would not be empty).
class PerCase : public ::testing::TestWithParam<int> {};

TEST_P(PerCase, FolderIsItsOwnAndEmptyOnEntry) {
  const fs::path dir = test_folder();
  ASSERT_TRUE(is_empty_folder(dir)) << dir;
  const std::string mine = "test_folder_test.Two_PerCase.FolderIsItsOwnAndEmptyOnEntry_" + std::to_string(GetParam());
  const std::string other =
      "test_folder_test.Two_PerCase.FolderIsItsOwnAndEmptyOnEntry_" + std::to_string(1 - GetParam());
  EXPECT_EQ(dir.filename(), mine);  // '/' of the parameterised name sanitised to '_'
  EXPECT_NE(dir, dir.parent_path() / other);
  std::ofstream(dir / ("left-by-case-" + std::to_string(GetParam()))) << "x";
  // The other case, where it has run (in this process or before), left its file in its own folder.
  const fs::path theirs = dir.parent_path() / other;
  if (fs::exists(theirs)) {
    EXPECT_FALSE(fs::exists(theirs / ("left-by-case-" + std::to_string(GetParam()))));
  }
}

INSTANTIATE_TEST_SUITE_P(Two, PerCase, ::testing::Values(0, 1));

}  // namespace
