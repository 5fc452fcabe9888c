#include "shader_evaluator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#if SHADEBAKE_WITH_AA
#include "aa/affine.hpp"
#include "aa/interval.hpp"
#endif
#include "sample/domain.hpp"
#include "shaders/evaluate.hpp"

namespace bake {

namespace {

using sample::ChannelForm;

#if SHADEBAKE_WITH_AA
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() * 0.5;

// ---- number type -> channel form -------------------------------------------------------------

ChannelForm formOf(const aa::Interval& x, aa::SymbolId, aa::SymbolId) {
  ChannelForm f;
  f.lower = x.lo();
  f.upper = x.hi();
  f.centre = x.is_bounded() ? x.mid() : 0.0;
  f.rest = x.is_bounded() ? x.rad() : kInf;
  return f;
}

ChannelForm formOf(const aa::Affine& x, aa::SymbolId s, aa::SymbolId t) {
  ChannelForm f;
  const aa::Interval range = x.range();
  f.lower = range.lo();
  f.upper = range.hi();
  if (x.is_entire() || !range.is_bounded()) {
    f.rest = kInf;
    return f;
  }
  f.centre = x.centre();
  // Everything but the two input symbols goes into rest, summed and rounded up.
  double rest = x.error();
  for (int i = 0; i < x.size(); ++i) {
    const aa::SymbolId id = x.id(i);
    const double c = std::abs(x.coef(i));
    if (id == s)
      f.slope[0] = x.coef(i);
    else if (id == t)
      f.slope[1] = x.coef(i);
    else
      rest += c;
    // Provenance: a term's width counts for every group in its mask.
    for (int g = 0; g < aa::kGroupCount && g < sample::kMaxGroups; ++g)
      if (id.mask() >> g & 1u) f.groupWidth[static_cast<std::size_t>(g)] += c;
  }
  for (int g = 0; g < aa::kGroupCount && g < sample::kMaxGroups; ++g)
    if (x.error_mask() >> g & 1u) f.groupWidth[static_cast<std::size_t>(g)] += x.error();
  f.rest = std::nextafter(rest * (1.0 + (x.size() + 2) * kUnitRoundoff * 2), kInf);
  return f;
}

std::uint32_t flagsOf(const aa::Interval& x) { return x.flags().bits(); }
std::uint32_t flagsOf(const aa::Affine& x) { return x.flags().bits(); }

// ---- the inputs of a region ------------------------------------------------------------------

struct IntervalInputs {
  aa::Interval s, t;
  aa::SymbolId sId, tId;
  explicit IntervalInputs(const sample::AxisRange& rs, const sample::AxisRange& rt, int)
      : s(rs.lo, rs.hi), t(rt.lo, rt.hi) {}
};

struct AffineInputs {
  aa::AffineContext context;
  aa::Affine s, t;
  aa::SymbolId sId, tId;
  AffineInputs(const sample::AxisRange& rs, const sample::AxisRange& rt, int symbols) : context(symbols) {
    s = context.input(rs.centre, rs.halfWidth, aa::Group::Surface);
    t = context.input(rt.centre, rt.halfWidth, aa::Group::Surface);
    sId = s.id(0);
    tId = t.id(0);
    if (rs.error > 0) s += aa::Affine::from_interval(aa::Interval(-rs.error, rs.error));
    if (rt.error > 0) t += aa::Affine::from_interval(aa::Interval(-rt.error, rt.error));
  }
};

template <class S>
using InputsOf = std::conditional_t<std::is_same_v<S, aa::Affine>, AffineInputs, IntervalInputs>;

template <class S>
class ShaderAreaEvaluator final : public sample::AreaEvaluator {
 public:
  ShaderAreaEvaluator(const SceneObject& object, const EvaluatorSettings& settings)
      : object_(object), settings_(settings), ds_(1.0 / static_cast<double>(settings.width)),
        dt_(1.0 / static_cast<double>(settings.height)) {}

  int channels() const override { return 4; }
  sample::Arithmetic arithmetic() const override {
    return std::is_same_v<S, aa::Affine> ? sample::Arithmetic::Affine : sample::Arithmetic::Interval;
  }

  void evaluate(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const override {
    out = sample::AreaSample{};
    const sample::AxisRange rs = sample::axisRange(domain, region, 0);
    const sample::AxisRange rt = sample::axisRange(domain, region, 1);
    thread_local std::vector<surface::PieceId> pieces;
    pieces.clear();
    object_.surface->pieces_overlapping(surface::Rect{rs.lo, rt.lo, rs.hi, rt.hi}, pieces);
    out.evaluations = 0;
    if (pieces.empty()) {  // nothing of the object here (the sink writes no texel)
      out.empty = true;
      return;
    }
    if (static_cast<int>(pieces.size()) > settings_.maxPiecesPerRegion && !sample::isFinest(domain, region)) {
      out.splitFirst = true;
      return;
    }
    bool first = true;
    for (const surface::PieceId piece : pieces) {
      InputsOf<S> in(rs, rt, settings_.symbols);
      const std::vector<shading::Light<S>> lights = shading::make_lights<S>(object_.lights);
      const shaders::ShadeInput<S> shadeIn{in.s, in.t, S(ds_), S(dt_)};
      const shading::Shaded<S> r = shaders::evaluate<S>(*object_.material, *object_.surface, piece,
                                                        std::span<const shading::Light<S>>(lights), object_.eye, shadeIn);
      sample::AreaSample one;
      one.evaluations = 1;
      const S* channel[4] = {&r.Ci.r, &r.Ci.g, &r.Ci.b, &r.Oi};
      for (int c = 0; c < 4; ++c) {
        one.channel[static_cast<std::size_t>(c)] = formOf(*channel[c], in.sId, in.tId);
        one.flags |= flagsOf(*channel[c]);
      }
      if (first)
        out = one;
      else
        sample::joinInto(out, one, 4, 2);
      first = false;
    }
  }

 private:
  const SceneObject& object_;
  EvaluatorSettings settings_;
  double ds_, dt_;
};

#endif  // SHADEBAKE_WITH_AA

class PointSamplingEvaluator final : public sample::AreaEvaluator {
 public:
  PointSamplingEvaluator(const SceneObject& object, const EvaluatorSettings& settings)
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

ShaderPointFunction::ShaderPointFunction(const SceneObject& object, double ds, double dt)
    : object_(object), ds_(ds), dt_(dt) {}

bool ShaderPointFunction::evaluate(const std::array<double, sample::kMaxAxes>& x,
                                   std::array<double, sample::kMaxChannels>& out) const {
  const std::optional<surface::PieceId> piece = object_.surface->piece_at(x[0], x[1]);
  if (!piece) return false;
  thread_local std::vector<shading::Light<double>> lights;
  lights = shading::make_lights<double>(object_.lights);
  const shaders::ShadeInput<double> in{x[0], x[1], ds_, dt_};
  const shading::Shaded<double> r = shaders::evaluate<double>(*object_.material, *object_.surface, *piece,
                                                              std::span<const shading::Light<double>>(lights), object_.eye, in);
  out[0] = r.Ci.r;
  out[1] = r.Ci.g;
  out[2] = r.Ci.b;
  out[3] = r.Oi;
  return true;
}

std::unique_ptr<sample::AreaEvaluator> makeAreaEvaluator(const SceneObject& object, sample::Arithmetic arith,
                                                          const EvaluatorSettings& settings) {
  switch (arith) {
#if SHADEBAKE_WITH_AA
    case sample::Arithmetic::Affine: return std::make_unique<ShaderAreaEvaluator<aa::Affine>>(object, settings);
    case sample::Arithmetic::Interval: return std::make_unique<ShaderAreaEvaluator<aa::Interval>>(object, settings);
#else
    case sample::Arithmetic::Affine:
    case sample::Arithmetic::Interval: throw std::runtime_error("this build has no aa number types (point sampling only)");
#endif
    case sample::Arithmetic::Point: return std::make_unique<PointSamplingEvaluator>(object, settings);
  }
  return nullptr;
}

}  // namespace bake
