// Stress: every shader with extreme parameters (frequency 1e4, roughness 1e-4, txtscale
// 1e6, and their analogues), baked with AA, IA and point sampling on the teapot and the plane: the
// texels stay sound (texel_checks.hpp), nothing crashes, and under the debug preset ASan and UBSan
// see nothing. Label stress: ctest --preset stress-debug -L stress -R stress_
#include <gtest/gtest.h>

#include <map>

#include "../bench/bake/bench_common.hpp"
#include "scene/chart_coverage.hpp"
#include "scene/shader_evaluator.hpp"
#include "shaders/registry.hpp"
#include "texel_checks.hpp"

namespace bake {
namespace {

// The extreme value of each parameter that has one (the three, and the parameters that
// play the same part in the other shaders).
const std::map<std::string, double>& extremes() {
  static const std::map<std::string, double> e = {{"frequency", 1e4}, {"roughness", 1e-4},   {"txtscale", 1e6},
                                                  {"ringscale", 1e4}, {"alpha_along", 1e-4}, {"alpha_across", 1e-4},
                                                  {"density", 1.0},   {"Km", 1e3},           {"Ks", 1e3}};
  return e;
}

std::vector<io::Json> parameter_sets(const shaders::ShaderInfo& info) {
  std::vector<io::Json> sets;
  io::Json all = io::Json::object();
  for (const auto& p : info.params) {
    const auto it = extremes().find(p.name);
    if (it == extremes().end()) continue;
    sets.push_back(io::Json{{p.name, it->second}});
    all[p.name] = it->second;
  }
  if (sets.size() > 1) sets.push_back(all);
  // Every shader also gets colours far outside [0, 1] and a tiny opacity.
  io::Json odd = {{"Cs", {1e6, -1e6, 0.0}}, {"Os", 1e-12}};
  sets.push_back(odd);
  return sets;
}

void bake_and_check(const BakeObject& object, sample::Arithmetic arith, std::int64_t res, int subtexel) {
  EvaluatorSettings es;
  es.width = es.height = res;
  es.spp = 4;
  const auto evaluator = make_area_evaluator(object, arith, es);
  const sample::ChartMask mask = chart_mask(*object.surface, res, res);
  sample::TextureSettings ts;
  ts.width = ts.height = res;
  ts.sub_levels = arith == sample::Arithmetic::Point ? 0 : subtexel;
  ts.dilate = 2;
  ts.sampler.tolerance = {1.0 / 64, 1.0 / 64, 1.0 / 64, 1.0 / 64};
  ts.sampler.threads = 2;
  sample::TextureBuffers buffers(1, 1, 4);
  const sample::TextureSummary s = sample::bake_texture(*evaluator, &mask, ts, 0, buffers, nullptr);
  EXPECT_TRUE(shadebake::stress::texels_sound(buffers, s.sampler.flags)) << sample::arithmetic_name(arith);
  EXPECT_GT(s.covered_texels, 0) << sample::arithmetic_name(arith);
}

class ExtremeParameters : public ::testing::TestWithParam<std::string> {};

TEST_P(ExtremeParameters, BakeSoundlyWithEveryArithmeticOnTheTeapotAndThePlane) {
  const shaders::ShaderInfo* info = shaders::find_shader(GetParam());
  ASSERT_NE(info, nullptr);
  for (const io::Json& params : parameter_sets(*info)) {
    SCOPED_TRACE(params.dump());
    for (const char* surface : {"teapot", "plane"}) {
      SCOPED_TRACE(surface);
      const BakeObject object = bench::object(surface, info->name, params);
      for (const auto arith : {sample::Arithmetic::Affine, sample::Arithmetic::Interval, sample::Arithmetic::Point})
        bake_and_check(object, arith, 16, arith == sample::Arithmetic::Affine ? 1 : 0);
    }
  }
}

std::vector<std::string> shader_names() {
  std::vector<std::string> v;
  for (const auto& s : shaders::all_shaders()) v.push_back(s.name);
  return v;
}
INSTANTIATE_TEST_SUITE_P(EveryShader, ExtremeParameters, ::testing::ValuesIn(shader_names()),
                         [](const auto& i) { return i.param; });

// Shader parameters that make no sense are rejected with one line, before any bake.
TEST(ExtremeParameters, InvalidParametersAreRejectedWithAClearMessage) {
  for (const auto& bad : {io::Json{{"roughness", 0.0}}, io::Json{{"roughness", -1.0}}}) {
    try {
      bench::object("plane", "plastic", bad);
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const std::exception& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      EXPECT_NE(m.find("roughness"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace bake
