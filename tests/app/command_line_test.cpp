// The viewer's command line and its failures: one line on stderr and a non-zero status.
#include "test_folder.hpp"
#include "viewer_checks.hpp"

#include <gtest/gtest.h>

namespace {

using namespace reftest;

const std::string kBox = std::string(SHADEBAKE_SHARED_DIR) + "/gltf-samples/Box/glTF-Embedded/Box.gltf";

void expect_one_line_error(const ProcessResult& r, int status, const std::string& phrase) {
  ASSERT_FALSE(r.signaled) << r.describe();
  EXPECT_EQ(r.exit_code, status) << r.describe();
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.describe();
  EXPECT_NE(err[0].find(phrase), std::string::npos) << err[0];
}

TEST(CommandLine, BadArgumentsAreOneLineErrors) {
  expect_one_line_error(run_viewer({}), 2, "input is required");
  expect_one_line_error(run_viewer({kBox, "--headless", "--camera", "1,2"}), 2,
                        "--camera wants AZIMUTH,ELEVATION,DISTANCE");
  expect_one_line_error(run_viewer({kBox, "--headless", "--camera", "0,0,-1"}), 2, "distance must be positive");
  expect_one_line_error(run_viewer({kBox, "--headless", "--width", "0"}), 2, "--width");
  expect_one_line_error(run_viewer({kBox, "--headless", "--mode", "sparkly"}), 2, "unknown display mode 'sparkly'");
  expect_one_line_error(run_viewer({kBox, "--headless", "--device", "no such device"}), 1,
                        "no usable Vulkan 1.3 device");
  expect_one_line_error(run_viewer({kBox, "--headless", "--out", "/nonexistent-folder/shot.png"}), 2,
                        "/nonexistent-folder/shot.png");
}

TEST(CommandLine, AWindowWithoutADisplayFailsClearly) {
  expect_one_line_error(run_process({"env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", VIEWER_EXECUTABLE, kBox}), 1,
                        "use --headless");
}

TEST(CommandLine, HelpExitsZero) {
  const ProcessResult r = run_viewer({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.out.find("--headless"), std::string::npos);
}

TEST(CommandLine, HeadlessReportsTheDeviceAndFrameTimes) {
  const auto out = test_support::test_folder() / "box.png";
  const ProcessResult r = run_viewer(
      {kBox, "--headless", "--validate", "--frames", "3", "--width", "64", "--height", "64", "--out", out.string()});
  ASSERT_TRUE(clean_run(r));
  EXPECT_NE(r.out.find("wrote " + out.string() + " (64x64)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("headless frame time over 2 frames"), std::string::npos) << r.out;
}

}  // namespace
