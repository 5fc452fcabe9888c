#pragma once
// stripes: soft bands along s, lit like matte. The smallest complete shader, kept as the example
// of what adding one takes: this header and its entry in SHADEBAKE_SHADERS
// (bake/shaders/CMakeLists.txt); registry, instantiations and the tests that cover every shader
// follow from the list.
//   f = 0.5 + 0.5 sin(2 pi frequency s),  C = mix(color0, color1, smoothstep(0.5 - fuzz, 0.5 + fuzz, f))
//   Ci = Os*Cs*C*(Ka*ambient() + Kd*diffuse(Nf)), Oi = Os. Depends on the lights, not on the view.
#include <cmath>
#include <numbers>

#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"

namespace shaders {

struct Stripes {
  static constexpr const char* kName = "stripes";
  static constexpr const char* kSummary = "soft lit bands along s (the example of a minimal shader)";
  static constexpr Inputs kInputs = kPosition | kNormal | kTexcoord | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::None;
#define SHADEBAKE_STRIPES_PARAMS(P)          \
  P(double, Ka, 0.2)                         \
  P(double, Kd, 0.8)                         \
  P(double, frequency, 6)                    \
  P(double, fuzz, 0.2)                       \
  P(Color<double>, color0, {0.85, 0.8, 0.6}) \
  P(Color<double>, color1, {0.2, 0.3, 0.5})
  SHADEBAKE_PARAMETERS(SHADEBAKE_STRIPES_PARAMS)
#undef SHADEBAKE_STRIPES_PARAMS
  std::string validate() const {
    if (!(fuzz > 0.0 && fuzz <= 0.5)) return "fuzz must be in (0, 0.5]";
    if (!std::isfinite(frequency)) return "frequency must be finite";
    return {};
  }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    using std::sin;
    S f = sin(g.s.v * (2.0 * std::numbers::pi * frequency)) * 0.5 + 0.5;
    S band = smoothstep(0.5 - fuzz, 0.5 + fuzz, f);
    Color<S> C = mix(color0, color1, band);
    Vec3<S> Nf = front_normal(g);
    Color<S> Ci = g.Cs * C * (ambient(g.lights) * Ka + diffuse(g.lights, g.Pv(), Nf) * Kd);
    S Oi(g.Os);
    return {Ci * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Stripes, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
