// One writable folder per test case. ctest runs every test case as a process of its own, in
// parallel and in any order (gtest_discover_tests), so a test writes only below the folder named
// after itself, never into one that another case could also write, wipe or read.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace test_support {

// `name` with every character other than a letter, a digit, '.', '-' or '_' replaced by '_'.
std::string sanitised(std::string_view name);

// The running test case as ctest names it, sanitised: "<executable>.<Suite>.<Test>", for instance
// "render_vulkan_test.Samples_FramePaths.CopiedAndCompositedFramesAgree_4". The executable is part
// of it because two executables may hold the same tests (a test and its stress variant). Throws
// std::logic_error outside a running test (a global environment, SetUpTestSuite, a main without
// gtest), where there is no folder that belongs to one case alone.
std::string test_case_name();

// <build>/test-output/<test_case_name()>, created if missing, not emptied: for files written
// beside the test's own (failure images). Throws like test_case_name().
std::filesystem::path test_case_folder();

// A fresh folder of the running test case: test_case_folder() itself, or its sub-folder `sub`
// (sanitised, so one level below it), removed and re-created, so empty on return. A call without
// `sub` empties the whole folder of the case, sub-folders included. Throws like test_case_name().
std::filesystem::path test_folder(std::string_view sub = {});

}  // namespace test_support
