// The windowed viewer under xvfb-run opens, saves a screenshot when its key (F12) arrives through
// the X server and GLFW's key callback, closes on Escape, exits cleanly, with no validation message.
// The keys come from outside, from x11_window_driver, as a user's would. The screenshot shows the
// same image as a headless render of the same view (one code path), apart from the UI panel.
#include "test_scenes.hpp"
#include "viewer_checks.hpp"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

TEST(Window, SavesAScreenshotOnItsKeyAndClosesOnEscape) {
  const fs::path dir = fresh_dir("window");
  BakeObject o;
  o.mesh = uv_sphere(64, 32, 1.0f);
  o.value = test_pattern(256, 128);
  o.error = error_pattern(256, 128);
  write_bake_folder(dir, {o});
  render::OrbitCamera cam;
  cam.azimuth_deg = 30;
  cam.elevation_deg = 20;
  cam.distance = 3.0;
  const fs::path shot = dir / "screenshot.png";
  // Two screenshots: the second is taken frames after the first, when the panel is surely drawn
  // (ImGui hides a window that sizes itself on its first frame).
  std::vector<std::string> argv{"xvfb-run",        "-a",           "-s",          "-screen 0 1280x720x24",
                                X11_WINDOW_DRIVER, "--screenshot", shot.string(), "--screenshot",
                                shot.string(),     "--key",        "Escape",      "--",
                                VIEWER_EXECUTABLE, dir.string(),   "--validate",  "--screenshot-path",
                                shot.string(),     "--no-vsync"};
  for (const auto& a : camera_args(cam)) argv.push_back(a);
  const ProcessResult r = run_process(argv);
  ASSERT_TRUE(clean_run(r));
  EXPECT_NE(r.out.find("x11_window_driver: pressed Escape"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("viewer: presented "), std::string::npos) << r.out;
  // The viewer saw both keys: two screenshots, on two different frames.
  const std::string saved = "saved screenshot " + shot.string() + " at frame ";
  const std::size_t first = r.out.find(saved);
  ASSERT_NE(first, std::string::npos) << r.out;
  const std::size_t second = r.out.find(saved, first + 1);
  ASSERT_NE(second, std::string::npos) << r.out;
  EXPECT_LT(std::stol(r.out.substr(first + saved.size())), std::stol(r.out.substr(second + saved.size())));
  ASSERT_TRUE(fs::exists(shot)) << r.describe();
  const Rgba8 window = read_png(shot);
  ASSERT_EQ(window.width, 1280);
  ASSERT_EQ(window.height, 720);

  // The same view rendered headless. Compare right of the panel (which starts at the top left).
  std::vector<std::string> extra = camera_args(cam);
  extra.insert(extra.end(), {"--width", "1280", "--height", "720"});
  const Rgba8 headless_image = headless(dir, dir / "headless.png", extra);
  ASSERT_EQ(headless_image.width, 1280);
  std::vector<std::uint8_t> right_of_panel(1280 * 720, 0);
  for (int y = 0; y < 720; ++y)
    for (int x = 460; x < 1280; ++x) right_of_panel[std::size_t(y) * 1280 + x] = 1;
  const double psnr = psnr_rgb(window, headless_image, &right_of_panel);
  std::printf("window screenshot vs headless render (x >= 460): PSNR %.2f dB\n", psnr);
  EXPECT_GE(psnr, 40.0);
  // The panel is there: the top-left corner differs from the headless image.
  std::vector<std::uint8_t> panel(1280 * 720, 0);
  for (int y = 20; y < 60; ++y)
    for (int x = 20; x < 300; ++x) panel[std::size_t(y) * 1280 + x] = 1;
  EXPECT_LT(psnr_rgb(window, headless_image, &panel), 30.0);
}

}  // namespace
