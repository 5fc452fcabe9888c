// Frame time of the BRDF mode (per-pixel Ward from the maps,
// one distant light + ambient) against the baked-texture mode, for the same object, mesh, camera and
// image size (1280x720), headless on the machine's Vulkan device (lavapipe here).
//
// One bake folder holds both products of the bumpmap teapot: `bake texture` (256x256, point
// samples: only the frame time matters here) and `bake svbrdf` (256x256 maps, the image test's
// settings); it is made once under <build>/bench-inputs/svbrdf-frame-time and reused. Then the
// viewer renders N + 1 frames in each mode, alternating the modes for `rounds` rounds so that both
// see the same machine load; a row per run gives the viewer's own median frame time (render + wait
// + readback per frame, first frame excluded) and the processor time per frame
// ((CPU time of N + 1 frames - CPU time of 1 frame) / N), which does not depend on how busy the
// machine is. The summary is the median over rounds and the ratio svbrdf / texture.
//
//   svbrdf_frame_time_bench [--frames N=100] [--rounds R=3] [--samples S=1]
#include "test_scenes.hpp"
#include "viewer_process.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace reftest;

double parse(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return -1.0;
  return std::stod(m[1]);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void must(const ProcessResult& r, const char* what) {
  if (r.signaled || r.exit_code != 0) {
    std::fprintf(stderr, "svbrdf_frame_time_bench: %s failed: %s\n", what, r.describe().c_str());
    std::exit(1);
  }
}

// The bake folder with both products (made once).
fs::path scene() {
  const fs::path out = fs::path(SHADEBAKE_BINARY_DIR) / "bench-inputs" / "svbrdf-frame-time";
  const fs::path dir = out / "teapot-bumpmap";
  if (fs::exists(dir / "teapot" / "svbrdf" / "stats.json") && fs::exists(dir / "teapot" / "texture" / "stats.json"))
    return dir;
  std::printf("baking the bumpmap teapot (texture, then svbrdf) into %s\n", out.string().c_str());
  std::fflush(stdout);
  must(run_process({BAKE_EXECUTABLE, "texture", "--model", "teapot", "--shader", "bumpmap", "--res", "256", "--arith",
                    "ps", "--spp", "1", "--out", out.string(), "--quiet"}),
       "bake texture");
  must(run_process({BAKE_EXECUTABLE, "svbrdf", "--model", "teapot", "--shader", "bumpmap", "--res", "256", "--out",
                    out.string(), "--quiet"}),
       "bake svbrdf");
  return dir;
}

struct Run {
  double median_ms = -1, cpu_ms = -1;
};

Run run(const fs::path& dir, const std::string& mode, int frames, int samples) {
  auto headless = [&](int n) {
    return run_viewer({dir.string(), "--headless", "--width", "1280", "--height", "720", "--samples",
                       std::to_string(samples), "--mode", mode, "--light", "65,40", "--frames", std::to_string(n),
                       "--out", (fs::path(SHADEBAKE_BINARY_DIR) / ("bench-svbrdf-" + mode + ".png")).string()});
  };
  const ProcessResult one = headless(1);
  must(one, "viewer");
  const ProcessResult many = headless(frames + 1);
  must(many, "viewer");
  Run r;
  r.median_ms = parse(many.out, R"(median ([0-9.]+) ms)");
  r.cpu_ms = 1000.0 * (many.cpu_seconds - one.cpu_seconds) / frames;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 100, rounds = 3, samples = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames")
      frames = std::atoi(argv[i + 1]);
    else if (a == "--rounds")
      rounds = std::atoi(argv[i + 1]);
    else if (a == "--samples")
      samples = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "svbrdf_frame_time_bench: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (frames < 1 || rounds < 1 || samples < 1) {
    std::fprintf(stderr, "svbrdf_frame_time_bench: --frames, --rounds and --samples must be positive\n");
    return 2;
  }
  const fs::path dir = scene();
  std::printf("bumpmap teapot at 1280x720, %d sample(s) per pixel, headless; median over %d frames per run\n", samples,
              frames);
  std::printf("%-6s %-8s %12s %14s\n", "round", "mode", "median ms", "CPU ms/frame");
  const char* const modes[2] = {"texture", "svbrdf"};
  std::vector<double> ms[2], cpu[2];
  for (int k = 0; k < rounds; ++k)
    for (int m = 0; m < 2; ++m) {
      const Run r = run(dir, modes[m], frames, samples);
      ms[m].push_back(r.median_ms);
      cpu[m].push_back(r.cpu_ms);
      std::printf("%-6d %-8s %12.3f %14.2f\n", k + 1, modes[m], r.median_ms, r.cpu_ms);
      std::fflush(stdout);
    }
  const double t = median(ms[0]), s = median(ms[1]), tc = median(cpu[0]), sc = median(cpu[1]);
  std::printf(
      "median over rounds: texture %.3f ms (CPU %.2f ms/frame), svbrdf %.3f ms (CPU %.2f ms/frame); "
      "svbrdf / texture = %.2f (frame time), %.2f (CPU time)\n",
      t, tc, s, sc, s / t, sc / tc);
  return 0;
}
