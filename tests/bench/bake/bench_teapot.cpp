// Marble on the teapot at 1024^2, tolerance 1/64, on 2 threads, through the
// real command (all outputs written). Target: under one minute.
//
//   build/release/tests/bench/bake/bench_bake_teapot [--repeat 1] [--threads 2] [--res 1024] [--tol 0.015625]
#include <cstdio>
#include <cstring>
#include <string>

#include "bench_common.hpp"
#include "cmd/texture_command.hpp"

int main(int argc, char** argv) {
  int repeat = 1, threads = 2;
  std::string res = "1024", tol = "0.015625", shader = "marble", model = "teapot";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--res") && i + 1 < argc)
      res = argv[++i];
    else if (!std::strcmp(argv[i], "--tol") && i + 1 < argc)
      tol = argv[++i];
    else if (!std::strcmp(argv[i], "--shader") && i + 1 < argc)
      shader = argv[++i];
    else if (!std::strcmp(argv[i], "--model") && i + 1 < argc)
      model = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--repeat N] [--threads N] [--res N] [--tol T] [--shader S] [--model M]\n",
                   argv[0]);
      return 2;
    }
  }
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    bake::TextureOptions o;
    o.objects.model = model;
    o.objects.shader = shader;
    o.res = res;
    o.tol = tol;
    o.threads = threads;
    o.objects.out = "out/bench/teapot";
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = bake::run_texture(o);
    times.push_back(bake::bench::seconds(t0));
    if (rc != 0) return rc;
  }
  std::printf(
      "%s on %s at %s^2, tolerance %s, %d threads: median %.2f s over %d run(s) (whole command, outputs included)\n",
      shader.c_str(), model.c_str(), res.c_str(), tol.c_str(), threads, bake::bench::median(times), repeat);
  return 0;
}
