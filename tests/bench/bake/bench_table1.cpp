// The seed paper's Table 1. For screen, wood, marble, bumpmap (our reconstruction)
// and eroded: the time of 4096 point samples against 4096 AA area samples (and, for context,
// 4096 IA area samples), medians over repetitions of thread CPU time, on one thread, side by side
// in one run.
//
// The 4096 samples are the texels of a 64 x 64 texture of the object: each point sample is one
// jittered point of a texel, each area sample covers a whole texel (the finest level of a bake).
//
//   build/release/tests/bench/bake/bench_bake_table1 [--surface plane] [--repeat 7] [--csv table1.csv]
//                                                    [--shader NAME] (one row only, e.g. for a profile)
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "bench_common.hpp"
#include "sample/domain.hpp"
#include "sample/texture_bake.hpp"
#include "scene/shader_evaluator.hpp"

using namespace bake;

namespace {

// Time to evaluate every texel region of a 64 x 64 domain once.
double time_all(const sample::AreaEvaluator& e, const sample::Domain& d, std::uint64_t& evaluations) {
  sample::AreaSample s;
  evaluations = 0;
  double checksum = 0;
  const double t0 = bench::thread_seconds();
  sample::Region r;
  r.depth = 6;
  for (std::int64_t j = 0; j < 64; ++j)
    for (std::int64_t i = 0; i < 64; ++i) {
      r.lo = {i, j};
      r.hi = {i + 1, j + 1};
      e.evaluate(d, r, s);
      evaluations += s.evaluations;
      checksum += s.channel[0].centre;
    }
  const double t = bench::thread_seconds() - t0;
  if (checksum == -1.0) std::puts("");  // keep the work observable
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string surface = "plane", csv, only;
  int repeat = 7;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--surface") && i + 1 < argc)
      surface = argv[++i];
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv = argv[++i];
    else if (!std::strcmp(argv[i], "--shader") && i + 1 < argc)
      only = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--surface plane|sphere|teapot] [--repeat N] [--csv FILE] [--shader NAME]\n",
                   argv[0]);
      return 2;
    }
  }
  const sample::Domain domain = sample::texture_domain(64, 64, 0, 0);
  struct PaperRow {
    const char* shader;
    double ratio;  // Time(aa) / Time(ps) in the paper
  };
  const PaperRow paper[] = {{"screen", 7.32}, {"wood", 10.38}, {"marble", 9.36}, {"bumpmap", 5.43}, {"eroded", 10.27}};
  if (!only.empty() &&
      std::none_of(std::begin(paper), std::end(paper), [&](const PaperRow& r) { return only == r.shader; })) {
    std::fprintf(stderr, "bench_bake_table1: --shader %s is not one of screen, wood, marble, bumpmap, eroded\n",
                 only.c_str());
    return 2;
  }
  std::printf("Table 1 on %s: 4096 samples (64 x 64 texels), median of %d runs, 1 thread, thread CPU time\n",
              surface.c_str(), repeat);
  std::printf("%-8s %12s %12s %10s %12s %10s %12s\n", "shader", "ps (ms)", "aa (ms)", "ps:aa", "ia (ms)", "ps:ia",
              "paper ps:aa");
  std::ofstream out;
  if (!csv.empty()) {
    out.open(csv);
    out << "shader,surface,samples,ps_ms,aa_ms,ratio_aa,ia_ms,ratio_ia,paper_ratio\n";
  }
  for (const PaperRow& row : paper) {
    if (!only.empty() && only != row.shader) continue;
    const BakeObject obj = bench::object(surface, row.shader);
    EvaluatorSettings es;
    es.width = es.height = 64;
    es.spp = 1;
    const auto ps = make_area_evaluator(obj, sample::Arithmetic::Point, es);
    const auto aa = make_area_evaluator(obj, sample::Arithmetic::Affine, es);
    const auto ia = make_area_evaluator(obj, sample::Arithmetic::Interval, es);
    std::vector<double> tp, ta, ti;
    std::uint64_t np = 0, na = 0, ni = 0;
    for (int k = 0; k < repeat; ++k) {  // interleaved, so drifts of the machine hit all three
      tp.push_back(time_all(*ps, domain, np));
      ta.push_back(time_all(*aa, domain, na));
      ti.push_back(time_all(*ia, domain, ni));
    }
    const double p = bench::median(tp) * 1e3, a = bench::median(ta) * 1e3, i = bench::median(ti) * 1e3;
    std::printf("%-8s %12.2f %12.2f %7s%.2f %12.2f %7s%.2f %9s%.2f\n", row.shader, p, a, "1:", a / p, i, "1:", i / p,
                "1:", row.ratio);
    if (out)
      out << row.shader << "," << surface << ",4096," << p << "," << a << "," << a / p << "," << i << "," << i / p
          << "," << row.ratio << "\n";
    if (np != 4096 || na != 4096 || ni != 4096)
      std::fprintf(stderr, "warning: %s took %llu/%llu/%llu evaluations\n", row.shader, (unsigned long long)np,
                   (unsigned long long)na, (unsigned long long)ni);
  }
  return 0;
}
