// Viewer frame time at 1280x720 on the machine's Vulkan device (lavapipe here): median over
// frames, headless (render + wait + readback per frame) and windowed under xvfb-run (time between
// presents, vsync off), with and without multisampling, for an opaque and a translucent scene.
// Uses the demo scene's bake output (out/demo) when it exists, otherwise a comparable textured
// model written here (a 16k-triangle sphere with a 1024x512 baked texture).
//
// Also the processor time per headless frame ((CPU time of N + 1 frames - CPU time of 1 frame) / N),
// which does not depend on how busy the machine is: on an idle machine the frame time is about this
// divided by the cores lavapipe uses.
//
//   bench_render_frame_time [--frames N] [--scene DIR]
#include "test_scenes.hpp"
#include "viewer_process.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

double parse(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return -1.0;
  return std::stod(m[1]);
}

fs::path generated_scene(const std::string& name, bool holes) {
  const fs::path dir = fs::path(SHADEBAKE_BINARY_DIR) / "bench-inputs" / name;
  if (fs::exists(dir / "manifest.json")) return dir;
  BakeObject o;
  o.name = holes ? "screen" : "ball";
  o.mesh = uv_sphere(128, 64, 1.0f);
  o.value = holes ? holes_pattern(1024, 512) : test_pattern(1024, 512);
  o.error = error_pattern(1024, 512);
  o.blend = holes;
  write_bake_folder(dir, {o}, nlohmann::json{{"eye", {1.2, 0.9, 2.4}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov_y_deg", 45}});
  return dir;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 200;
  std::string scene_arg;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames") frames = std::atoi(argv[i + 1]);
    else if (a == "--scene") scene_arg = argv[i + 1];
  }
  std::vector<std::pair<std::string, fs::path>> scenes;
  const fs::path demo = fs::path(SHADEBAKE_SOURCE_DIR) / "out" / "demo";
  if (!scene_arg.empty())
    scenes.emplace_back(fs::path(scene_arg).filename().string(), scene_arg);
  else if (fs::exists(demo / "manifest.json"))
    scenes.emplace_back("demo", demo);
  else
    scenes.emplace_back("sphere-16k-tex1024", generated_scene("sphere-16k-tex1024", false));
  scenes.emplace_back("sphere-16k-holes (translucent)", generated_scene("sphere-16k-holes", true));

  const std::string n = std::to_string(frames);
  std::printf("viewer frame time at 1280x720, median over %d frames (first frame excluded)\n", frames);
  std::printf("%-32s %-9s %7s %12s %12s %12s  %s\n", "scene", "target", "samples", "median ms", "fps", "CPU ms/frame",
              "device passes (ms)");
  std::ofstream csv(fs::path(SHADEBAKE_BINARY_DIR) / "bench-render-frame-time.csv");
  csv << "scene,target,samples,median_ms\n";
  for (const auto& [name, dir] : scenes)
    for (int samples : {1, 4}) {
      auto headless_run = [&](int n) {
        return run_viewer({dir.string(), "--headless", "--width", "1280", "--height", "720", "--samples",
                           std::to_string(samples), "--frames", std::to_string(n), "--out",
                           (fs::path(SHADEBAKE_BINARY_DIR) / "bench-render-headless.png").string()});
      };
      const ProcessResult one = headless_run(1);
      const ProcessResult h = headless_run(frames + 1);
      const double cpu_ms = 1000.0 * (h.cpu_seconds - one.cpu_seconds) / frames;
      const double hm = parse(h.out, R"(median ([0-9.]+) ms)");
      const std::string passes = [&] {
        std::smatch m;
        const std::regex re(R"(opaque ([0-9.]+), translucent ([0-9.]+), output ([0-9.]+), readback ([0-9.]+))");
        return std::regex_search(h.out, m, re)
                   ? "opaque " + m[1].str() + ", translucent " + m[2].str() + ", output " + m[3].str() + ", readback " + m[4].str()
                   : std::string("?");
      }();
      if (hm < 0) std::fprintf(stderr, "headless run failed: %s\n", h.describe().c_str());
      std::printf("%-32s %-9s %7d %12.3f %12.1f %12.1f  %s\n", name.c_str(), "headless", samples, hm, 1000.0 / hm, cpu_ms,
                  passes.c_str());
      csv << name << ",headless," << samples << "," << hm << "\n";

      const ProcessResult w = run_process({"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", VIEWER_EXECUTABLE, dir.string(),
                                           "--width", "1280", "--height", "720", "--samples", std::to_string(samples),
                                           "--frames", std::to_string(frames + 1), "--no-vsync"});
      const double wm = parse(w.out, R"(window frame time median ([0-9.]+) ms)");
      if (wm < 0) std::fprintf(stderr, "windowed run failed: %s\n", w.describe().c_str());
      std::printf("%-32s %-9s %7d %12.3f %12.1f %12s\n", name.c_str(), "window", samples, wm, 1000.0 / wm, "");
      csv << name << ",window," << samples << "," << wm << "\n";
      std::fflush(stdout);
    }
  const std::string device = [] {
    const ProcessResult r = run_viewer({std::string(SHADEBAKE_SHARED_DIR) + "/gltf-samples/Box/glTF-Embedded/Box.gltf",
                                        "--headless", "--width", "8", "--height", "8", "--out", "/tmp/shadebake-bench-device.png"});
    std::smatch m;
    return std::regex_search(r.out, m, std::regex(R"( on (.*), \d+ samples)")) ? m[1].str() : std::string("?");
  }();
  std::printf("device: %s\n", device.c_str());
  return 0;
}
