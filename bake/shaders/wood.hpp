#pragma once
// wood: concentric growth rings around the shader-space x axis (SHADERS.md).
//   PP = shader-space P;  PP += noise(PP) (point-valued)
//   r = sqrt(PP.y^2 + PP.z^2) * ringscale;  r += abs(noise(r));  r -= floor(r)
//   r = smoothstep(0, 0.8, r) - smoothstep(0.83, 1, r)
//   Ci = mix(lightwood, darkwood, r), Oi = Os
//   Ci = Oi*Ci*(Ka*ambient() + Kd*diffuse(Nf)) + (0.3*r + 0.7)*Ks*specular(Nf, V, roughness)
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"
#include "shading/noise.hpp"

namespace shaders {

struct Wood {
  static constexpr const char* kName = "wood";
  static constexpr const char* kSummary = "solid wood rings with noise (Table 1)";
  static constexpr Inputs kInputs = kPosition | kNormal | kView | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::None;
#define SHADEBAKE_WOOD_PARAMS(P)                  \
  P(double, ringscale, 10)                        \
  P(Color<double>, lightwood, {0.3, 0.12, 0.03})  \
  P(Color<double>, darkwood, {0.05, 0.01, 0.005}) \
  P(double, Ka, 0.2)                              \
  P(double, Kd, 0.4)                              \
  P(double, Ks, 0.6)                              \
  P(double, roughness, 0.1)
  SHADEBAKE_PARAMETERS(SHADEBAKE_WOOD_PARAMS)
#undef SHADEBAKE_WOOD_PARAMS
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    Vec3<S> PP = g.shader_from_world.point(g.Pv());
    PP += point_noise(PP);
    S r = sqrt(PP.y * PP.y + PP.z * PP.z) * ringscale;
    r += abs(noise(r));
    // r -= floor(r); r = smoothstep(0, 0.8, r) - smoothstep(0.83, 1, r), in one: the ring profile
    // is continuous across the ring boundary (0 at both ends), which fract_profile keeps.
    r = fract_profile(r, [](const S& u) { return S(smoothstep(0.0, 0.8, u) - smoothstep(0.83, 1.0, u)); });
    Color<S> Ci = mix(lightwood, darkwood, r);
    S Oi(g.Os);
    Vec3<S> Nf = front_normal(g), V = view_vector(g), P = g.Pv();
    Ci = Ci * Oi * (ambient(g.lights) * Ka + diffuse(g.lights, P, Nf) * Kd) +
         specular(g.lights, P, Nf, V, roughness) * ((0.3 * r + 0.7) * Ks);
    return {Ci, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Wood, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
