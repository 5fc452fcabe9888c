#pragma once
// plastic: RenderMan's standard plastic.
//   Ci = Os*(Cs*(Ka*ambient() + Kd*diffuse(Nf)) + specularcolor*Ks*specular(Nf, V, roughness)), Oi = Os
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"

namespace shaders {

struct Plastic {
  static constexpr const char* kName = "plastic";
  static constexpr const char* kSummary = "RenderMan standard plastic";
  static constexpr Inputs kInputs = kPosition | kNormal | kView | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::None;
#define SHADEBAKE_PLASTIC_PARAMS(P) \
  P(double, Ka, 1)                  \
  P(double, Kd, 0.5)                \
  P(double, Ks, 0.5)                \
  P(double, roughness, 0.1)         \
  P(Color<double>, specularcolor, {1.0, 1.0, 1.0})
  SHADEBAKE_PARAMETERS(SHADEBAKE_PLASTIC_PARAMS)
#undef SHADEBAKE_PLASTIC_PARAMS
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace shading;
    Vec3<S> Nf = front_normal(g), V = view_vector(g), P = g.Pv();
    Color<S> Ci = g.Cs * (ambient(g.lights) * Ka + diffuse(g.lights, P, Nf) * Kd) +
                  specularcolor * (specular(g.lights, P, Nf, V, roughness) * Ks);
    S Oi(g.Os);
    return {Ci * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Plastic, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
