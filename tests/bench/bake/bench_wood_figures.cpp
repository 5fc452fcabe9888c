// The seed paper's figures 2 and 3. Wood at 512^2 baked with IA and with AA, the same
// resolution and the same maximum level (a tolerance nothing meets, so both refine every texel to
// the finest level); per-texel bound widths as heat maps and histograms, and the fractions of
// texels below 1/256, below 3 % and between 5 and 10 %. The paper: AA mostly below 3 %, IA mostly
// between 5 and 10 %.
//
//   build/release/tests/bench/bake/bench_bake_wood [--res 512] [--tol 1e-9] [--threads 0] [--out out/bench/wood]
// then (the plot): /usr/bin/python3 tests/bench/bake/plot_wood_histogram.py out/bench/wood
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/colour.hpp"
#include "io/image_io.hpp"
#include "wood_figures.hpp"

using namespace bake;

int main(int argc, char** argv) {
  std::int64_t n = 512;
  double tol = 1e-9;
  int threads = 0;
  std::string out = "out/bench/wood";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--res") && i + 1 < argc)
      n = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--tol") && i + 1 < argc)
      tol = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--res N] [--tol T] [--threads N] [--out DIR]\n", argv[0]);
      return 2;
    }
  }
  std::filesystem::create_directories(out);
  const BakeObject wood = bench::wood_on_plane();
  std::ofstream csv(std::filesystem::path(out) / "histogram.csv");
  csv << "width_lo,width_hi,ia_texels,aa_texels\n";
  const double step = 0.005;
  const int bins = 101;  // 0 .. 0.5 in 0.5 % steps, then everything above
  std::vector<std::int64_t> hist[2];
  const char* names[2] = {"ia", "aa"};
  std::printf("wood on the plane at %lld^2, tolerance %g\n", static_cast<long long>(n), tol);
  std::printf("%-3s %10s %12s %9s %10s %10s %10s %10s %10s\n", "", "time (s)", "area samples", "max level", "<1/256",
              "<3%", "5-10%", ">10%", "largest");
  for (int a = 0; a < 2; ++a) {
    const bench::WoodBake w =
        bench::bake_wood(wood, a == 0 ? sample::Arithmetic::Interval : sample::Arithmetic::Affine, n, tol, threads);
    int deepest = 0;
    for (std::size_t k = 0; k < w.summary.sampler.levels.size(); ++k)
      if (w.summary.sampler.levels[k].evaluated) deepest = static_cast<int>(k);
    std::printf("%-3s %10.2f %12llu %9d %9.1f%% %9.1f%% %9.1f%% %9.1f%% %10.4f\n", names[a], w.summary.sampler.seconds,
                static_cast<unsigned long long>(w.summary.sampler.area_samples), deepest,
                100 * w.fractions.below1over256, 100 * w.fractions.below3percent, 100 * w.fractions.from5to10percent,
                100 * w.fractions.above10percent, w.summary.largest_bound);
    hist[a] = bench::width_histogram(w.buffers, step, bins);
    // The figure's panels: error plot and resulting texture for each arithmetic.
    io::Image error(static_cast<int>(n), static_cast<int>(n), 1), value(static_cast<int>(n), static_cast<int>(n), 4);
    error.pixels = w.buffers.range_width_plane();
    value.pixels = w.buffers.value;
    std::vector<std::uint8_t> inside(w.buffers.state.size());
    for (std::size_t k = 0; k < inside.size(); ++k) inside[k] = w.buffers.state[k] == sample::TexelState::Baked;
    io::write_png(std::filesystem::path(out) / (std::string(names[a]) + "_error.png"), io::heat_map(error, inside));
    io::write_png(std::filesystem::path(out) / (std::string(names[a]) + "_texture.png"),
                  io::preview_from_premultiplied(value));
    io::write_exr(std::filesystem::path(out) / (std::string(names[a]) + "_error.exr"), error);
    std::ofstream f(std::filesystem::path(out) / (std::string(names[a]) + "_fractions.txt"));
    f << "below_1/256 " << w.fractions.below1over256 << "\nbelow_3% " << w.fractions.below3percent << "\n5%_to_10% "
      << w.fractions.from5to10percent << "\nabove_10% " << w.fractions.above10percent << "\narea_samples "
      << w.summary.sampler.area_samples << "\ntime_s " << w.summary.sampler.seconds << "\nmax_level " << deepest
      << "\n";
  }
  for (int k = 0; k < bins; ++k)
    csv << k * step << "," << (k + 1 < bins ? (k + 1) * step : 1e9) << "," << hist[0][static_cast<std::size_t>(k)]
        << "," << hist[1][static_cast<std::size_t>(k)] << "\n";
  std::printf("wrote %s/{ia,aa}_{error,texture}.png, histogram.csv\n", out.c_str());
  return 0;
}
