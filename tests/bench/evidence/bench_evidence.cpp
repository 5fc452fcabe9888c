// Accuracy and speed evidence (run time against error, scaling, symbol budget), one command that writes CSV tables and
// PNG plots:
//
//   build/release/tests/bench/evidence/bench_evidence [options]        (--help lists them)
//
// 1. error.csv: every shader on the teapot: uniform stratified point sampling at 1, 4, 16, 64, 256
//    samples per texel, IA and AA adaptive at several tolerances; for each run the sampling time
//    (wall and CPU), shader evaluations, area samples, and against a stratified reference of
//    --ref-spp samples per texel (another jitter seed): maximum, RMS and 99th-percentile error of
//    the texel values, and the fraction of texels whose bound contains the reference value (the
//    range bound [lower, upper]; and the box-filter bound [mean_lower, mean_upper]). For point
//    sampling the "bound" is the sample range, not a guarantee. Plots: time against maximum error,
//    log-log, one per shader (error_<shader>.png) and all together (error_all.png).
// 2. scaling.csv: AA bake time against resolution and thread count. Plot scaling.png.
// 3. symbols.csv: the affine symbol budget K against bound width and time: per-texel area samples
//    over the same fixed regions, and whole adaptive bakes. Plot symbols.png.
// The tables are also printed. Sizes are options, so a subset runs in minutes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <limits>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../bake/bench_common.hpp"
#include "scene/chart_coverage.hpp"
#include "sample/point_sampling.hpp"
#include "sample/texture_bake.hpp"
#include "scene/shader_evaluator.hpp"
#include "shaders/registry.hpp"

namespace fs = std::filesystem;
using namespace bake;

namespace {

struct Options {
  std::vector<std::string> parts{"error", "scaling", "symbols"};
  std::string model = "teapot";
  std::vector<std::string> shaders;  // empty: all
  std::int64_t res = 512;
  // IA and AA bake as `bake texture` does: the tolerance bounds each texel's value, refined below
  // the texel up to `subtexel` halvings and `budget` area samples ("--target range": the old
  // acceptance, the tolerance on each texel's range, refining only down to `subtexel`).
  int subtexel = sample::kDefaultSubLevels;
  int budget = sample::kDefaultTexelBudget;
  bool mean_target = true;
  int ref_spp = 1024;
  std::vector<int> spp{1, 4, 16, 64, 256};
  std::vector<double> tols{1.0 / 4, 1.0 / 16, 1.0 / 64, 1.0 / 256};
  int threads = 2;
  int ref_threads = 0;  // threads of the reference bake (0: --threads); its time is not reported
  std::vector<std::string> ariths{"ia", "aa"};
  int symbols = 16;
  std::vector<std::int64_t> scaling_res{256, 512, 1024, 2048};
  std::vector<int> scaling_threads{1, 2};
  std::vector<std::string> scaling_shaders{"checker", "wood"};
  double scaling_tol = 1.0 / 64;
  std::vector<int> ks{2, 4, 8, 12, 16, 24, 32};
  std::string kShader = "marble";
  std::int64_t kRes = 128;
  double kTol = 1.0 / 64;
  int repeat = 1;
  std::string out = "out/bench/evidence";
  bool plots = true;
};

template <class T>
std::vector<T> parse_list(const std::string& s) {
  std::vector<T> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    if constexpr (std::is_same_v<T, std::string>)
      v.push_back(item);
    else {
      const auto slash = item.find('/');
      double x = slash == std::string::npos ? std::stod(item)
                                            : std::stod(item.substr(0, slash)) / std::stod(item.substr(slash + 1));
      v.push_back(static_cast<T>(x));
    }
  }
  return v;
}

void usage(const char* argv0) {
  std::printf(
      "usage: %s [options]\n"
      "  --parts error,scaling,symbols   which benchmarks (default all three)\n"
      "  --model teapot                  builtin surface\n"
      "  --shaders a,b,...               shaders of the error benchmark (default: all)\n"
      "  --res 512                       texture resolution of the error benchmark\n"
      "  --subtexel 8                    most sub-texel levels of IA and AA in the error benchmark\n"
      "  --texel-budget 512              most area samples per texel below it (IA and AA)\n"
      "  --target mean                   mean: --tol bounds each texel's value (bake's); range: its range\n"
      "  --ref-spp 1024                  samples per texel of the stratified reference\n"
      "  --spp 1,4,16,64,256             uniform point sampling rates\n"
      "  --tols 1/4,1/16,1/64,1/256      tolerances of IA and AA\n"
      "  --threads 2                     threads of the error and symbol benchmarks\n"
      "  --ref-threads N                 threads of the reference bake only (default: --threads)\n"
      "  --ariths ia,aa                  area arithmetics of the error benchmark\n"
      "  --symbols 16                    affine symbol budget K of the error benchmark\n"
      "  --scaling-res 256,512,1024,2048 --scaling-threads 1,2 --scaling-shaders checker,wood --scaling-tol 1/64\n"
      "  --ks 2,4,8,12,16,24,32 --k-shader marble --k-res 128 --k-tol 1/64\n"
      "  --repeat 1                      repetitions of each timed run (the median is reported)\n"
      "  --out out/bench/evidence        where the CSV tables and PNG plots go\n"
      "  --no-plots                      CSV only\n",
      argv0);
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct BakeResult {
  sample::TextureBuffers buffers{1, 1, 4};
  sample::TextureSummary summary;
  double wall = 0, cpu = 0;
};

// One bake of the object's texture (no dilation: only baked texels are compared).
struct Refinement {
  int subtexel = 0;
  int budget = sample::kDefaultTexelBudget;
  bool mean_target = false;
};

BakeResult bake_once(const BakeObject& o, const sample::AreaEvaluator& evaluator, std::int64_t res, double tol,
                     int threads, const Refinement& refine = {}) {
  BakeResult r;
  const sample::ChartMask mask = chart_mask(*o.surface, res, res);
  sample::TextureSettings ts;
  ts.width = ts.height = res;
  ts.sub_levels = refine.subtexel;  // ignored for point sampling
  ts.dilate = 0;
  ts.sampler.tolerance = {tol, tol, tol, tol};
  if (refine.mean_target) ts.sampler.acceptance = sample::Acceptance::MeanBound;
  ts.sampler.cell_budget = refine.budget;
  ts.sampler.threads = threads;
  r.buffers = sample::TextureBuffers(1, 1, 4);
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  r.summary = sample::bake_texture(evaluator, &mask, ts, 0, r.buffers, nullptr);
  r.wall = bench::seconds(t0);
  r.cpu = cpu_seconds() - c0;
  return r;
}

BakeResult bake_repeated(const BakeObject& o, const sample::AreaEvaluator& e, std::int64_t res, double tol, int threads,
                         int repeat, const Refinement& refine = {}) {
  std::vector<double> walls, cpus;
  BakeResult last;
  for (int k = 0; k < std::max(1, repeat); ++k) {
    last = bake_once(o, e, res, tol, threads, refine);
    walls.push_back(last.wall);
    cpus.push_back(last.cpu);
  }
  last.wall = bench::median(walls);
  last.cpu = bench::median(cpus);
  return last;
}

struct ErrorStats {
  std::int64_t texels = 0;
  double max_error = 0, rms_error = 0, p99_error = 0;
  double range_contains = 0, mean_contains = 0;
  double mean_bound = 0;         // over texels with finite bounds
  std::int64_t unbounded = 0;    // texels with a non-finite bound (singular points, divisions by ranges with 0)
  double max_error_bounded = 0;  // the maximum error over the texels with finite bounds
};

ErrorStats compare(const sample::TextureBuffers& b, const sample::TextureBuffers& ref) {
  ErrorStats s;
  std::vector<double> errors;
  double sum_sq = 0, bound = 0;
  std::int64_t in_range = 0, in_mean = 0;
  for (std::size_t k = 0; k < b.state.size(); ++k) {
    if (b.state[k] != sample::TexelState::Baked || ref.state[k] != sample::TexelState::Baked) continue;
    double e = 0, w = 0;
    bool range = true, mean = true;
    for (int c = 0; c < 4; ++c) {
      const std::size_t q = 4 * k + static_cast<std::size_t>(c);
      const double r = ref.value[q];
      e = std::max(e, std::abs(static_cast<double>(b.value[q]) - r));
      w = std::max(w, static_cast<double>(b.upper[q]) - b.lower[q]);
      range = range && b.lower[q] <= r && r <= b.upper[q];
      mean = mean && b.mean_lower[q] <= r && r <= b.mean_upper[q];
    }
    errors.push_back(e);
    sum_sq += e * e;
    if (std::isfinite(w)) {
      bound += w;
      s.max_error_bounded = std::max(s.max_error_bounded, e);
    } else {
      ++s.unbounded;
    }
    in_range += range;
    in_mean += mean;
  }
  s.texels = static_cast<std::int64_t>(errors.size());
  if (errors.empty()) return s;
  const auto n = static_cast<double>(errors.size());
  s.max_error = *std::max_element(errors.begin(), errors.end());
  s.rms_error = std::sqrt(sum_sq / n);
  const std::size_t p = std::min(errors.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * n)) - 1);
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(p), errors.end());
  s.p99_error = errors[p];
  s.range_contains = static_cast<double>(in_range) / n;
  s.mean_contains = static_cast<double>(in_mean) / n;
  s.mean_bound = s.texels > s.unbounded ? bound / static_cast<double>(s.texels - s.unbounded) : 0.0;
  return s;
}

std::string num(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

void error_benchmark(const Options& o, std::ofstream& csv) {
  csv << "shader,method,param,resolution,subtexel,threads,symbols,seconds,cpu_seconds,shader_evaluations,area_samples,"
         "texels,"
         "max_error,rms_error,p99_error,range_contains_ref,mean_contains_ref,mean_bound,unbounded_texels,max_error_"
         "bounded,"
         "target,texel_budget,certified_fraction,largest_value_bound\n";
  std::vector<std::string> names = o.shaders;
  if (names.empty())
    for (const auto& info : shaders::all_shaders()) names.push_back(info.name);
  for (const std::string& shader : names) {
    const BakeObject object = bench::object(o.model, shader);
    EvaluatorSettings es;
    es.width = es.height = o.res;
    es.symbols = o.symbols;
    // The reference: --ref-spp stratified samples per texel, jittered with another seed.
    const ShaderPointFunction fn(object, 1.0 / static_cast<double>(o.res), 1.0 / static_cast<double>(o.res));
    const sample::StratifiedEvaluator ref_eval(fn, o.ref_spp, 0x9e3779b97f4a7c15ULL);
    std::printf("%s on %s at %lld^2: reference (%d spp) ...\n", shader.c_str(), o.model.c_str(),
                static_cast<long long>(o.res), o.ref_spp);
    std::fflush(stdout);
    const BakeResult ref = bake_once(object, ref_eval, o.res, 1.0, o.ref_threads > 0 ? o.ref_threads : o.threads);
    std::printf("  reference: %.1f s, %llu evaluations\n", ref.wall,
                static_cast<unsigned long long>(ref.summary.sampler.shader_evaluations));
    std::printf("  %-6s %8s %9s %9s %14s %11s %11s %11s %8s %8s %9s %11s %9s\n", "method", "param", "time s", "cpu s",
                "evaluations", "max err", "rms err", "p99 err", "in range", "in mean", "unbounded", "max err b.",
                "certified");
    auto row = [&](const std::string& method, double param, const BakeResult& r) {
      const ErrorStats e = compare(r.buffers, ref.buffers);
      const double certified = method == "ia" || method == "aa"
                                   ? static_cast<double>(r.summary.certified_texels) /
                                         std::max<double>(1.0, static_cast<double>(r.summary.covered_texels))
                                   : 0.0;
      csv << shader << "," << method << "," << num(param) << "," << o.res << ","
          << (method == "ia" || method == "aa" ? o.subtexel : 0) << "," << o.threads << "," << o.symbols << ","
          << num(r.wall) << "," << num(r.cpu) << "," << r.summary.sampler.shader_evaluations << ","
          << r.summary.sampler.area_samples << "," << e.texels << "," << num(e.max_error) << "," << num(e.rms_error)
          << "," << num(e.p99_error) << "," << num(e.range_contains) << "," << num(e.mean_contains) << ","
          << num(e.mean_bound) << "," << e.unbounded << "," << num(e.max_error_bounded) << ","
          << (method == "ia" || method == "aa" ? (o.mean_target ? "mean" : "range") : "") << ","
          << (method == "ia" || method == "aa" ? o.budget : 0) << "," << num(certified) << ","
          << num(r.summary.largest_mean_bound) << "\n";
      csv.flush();
      std::printf("  %-6s %8.4g %9.3f %9.3f %14llu %11.4g %11.4g %11.4g %8.4f %8.4f %9lld %11.4g %9.4f\n",
                  method.c_str(), param, r.wall, r.cpu,
                  static_cast<unsigned long long>(r.summary.sampler.shader_evaluations), e.max_error, e.rms_error,
                  e.p99_error, e.range_contains, e.mean_contains, static_cast<long long>(e.unbounded),
                  e.max_error_bounded, certified);
      std::fflush(stdout);
    };
    row("ref", o.ref_spp, ref);
    for (int spp : o.spp) {
      es.spp = spp;
      const auto ev = make_area_evaluator(object, sample::Arithmetic::Point, es);
      row("ps", spp, bake_repeated(object, *ev, o.res, 1.0, o.threads, o.repeat));
    }
    for (const auto arith : {sample::Arithmetic::Interval, sample::Arithmetic::Affine}) {
      if (std::find(o.ariths.begin(), o.ariths.end(), sample::arithmetic_name(arith)) == o.ariths.end()) continue;
      const auto ev = make_area_evaluator(object, arith, es);
      for (double tol : o.tols)
        row(sample::arithmetic_name(arith), tol,
            bake_repeated(object, *ev, o.res, tol, o.threads, o.repeat,
                          Refinement{o.subtexel, o.budget, o.mean_target}));
    }
  }
}

void scaling_benchmark(const Options& o, std::ofstream& csv) {
  csv << "shader,resolution,threads,tolerance,seconds,cpu_seconds,area_samples,shader_evaluations,largest_bound\n";
  std::printf("scaling: AA bake time against resolution and threads (tolerance %g, K %d, %d repetition(s))\n",
              o.scaling_tol, o.symbols, o.repeat);
  std::printf("  %-8s %6s %7s %9s %9s %13s\n", "shader", "res", "threads", "time s", "cpu s", "area samples");
  for (const std::string& shader : o.scaling_shaders) {
    const BakeObject object = bench::object(o.model, shader);
    for (std::int64_t res : o.scaling_res)
      for (int threads : o.scaling_threads) {
        EvaluatorSettings es;
        es.width = es.height = res;
        es.symbols = o.symbols;
        const auto ev = make_area_evaluator(object, sample::Arithmetic::Affine, es);
        const BakeResult r = bake_repeated(object, *ev, res, o.scaling_tol, threads, o.repeat);
        csv << shader << "," << res << "," << threads << "," << num(o.scaling_tol) << "," << num(r.wall) << ","
            << num(r.cpu) << "," << r.summary.sampler.area_samples << "," << r.summary.sampler.shader_evaluations << ","
            << num(r.summary.largest_bound) << "\n";
        csv.flush();
        std::printf("  %-8s %6lld %7d %9.3f %9.3f %13llu\n", shader.c_str(), static_cast<long long>(res), threads,
                    r.wall, r.cpu, static_cast<unsigned long long>(r.summary.sampler.area_samples));
        std::fflush(stdout);
      }
  }
}

// Per-texel bound widths: mean, median and maximum over the finite ones, how many are not finite,
// and the fraction within the tolerance.
struct WidthSummary {
  double mean = 0, median = 0, max = 0, within = 0;
  std::int64_t unbounded = 0, count = 0;
};
WidthSummary summarize(std::vector<double> w, double tol) {
  WidthSummary r;
  r.count = static_cast<std::int64_t>(w.size());
  std::vector<double> finite;
  std::int64_t in = 0;
  for (double x : w) {
    in += x <= tol;
    if (std::isfinite(x))
      finite.push_back(x);
    else
      ++r.unbounded;
  }
  if (!w.empty()) r.within = static_cast<double>(in) / static_cast<double>(w.size());
  if (!finite.empty()) {
    double sum = 0;
    for (double x : finite) sum += x;
    r.mean = sum / static_cast<double>(finite.size());
    r.max = *std::max_element(finite.begin(), finite.end());
    r.median = bench::median(finite);
  }
  return r;
}

void symbols_benchmark(const Options& o, std::ofstream& csv) {
  csv << "shader,mode,symbols,resolution,tolerance,seconds,cpu_seconds,area_samples,mean_width,median_width,max_width,"
         "unbounded,fraction_within_tolerance\n";
  const BakeObject object = bench::object(o.model, o.kShader);
  std::printf(
      "symbols: %s on %s, K against bound width and time (%lld^2; fixed: every chart texel once on one thread; "
      "adaptive: bakes at tolerance %g on %d threads)\n",
      o.kShader.c_str(), o.model.c_str(), static_cast<long long>(o.kRes), o.kTol, o.threads);
  std::printf("  %-9s %4s %9s %13s %11s %11s %11s %9s %8s\n", "mode", "K", "time s", "area samples", "mean width",
              "median", "max width", "unbounded", "within");
  const sample::ChartMask mask = chart_mask(*object.surface, o.kRes, o.kRes);
  const sample::Domain domain = sample::texture_domain(o.kRes, o.kRes, 0, 0);
  auto emit = [&](const char* mode, int k, double wall, double cpu, std::uint64_t samples, const WidthSummary& w) {
    csv << o.kShader << "," << mode << "," << k << "," << o.kRes << "," << num(o.kTol) << "," << num(wall) << ","
        << num(cpu) << "," << samples << "," << num(w.mean) << "," << num(w.median) << "," << num(w.max) << ","
        << w.unbounded << "," << num(w.within) << "\n";
    csv.flush();
    std::printf("  %-9s %4d %9.3f %13llu %11.4g %11.4g %11.4g %9lld %8.4f\n", mode, k, wall,
                static_cast<unsigned long long>(samples), w.mean, w.median, w.max, static_cast<long long>(w.unbounded),
                w.within);
    std::fflush(stdout);
  };
  for (int k : o.ks) {
    EvaluatorSettings es;
    es.width = es.height = o.kRes;
    es.symbols = k;
    const auto ev = make_area_evaluator(object, sample::Arithmetic::Affine, es);
    // Fixed regions: every chart texel once, one thread (per-sample cost and width only).
    std::vector<double> walls, widths;
    std::uint64_t n = 0;
    for (int rep = 0; rep < std::max(1, o.repeat); ++rep) {
      widths.clear();
      n = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (std::int64_t j = 0; j < o.kRes; ++j)
        for (std::int64_t i = 0; i < o.kRes; ++i) {
          if (!mask.covered(i, j)) continue;
          sample::Region r;
          r.lo[0] = i, r.hi[0] = i + 1, r.lo[1] = j, r.hi[1] = j + 1;
          sample::AreaSample a;
          ev->evaluate(domain, r, a);
          ++n;
          if (a.empty || a.split_first) continue;
          double w = 0;
          for (int c = 0; c < 4; ++c)
            w = std::max(w,
                         a.channel[static_cast<std::size_t>(c)].upper - a.channel[static_cast<std::size_t>(c)].lower);
          widths.push_back(std::isnan(w) ? std::numeric_limits<double>::infinity() : w);
        }
      walls.push_back(bench::seconds(t0));
    }
    const double wall = bench::median(walls);
    emit("fixed", k, wall, wall, n, summarize(widths, o.kTol));
    // The adaptive bake at the tolerance.
    const BakeResult r = bake_repeated(object, *ev, o.kRes, o.kTol, o.threads, o.repeat);
    widths.clear();
    for (std::int64_t j = 0; j < o.kRes; ++j)
      for (std::int64_t i = 0; i < o.kRes; ++i) {
        if (r.buffers.state[r.buffers.index(i, j)] != sample::TexelState::Baked) continue;
        const double w = r.buffers.bound_width(i, j);
        widths.push_back(std::isnan(w) ? std::numeric_limits<double>::infinity() : w);
      }
    emit("adaptive", k, r.wall, r.cpu, r.summary.sampler.area_samples, summarize(widths, o.kTol));
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        usage(argv[0]);
        return 0;
      } else if (a == "--parts")
        o.parts = parse_list<std::string>(next());
      else if (a == "--model")
        o.model = next();
      else if (a == "--shaders")
        o.shaders = parse_list<std::string>(next());
      else if (a == "--res")
        o.res = std::stoll(next());
      else if (a == "--subtexel")
        o.subtexel = std::stoi(next());
      else if (a == "--texel-budget")
        o.budget = std::stoi(next());
      else if (a == "--ref-threads")
        o.ref_threads = std::stoi(next());
      else if (a == "--ariths")
        o.ariths = parse_list<std::string>(next());
      else if (a == "--target") {
        const std::string t = next();
        if (t != "mean" && t != "range") {
          std::fprintf(stderr, "--target: expected mean or range, got %s\n", t.c_str());
          return 2;
        }
        o.mean_target = t == "mean";
      } else if (a == "--ref-spp")
        o.ref_spp = std::stoi(next());
      else if (a == "--spp")
        o.spp = parse_list<int>(next());
      else if (a == "--tols")
        o.tols = parse_list<double>(next());
      else if (a == "--threads")
        o.threads = std::stoi(next());
      else if (a == "--symbols")
        o.symbols = std::stoi(next());
      else if (a == "--scaling-res")
        o.scaling_res = parse_list<std::int64_t>(next());
      else if (a == "--scaling-threads")
        o.scaling_threads = parse_list<int>(next());
      else if (a == "--scaling-shaders")
        o.scaling_shaders = parse_list<std::string>(next());
      else if (a == "--scaling-tol")
        o.scaling_tol = parse_list<double>(next()).at(0);
      else if (a == "--ks")
        o.ks = parse_list<int>(next());
      else if (a == "--k-shader")
        o.kShader = next();
      else if (a == "--k-res")
        o.kRes = std::stoll(next());
      else if (a == "--k-tol")
        o.kTol = parse_list<double>(next()).at(0);
      else if (a == "--repeat")
        o.repeat = std::stoi(next());
      else if (a == "--out")
        o.out = next();
      else if (a == "--no-plots")
        o.plots = false;
      else
        throw std::invalid_argument("unknown option " + a);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_evidence: %s (see --help)\n", e.what());
    return 2;
  }
  fs::create_directories(o.out);
  {
    std::ofstream cmd(fs::path(o.out) / "command.txt");
    for (int i = 0; i < argc; ++i) cmd << (i ? " " : "") << argv[i];
    cmd << "\n";
  }
  try {
    for (const std::string& part : o.parts) {
      std::ofstream csv(fs::path(o.out) / (part + ".csv"));
      if (part == "error")
        error_benchmark(o, csv);
      else if (part == "scaling")
        scaling_benchmark(o, csv);
      else if (part == "symbols")
        symbols_benchmark(o, csv);
      else
        throw std::invalid_argument("unknown part " + part);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_evidence: %s\n", e.what());
    return 1;
  }
  if (o.plots) {
    const std::string cmd = "/usr/bin/python3 '" SHADEBAKE_EVIDENCE_DIR "/plot_evidence.py' '" + o.out + "'";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) std::fprintf(stderr, "bench_evidence: plotting failed (%s)\n", cmd.c_str());
  }
  std::printf("tables and plots in %s\n", o.out.c_str());
  return 0;
}
