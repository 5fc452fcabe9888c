#pragma once
// eroded: acid-eaten metal with see-through pits (SHADERS.md).
//   W = object-space P (baked objects are in world space, so W = P)
//   magnitude = sum over size in {4, 8, 16, 32, 64, 128} of 4*abs(0.5 - noise(W*size))/size
//   magnitude = magnitude^3 * Km
//   V = -normalize(I);  N = calculatenormal(P - magnitude*normalize(N))
//   Nf = faceforward(normalize(N), I);  Oi = smoothstep(0.0001, 0.003, magnitude)
//   Ci = Oi * Cs * (Ka*ambient() + Ks*specular(Nf, V, roughness))
// magnitude is carried as a dual number so calculatenormal sees its derivatives.
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"
#include "shading/noise.hpp"

namespace shaders {

struct Eroded {
  static constexpr const char* kName = "eroded";
  static constexpr const char* kSummary = "acid-eroded metal with holes, bump from noise (Table 1)";
  static constexpr Inputs kInputs = kPosition | kNormal | kView | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::Normal;
#define SHADEBAKE_ERODED_PARAMS(P) \
  P(double, Ks, 0.4)               \
  P(double, Ka, 0.1)               \
  P(double, Km, 0.3)               \
  P(double, roughness, 0.25)
  SHADEBAKE_PARAMETERS(SHADEBAKE_ERODED_PARAMS)
#undef SHADEBAKE_ERODED_PARAMS
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    using D = Dual<S>;
    const Vec3<D>& W = g.P;
    D magnitude(0.0);
    for (double size = 4.0; size <= 128.0; size *= 2.0) magnitude += abs(0.5 - noise(W * size)) * (4.0 / size);
    magnitude = pow(magnitude, 3) * Km;
    Vec3<S> V = view_vector(g);
    Vec3<D> Pd = g.P - normalize(g.N) * magnitude;
    Vec3<S> Nb = calculatenormal(Pd, g);
    Vec3<S> Nf = faceforward(normalize(Nb), g.I, g.Ng);
    S Oi = smoothstep(0.0001, 0.003, magnitude.v) * g.Os;
    Color<S> Ci = g.Cs * (ambient(g.lights) * Ka + specular(g.lights, g.Pv(), Nf, V, roughness) * Ks);
    return {Ci * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Eroded, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
