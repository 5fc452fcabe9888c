// Viewer frame time at 1280x720 on the machine's Vulkan device (lavapipe here): median over
// frames, headless (render + wait + readback per frame) and windowed under xvfb-run (time between
// presents, vsync off), at the viewer's default multisampling and at 1 and 4 samples, for the demo
// scene (out/demo, from `bash scripts/demo.sh` or `bake texture assets/scenes/demo.json --out
// out`; a comparable generated scene when it is missing) and a translucent scene.
//
// Also the processor time per headless frame ((CPU time of N + 1 frames - CPU time of 1 frame) / N),
// which depends much less on how busy the machine is than the frame time: on an idle machine the
// frame time is about this divided by the cores lavapipe uses.
//
// With --baseline VIEWER (another build's viewer, e.g. of the commit before a change) every
// configuration runs with both viewers, alternating, --repeats times; the table shows the medians
// over the repeats and the ratio this build / baseline, measured side by side.
//
//   bench_render_frame_time [--frames N] [--repeats R] [--scene DIR] [--baseline VIEWER]
#include "test_scenes.hpp"
#include "viewer_process.hpp"

#include <algorithm>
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

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return x < 0.0; }), v.end());
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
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
  write_bake_folder(
      dir, {o}, nlohmann::json{{"eye", {1.2, 0.9, 2.4}}, {"target", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov_y_deg", 45}});
  return dir;
}

struct Measurement {
  double frame_ms = -1.0;  // median frame time reported by the viewer
  double cpu_ms = -1.0;    // processor time per frame (headless only)
  int samples = 0;         // what the viewer used
  std::string passes;      // device time per pass (headless only)
};

Measurement measure(const std::string& viewer, const fs::path& scene, bool window, int samples, int frames) {
  std::vector<std::string> common{scene.string(), "--width", "1280", "--height", "720"};
  if (samples > 0) common.insert(common.end(), {"--samples", std::to_string(samples)});
  Measurement m;
  if (window) {
    std::vector<std::string> argv{"xvfb-run", "-a", "-s", "-screen 0 1280x720x24", viewer};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), {"--frames", std::to_string(frames + 1), "--no-vsync"});
    const ProcessResult w = run_process(argv);
    m.frame_ms = parse(w.out, R"(window frame time median ([0-9.]+) ms)");
    m.samples = int(parse(w.out, R"(, (\d+) samples)"));
    if (m.frame_ms < 0) std::fprintf(stderr, "windowed run failed: %s\n", w.describe().c_str());
    return m;
  }
  auto run = [&](int n) {
    std::vector<std::string> argv{viewer};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), {"--headless", "--frames", std::to_string(n), "--out",
                             (fs::path(SHADEBAKE_BINARY_DIR) / "bench-render-headless.png").string()});
    return run_process(argv);
  };
  const ProcessResult one = run(1);
  const ProcessResult h = run(frames + 1);
  m.cpu_ms = 1000.0 * (h.cpu_seconds - one.cpu_seconds) / frames;
  m.frame_ms = parse(h.out, R"(median ([0-9.]+) ms)");
  m.samples = int(parse(h.out, R"(, (\d+) samples)"));
  std::smatch s;
  const std::regex re(R"(opaque ([0-9.]+), translucent ([0-9.]+), output ([0-9.]+), readback ([0-9.]+))");
  if (std::regex_search(h.out, s, re)) m.passes = s[1].str() + "/" + s[2].str() + "/" + s[3].str() + "/" + s[4].str();
  if (m.frame_ms < 0) std::fprintf(stderr, "headless run failed: %s\n", h.describe().c_str());
  return m;
}

std::string format(double v, const char* f = "%.2f") {
  if (v < 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 100, repeats = 3;
  std::string scene_arg, baseline;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames")
      frames = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--repeats")
      repeats = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--scene")
      scene_arg = argv[i + 1];
    else if (a == "--baseline")
      baseline = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: bench_render_frame_time [--frames N] [--repeats R] [--scene DIR] [--baseline VIEWER]\n");
      return 1;
    }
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

  std::vector<std::pair<std::string, std::string>> viewers;
  if (!baseline.empty()) viewers.emplace_back("baseline", baseline);
  viewers.emplace_back("this", VIEWER_EXECUTABLE);

  std::printf("viewer frame time at 1280x720: median over %d frames (first excluded), median of %d repeats%s\n", frames,
              repeats, baseline.empty() ? "" : ", viewers alternating");
  if (!baseline.empty()) std::printf("baseline: %s\nthis:     %s\n", baseline.c_str(), VIEWER_EXECUTABLE);
  std::printf("%-31s %-8s %-8s %-8s %4s %10s %8s %10s  %s\n", "scene", "target", "samples", "viewer", "used",
              "median ms", "fps", "CPU ms/fr", "device ms: opaque/translucent/output/readback (last repeat)");
  std::ofstream csv(fs::path(SHADEBAKE_BINARY_DIR) / "bench-render-frame-time.csv");
  csv << "scene,target,samples,viewer,samples_used,median_ms,cpu_ms_per_frame\n";
  for (const auto& [name, dir] : scenes)
    for (bool window : {false, true})
      for (int samples : {0, 1, 4}) {
        std::vector<std::vector<double>> frame(viewers.size()), cpu(viewers.size());
        std::vector<Measurement> last(viewers.size());
        for (int r = 0; r < repeats; ++r)
          for (std::size_t v = 0; v < viewers.size(); ++v) {
            last[v] = measure(viewers[v].second, dir, window, samples, frames);
            frame[v].push_back(last[v].frame_ms);
            cpu[v].push_back(last[v].cpu_ms);
          }
        std::vector<double> fm(viewers.size()), cm(viewers.size());
        for (std::size_t v = 0; v < viewers.size(); ++v) {
          fm[v] = median(frame[v]);
          cm[v] = median(cpu[v]);
          const std::string s = samples == 0 ? "default" : std::to_string(samples);
          std::printf("%-31s %-8s %-8s %-8s %4d %10s %8s %10s  %s\n", name.c_str(), window ? "window" : "headless",
                      s.c_str(), viewers[v].first.c_str(), last[v].samples, format(fm[v], "%.3f").c_str(),
                      format(fm[v] > 0 ? 1000.0 / fm[v] : -1.0, "%.1f").c_str(), format(cm[v], "%.1f").c_str(),
                      last[v].passes.c_str());
          csv << name << "," << (window ? "window" : "headless") << "," << s << "," << viewers[v].first << ","
              << last[v].samples << "," << fm[v] << "," << cm[v] << "\n";
        }
        if (viewers.size() == 2 && fm[0] > 0 && fm[1] > 0)
          std::printf("%-31s %-8s %-8s %-8s %4s %10s %8s %10s\n", "", "", "", "ratio", "",
                      format(fm[1] / fm[0], "%.3f").c_str(), "",
                      cm[0] > 0 && cm[1] > 0 ? format(cm[1] / cm[0], "%.3f").c_str() : "-");
        std::fflush(stdout);
      }
  const std::string device = [] {
    const ProcessResult r =
        run_viewer({std::string(SHADEBAKE_SHARED_DIR) + "/gltf-samples/Box/glTF-Embedded/Box.gltf", "--headless",
                    "--width", "8", "--height", "8", "--out", "/tmp/shadebake-bench-device.png"});
    std::smatch m;
    return std::regex_search(r.out, m, std::regex(R"( on (.*), \d+ samples)")) ? m[1].str() : std::string("?");
  }();
  std::printf("device: %s\n", device.c_str());
  return 0;
}
