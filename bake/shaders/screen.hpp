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
  double Ks = 0.5, Kd = 0.5, Ka = 0.1, roughness = 0.1, density = 0.25, frequency = 20;
  Color<double> specularcolor{1.0, 1.0, 1.0};

  template <class Self, class F>
  static void params(Self& self, F&& f) {
    f("Ks", self.Ks);
    f("Kd", self.Kd);
    f("Ka", self.Ka);
    f("roughness", self.roughness);
    f("density", self.density);
    f("frequency", self.frequency);
    f("specularcolor", self.specularcolor);
  }
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    S ss = fract(g.s.v * frequency);
    S tt = fract(g.t.v * frequency);
    S opaque = max(1.0 - step(S(density), ss), 1.0 - step(S(density), tt));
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
