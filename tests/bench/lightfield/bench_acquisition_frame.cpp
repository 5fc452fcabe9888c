// Acquisition and frame time of the light field, run on demand:
//  1. Acquisition: the light field of the teapot (demo lights) for two shaders, hierarchical AA
//     acquisition + resampling against brute force (the shader evaluated for every slab sample's
//     ray), both in one run on the same slabs: seconds and shader evaluations of each, and the
//     error of the hierarchical result against brute force.
//  2. Frame time at 1280x720 on the machine's Vulkan device (lavapipe here): the viewer headless
//     on one bake folder holding both a baked texture and a light field of the demo teapot,
//     --mode texture against --mode lightfield, alternating, median frame time over the frames of
//     each run, median over the repeats.
//
//   lightfield_acquisition_bench [--shaders marble,wood] [--surface-res 32] [--view-res 4]
//                                [--camera-res 8] [--image-res 48] [--frames 30] [--repeats 3]
//                                [--frame-camera-res 16] [--frame-image-res 64] [--frame-format bc]
//                                [--only-acquisition | --only-frame]
#include "lightfield_test_scene.hpp"
#include "test_scenes.hpp"
#include "viewer_process.hpp"

#include "lightfield/lightfield_bake.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return x < 0.0; }), v.end());
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double parse(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return -1.0;
  return std::stod(m[1]);
}

struct Settings {
  std::vector<std::string> shaders{"marble", "wood"};
  int surface_res = 32, view_res = 4, camera_res = 8, image_res = 48, frames = 30, repeats = 3;
  int frame_camera_res = 16, frame_image_res = 64;  // the light field of the frame-time runs
  std::string frame_format = "bc";                  // its sample format (bake lightfield --format)
};

void acquisition_table(const Settings& s) {
  std::printf(
      "acquisition: teapot (4 x 4 quads per patch), surface %dx%d, view %dx%d per face, tolerance 1/64, "
      "slab +z, camera %dx%d, image %dx%d; one run each\n",
      s.surface_res, s.surface_res, s.view_res, s.view_res, s.camera_res, s.camera_res, s.image_res, s.image_res);
  std::printf("%-8s %12s %14s %12s %12s %14s %10s %12s %12s %10s\n", "shader", "hier. s", "hier. evals", "area samples",
              "direct", "brute s", "brute evals", "max |err|", "mean |err|", "outside R");
  for (const std::string& shader : s.shaders) {
    const lightfield::ShadingScene scene = lightfield::test::teapot_scene(shader, 4, 1.0 / s.surface_res);
    lightfield::LightFieldBakeOptions o;
    o.acquisition.surface_resolution = s.surface_res;
    o.acquisition.view_resolution = s.view_res;
    o.resample.grid = lightfield::SlabGrid{s.camera_res, s.camera_res, s.image_res, s.image_res};
    o.resample.slabs = {lightfield::SlabId{2, 1}};
    o.brute_force = true;
    // Like for like: brute force shades the sample rays only, so the hierarchical side casts no
    // cell-centre rays for the interpolation estimate either.
    o.resample.estimate_interpolation = false;
    const lightfield::LightFieldBake b = lightfield::bake_light_field(scene, o);
    const lightfield::LightFieldBakeStats& st = b.stats;
    // Hierarchical evaluations: over regions (acquisition) plus the points shaded directly.
    const unsigned long long hier_evals = st.acquisition_evaluations + st.direct_fallbacks;
    std::printf("%-8s %12.3f %14llu %12llu %12llu %14.3f %10llu %12.5f %12.5f %10llu\n", shader.c_str(),
                st.hierarchical_seconds(), hier_evals, static_cast<unsigned long long>(st.area_samples),
                static_cast<unsigned long long>(st.direct_fallbacks), st.brute_force.seconds,
                static_cast<unsigned long long>(st.brute_force.source_evaluations), st.comparison.max_abs_error,
                st.comparison.mean_abs_error, static_cast<unsigned long long>(st.comparison.outside_bound));
    std::printf(
        "%-8s   (hierarchical: visibility %.3f s, acquisition %.3f s, resampling %.3f s; %llu covered samples)\n", "",
        st.visibility.seconds, st.acquisition_seconds, st.resample.seconds,
        static_cast<unsigned long long>(st.comparison.covered));
    std::fflush(stdout);
  }
}

void frame_time_table(const Settings& s) {
  // Not a test case: a folder of its own beside the other benchmarks' inputs.
  const fs::path out = fs::path(SHADEBAKE_BINARY_DIR) / "bench-inputs" / "lightfield-frame";
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path demo = fs::path(SHADEBAKE_SOURCE_DIR) / "assets" / "scenes" / "demo.json";
  const ProcessResult t = run_process({BAKE_EXECUTABLE, "texture", demo.string(), "--only", "teapot", "--out",
                                       out.string(), "--quiet", "--res", "256", "--arith", "ps", "--spp", "1"});
  const ProcessResult l = run_process({BAKE_EXECUTABLE,
                                       "lightfield",
                                       demo.string(),
                                       "--only",
                                       "teapot",
                                       "--out",
                                       out.string(),
                                       "--quiet",
                                       "--no-brute-force",
                                       "--surface-res",
                                       "8",
                                       "--view-res",
                                       "1",
                                       "--camera-res",
                                       std::to_string(s.frame_camera_res),
                                       "--image-res",
                                       std::to_string(s.frame_image_res),
                                       "--mesh-resolution",
                                       "8",
                                       "--format",
                                       s.frame_format});
  if (t.exit_code != 0 || l.exit_code != 0) {
    std::fprintf(stderr, "bake failed:\n%s\n%s\n", t.describe().c_str(), l.describe().c_str());
    return;
  }
  const fs::path scene = out / "demo";
  std::printf(
      "\nframe time at 1280x720, headless, 1 sample, demo camera, teapot only (texture 256x256 point-sampled; light "
      "field: 6 slabs, camera %dx%d, image %dx%d, %s, proxy mesh 8 x 8 quads per patch, acquired coarsely: frame "
      "time depends on the slab sizes and format, not on how the samples were computed); median over %d frames, "
      "median of %d repeats, modes alternating\n",
      s.frame_camera_res, s.frame_camera_res, s.frame_image_res, s.frame_image_res, s.frame_format.c_str(), s.frames,
      s.repeats);
  std::vector<double> ms[2], cpu[2];
  std::string device;
  const char* modes[2] = {"texture", "lightfield"};
  for (int r = 0; r < s.repeats; ++r)
    for (int m = 0; m < 2; ++m) {
      auto run = [&](int n) {
        return run_viewer({scene.string(), "--mode", modes[m], "--width", "1280", "--height", "720", "--samples", "1",
                           "--headless", "--frames", std::to_string(n), "--out",
                           (out / (std::string(modes[m]) + ".png")).string()});
      };
      const ProcessResult one = run(1);
      const ProcessResult h = run(s.frames + 1);
      ms[m].push_back(parse(h.out, R"(median ([0-9.]+) ms)"));
      cpu[m].push_back(1000.0 * (h.cpu_seconds - one.cpu_seconds) / s.frames);
      std::smatch d;
      if (std::regex_search(h.out, d, std::regex(R"( on (.*), \d+ samples)"))) device = d[1];
      if (ms[m].back() < 0) std::fprintf(stderr, "viewer run failed: %s\n", h.describe().c_str());
    }
  std::printf("%-11s %10s %8s %12s\n", "mode", "median ms", "fps", "CPU ms/frame");
  for (int m = 0; m < 2; ++m) {
    const double f = median(ms[m]);
    std::printf("%-11s %10.3f %8.1f %12.1f\n", modes[m], f, f > 0 ? 1000.0 / f : -1.0, median(cpu[m]));
  }
  const double a = median(ms[0]), b = median(ms[1]);
  if (a > 0 && b > 0) std::printf("ratio lightfield / texture: %.3f\n", b / a);
  std::printf("device: %s\n", device.c_str());
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string x;
  while (std::getline(in, x, ',')) out.push_back(x);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  bool acquisition = true, frame = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--shaders" && has)
      s.shaders = split(argv[++i]);
    else if (a == "--surface-res" && has)
      s.surface_res = std::atoi(argv[++i]);
    else if (a == "--view-res" && has)
      s.view_res = std::atoi(argv[++i]);
    else if (a == "--camera-res" && has)
      s.camera_res = std::atoi(argv[++i]);
    else if (a == "--image-res" && has)
      s.image_res = std::atoi(argv[++i]);
    else if (a == "--frame-camera-res" && has)
      s.frame_camera_res = std::atoi(argv[++i]);
    else if (a == "--frame-image-res" && has)
      s.frame_image_res = std::atoi(argv[++i]);
    else if (a == "--frame-format" && has)
      s.frame_format = argv[++i];
    else if (a == "--frames" && has)
      s.frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--repeats" && has)
      s.repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--only-acquisition")
      frame = false;
    else if (a == "--only-frame")
      acquisition = false;
    else {
      std::fprintf(
          stderr,
          "usage: lightfield_acquisition_bench [--shaders a,b] [--surface-res N] [--view-res N] [--camera-res N] "
          "[--image-res N] [--frame-camera-res N] [--frame-image-res N] [--frame-format bc|rgba16f|rgba32f] [--frames "
          "N] "
          "[--repeats N] [--only-acquisition | --only-frame]\n");
      return 1;
    }
  }
  if (acquisition) acquisition_table(s);
  if (frame) frame_time_table(s);
  return 0;
}
