#include "viewer_checks.hpp"

#include <cstdio>
#include <sstream>

namespace reftest {

::testing::AssertionResult clean_run(const ProcessResult& r) {
  if (r.signaled || r.exit_code != 0) return ::testing::AssertionFailure() << "viewer failed: " << r.describe();
  if (r.out.find("validation messages: 0") == std::string::npos)
    return ::testing::AssertionFailure() << "no zero validation count reported: " << r.describe();
  if (r.err.find("vulkan ") != std::string::npos)
    return ::testing::AssertionFailure() << "Vulkan messages: " << r.describe();
  return ::testing::AssertionSuccess();
}

Rgba8 headless(const std::filesystem::path& input, const std::filesystem::path& out,
               const std::vector<std::string>& extra) {
  std::vector<std::string> args{input.string(), "--headless", "--validate", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const ProcessResult r = run_viewer(args);
  EXPECT_TRUE(clean_run(r));
  if (!std::filesystem::exists(out)) {
    ADD_FAILURE() << "no image written: " << r.describe();
    return {};
  }
  return read_png(out);
}

std::string numbers(std::initializer_list<double> values) {
  std::ostringstream s;
  s.precision(17);
  bool first = true;
  for (double v : values) {
    if (!first) s << ",";
    s << v;
    first = false;
  }
  return s.str();
}

std::vector<std::string> camera_args(const render::OrbitCamera& c) {
  return {"--camera", numbers({c.azimuth_deg, c.elevation_deg, c.distance}),
          "--target", numbers({c.target.x, c.target.y, c.target.z}),
          "--fov",    numbers({c.fov_y_deg})};
}

::testing::AssertionResult psnr_at_least(const std::string& name, const Rgba8& actual, const Rgba8& reference,
                                         double threshold, double* psnr_out) {
  if (actual.width != reference.width || actual.height != reference.height)
    return ::testing::AssertionFailure() << name << ": image sizes differ";
  const double psnr = psnr_rgb(actual, reference);
  if (psnr_out) *psnr_out = psnr;
  std::printf("%s: PSNR %.2f dB (threshold %.1f)\n", name.c_str(), psnr, threshold);
  ::testing::Test::RecordProperty(name + "_psnr_db", std::to_string(psnr));
  report_mean_flip(name, actual, reference);
  if (psnr >= threshold) return ::testing::AssertionSuccess();
  const auto dir = write_failure_images(name, actual, reference);
  return ::testing::AssertionFailure() << name << ": PSNR " << psnr << " dB < " << threshold
                                       << " dB; actual, reference and difference images in " << dir;
}

}  // namespace reftest
