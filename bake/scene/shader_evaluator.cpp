#include "scene/shader_evaluator.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "sample/aa_forms.hpp"
#include "sample/domain.hpp"
#include "shaders/evaluate.hpp"

namespace bake {

namespace {

template <class S>
class ShaderAreaEvaluator final : public sample::AreaEvaluator {
 public:
  ShaderAreaEvaluator(const BakeObject& object, const EvaluatorSettings& settings)
      : object_(object),
        settings_(settings),
        ds_(1.0 / static_cast<double>(settings.width)),
        dt_(1.0 / static_cast<double>(settings.height)),
        point_(object, ds_, dt_),
        lights_(shading::make_lights<S>(object.lights)) {}

  int channels() const override { return 4; }
  sample::Arithmetic arithmetic() const override {
    return std::is_same_v<S, aa::Affine> ? sample::Arithmetic::Affine : sample::Arithmetic::Interval;
  }

  bool estimate_at(const sample::Domain& domain, const sample::Region& region,
                   std::array<double, sample::kMaxChannels>& value) const override {
    std::array<double, sample::kMaxAxes> x{};
    for (int d = 0; d < 2; ++d) x[static_cast<std::size_t>(d)] = sample::axis_range(domain, region, d).centre;
    return point_.evaluate(x, value);
  }

  void evaluate(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const override {
    out = sample::AreaSample{};
    const sample::AxisRange rs = sample::axis_range(domain, region, 0);
    const sample::AxisRange rt = sample::axis_range(domain, region, 1);
    thread_local std::vector<surface::PieceId> pieces;
    pieces.clear();
    object_.surface->pieces_overlapping(surface::Rect{rs.lo, rt.lo, rs.hi, rt.hi}, pieces);
    out.evaluations = 0;
    if (pieces.empty()) {  // nothing of the object here (the sink writes no texel)
      out.empty = true;
      return;
    }
    if (static_cast<int>(pieces.size()) > settings_.max_pieces_per_region && !sample::is_finest(domain, region)) {
      out.split_first = true;
      return;
    }
    bool first = true;
    for (const surface::PieceId piece : pieces) {
      sample::RegionInputs<S> in(domain, region, settings_.symbols);
      const shaders::ShadeInput<S> shade_in{in.x[0], in.x[1], S(ds_), S(dt_)};
      const shading::Shaded<S> r =
          shaders::evaluate<S>(*object_.material, *object_.surface, piece, std::span<const shading::Light<S>>(lights_),
                               object_.eye, shade_in);
      sample::AreaSample one;
      sample::fill_sample(std::array<S, 4>{r.Ci.r, r.Ci.g, r.Ci.b, r.Oi}, 4, in.id, 2, one);
      one.evaluations = 1;
      if (first)
        out = one;
      else
        sample::join_into(out, one, 4, 2);
      first = false;
    }
  }

 private:
  const BakeObject& object_;
  EvaluatorSettings settings_;
  double ds_, dt_;
  ShaderPointFunction point_;
  // The scene's lights as constants: forms without symbols belong to no context, so one copy
  // serves every region and every thread (made once instead of per region).
  std::vector<shading::Light<S>> lights_;
};

class PointSamplingEvaluator final : public sample::AreaEvaluator {
 public:
  PointSamplingEvaluator(const BakeObject& object, const EvaluatorSettings& settings)
      : function_(object, 1.0 / static_cast<double>(settings.width), 1.0 / static_cast<double>(settings.height)),
        stratified_(function_, settings.spp) {}
  int channels() const override { return 4; }
  sample::Arithmetic arithmetic() const override { return sample::Arithmetic::Point; }
  void evaluate(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const override {
    stratified_.evaluate(domain, region, out);
  }

 private:
  ShaderPointFunction function_;
  sample::StratifiedEvaluator stratified_;
};

}  // namespace

ShaderPointFunction::ShaderPointFunction(const BakeObject& object, double ds, double dt)
    : object_(object), ds_(ds), dt_(dt) {}

bool ShaderPointFunction::evaluate(const std::array<double, sample::kMaxAxes>& x,
                                   std::array<double, sample::kMaxChannels>& out) const {
  const std::optional<surface::PieceId> piece = object_.surface->piece_at(x[0], x[1]);
  if (!piece) return false;
  thread_local std::vector<shading::Light<double>> lights;
  lights = shading::make_lights<double>(object_.lights);
  const shaders::ShadeInput<double> in{x[0], x[1], ds_, dt_};
  const shading::Shaded<double> r = shaders::evaluate<double>(
      *object_.material, *object_.surface, *piece, std::span<const shading::Light<double>>(lights), object_.eye, in);
  out[0] = r.Ci.r;
  out[1] = r.Ci.g;
  out[2] = r.Ci.b;
  out[3] = r.Oi;
  return true;
}

std::unique_ptr<sample::AreaEvaluator> make_area_evaluator(const BakeObject& object, sample::Arithmetic arith,
                                                           const EvaluatorSettings& settings) {
  switch (arith) {
    case sample::Arithmetic::Affine:
      return std::make_unique<ShaderAreaEvaluator<aa::Affine>>(object, settings);
    case sample::Arithmetic::Interval:
      return std::make_unique<ShaderAreaEvaluator<aa::Interval>>(object, settings);
    case sample::Arithmetic::Point:
      return std::make_unique<PointSamplingEvaluator>(object, settings);
  }
  return nullptr;
}

}  // namespace bake
