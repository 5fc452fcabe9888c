#pragma once
// checker: an unlit ("constant") checkerboard with hard edges in (s, t).
//   checker(s, t) = (floor(frequency*s) + floor(frequency*t)) mod 2, computed as
//   |step(0.5, fract(frequency*s/2)) - step(0.5, fract(frequency*t/2))| (identical values; the
//   second form stays within [0, 1] over ranges).
//   Ci = Os*mix(color0, color1, checker(s, t)), Oi = Os. Reads only the texture coordinates.
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"

namespace shaders {

struct Checker {
  static constexpr const char* kName = "checker";
  static constexpr const char* kSummary = "unlit hard-edged checkerboard in (s, t)";
  static constexpr Inputs kInputs = kTexcoord;
  static constexpr Derivatives kDerivatives = Derivatives::TexcoordsOnly;
#define SHADEBAKE_CHECKER_PARAMS(P)          \
  P(double, frequency, 8)                    \
  P(Color<double>, color0, {0.9, 0.9, 0.85}) \
  P(Color<double>, color1, {0.1, 0.1, 0.15})
  SHADEBAKE_PARAMETERS(SHADEBAKE_CHECKER_PARAMS)
#undef SHADEBAKE_CHECKER_PARAMS
  std::string validate() const { return {}; }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    const double half = 0.5 * frequency;
    S cs = step(0.5, fract(g.s.v * half));
    S ct = step(0.5, fract(g.t.v * half));
    S c = abs(cs - ct);
    S Oi(g.Os);
    Color<S> Ci = mix(color0, color1, c);
    return {Ci * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Checker, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
