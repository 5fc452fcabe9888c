#include "test_folder.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace test_support {

namespace fs = std::filesystem;

std::string sanitised(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    if (!keep) c = '_';
  }
  return out;
}

std::string test_case_name() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info == nullptr)
    throw std::logic_error(
        "test_support: a test folder was asked for outside a running test case (a global environment, "
        "SetUpTestSuite or a main without gtest); only a test case has a folder of its own");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.filename().empty())
    throw std::logic_error("test_support: cannot read the test executable's name from /proc/self/exe");
  return sanitised(exe.filename().string() + "." + info->test_suite_name() + "." + info->name());
}

fs::path test_case_folder() {
  const fs::path dir = fs::path(SHADEBAKE_BINARY_DIR) / "test-output" / test_case_name();
  fs::create_directories(dir);
  return dir;
}

fs::path test_folder(std::string_view sub) {
  fs::path dir = fs::path(SHADEBAKE_BINARY_DIR) / "test-output" / test_case_name();
  if (!sub.empty()) {
    const std::string name = sanitised(sub);
    if (name == "." || name == "..") throw std::invalid_argument("test_support: sub-folder '" + name + "'");
    dir /= name;
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace test_support
