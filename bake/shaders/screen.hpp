#pragma once
// screen: a metal wire mesh (SHADERS.md, after the RenderMan Companion).
//   Oi = 1 where mod(s*frequency, 1) < density or mod(t*frequency, 1) < density, else 0 (hard step)
//   Nf = faceforward(normalize(N), I), V = -normalize(I)
//   Ci = Oi * (Cs*(Ka*ambient() + Kd*diffuse(Nf)) + specularcolor*Ks*specular(Nf, V, roughness))
// Opaque fraction 1 - (1 - density)^2.
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"

namespace shaders {

struct Screen {
  static constexpr const char* kName = "screen";
  static constexpr const char* kSummary = "metal wire mesh with hard-edged holes (Table 1)";
  static constexpr Inputs kInputs = kPosition | kNormal | kTexcoord | kView | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::None;
#define SHADEBAKE_SCREEN_PARAMS(P) \
  P(double, Ks, 0.5)               \
  P(double, Kd, 0.5)               \
  P(double, Ka, 0.1)               \
  P(double, roughness, 0.1)        \
  P(double, density, 0.25)         \
  P(double, frequency, 20)         \
  P(Color<double>, specularcolor, {1.0, 1.0, 1.0})
  SHADEBAKE_PARAMETERS(SHADEBAKE_SCREEN_PARAMS)
#undef SHADEBAKE_SCREEN_PARAMS
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    S ss = fract(g.s.v * frequency);
    S tt = fract(g.t.v * frequency);
    S opaque = max(1.0 - step(density, ss), 1.0 - step(density, tt));
    Vec3<S> Nf = front_normal(g), V = view_vector(g), P = g.Pv();
    Color<S> lit = g.Cs * (ambient(g.lights) * Ka + diffuse(g.lights, P, Nf) * Kd) +
                   specularcolor * (specular(g.lights, P, Nf, V, roughness) * Ks);
    S Oi = opaque * g.Os;
    return {lit * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Screen, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
