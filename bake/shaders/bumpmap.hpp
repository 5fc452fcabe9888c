#pragma once
// bumpmap (a reconstruction: no public source of the paper's bumpmap is known; at 59 flops per
// sample it was an analytic bump). SHADERS.md:
//   h = Km * sin(2*pi*frequency*s) * sin(2*pi*frequency*t)
//   N = calculatenormal(P + h*normalize(N)), Nf = faceforward(normalize(N), I), V = -normalize(I)
//   Ci = Os*(Cs*(Ka*ambient() + Kd*diffuse(Nf)) + Ks*specular(Nf, V, roughness)),  Oi = Os
// 2*pi is the double kTwoPi (the definition of the shader).
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"

namespace shaders {

inline constexpr double kTwoPi = 6.283185307179586;

struct Bumpmap {
  static constexpr const char* kName = "bumpmap";
  static constexpr const char* kSummary = "analytic sine bumps, plastic shading (Table 1, reconstruction)";
  static constexpr Inputs kInputs = kPosition | kNormal | kTexcoord | kView | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::Normal;
#define SHADEBAKE_BUMPMAP_PARAMS(P) \
  P(double, Km, 0.02)               \
  P(double, frequency, 8)           \
  P(double, Ka, 0.1)                \
  P(double, Kd, 0.6)                \
  P(double, Ks, 0.4)                \
  P(double, roughness, 0.1)
  SHADEBAKE_PARAMETERS(SHADEBAKE_BUMPMAP_PARAMS)
#undef SHADEBAKE_BUMPMAP_PARAMS
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    using D = Dual<S>;
    const double w = kTwoPi * frequency;
    D h = sin(g.s * w) * sin(g.t * w) * Km;
    Vec3<D> Pd = g.P + normalize(g.N) * h;
    Vec3<S> Nb = calculatenormal(Pd, g);
    Vec3<S> Nf = faceforward(normalize(Nb), g.I, g.Ng);
    Vec3<S> V = view_vector(g), P = g.Pv();
    Color<S> Ci =
        g.Cs * (ambient(g.lights) * Ka + diffuse(g.lights, P, Nf) * Kd) + specular(g.lights, P, Nf, V, roughness) * Ks;
    S Oi(g.Os);
    return {Ci * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Bumpmap, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
