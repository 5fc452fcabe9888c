#pragma once
// matte: Ci = Os*Cs*(Ka*ambient() + Kd*diffuse(Nf)), Oi = Os. Depends on the lights, not on the
// view: the view only picks which side Nf faces (faceforward), which is fixed on the front of a
// surface, so the input set leaves out kView.
#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"

namespace shaders {

struct Matte {
  static constexpr const char* kName = "matte";
  static constexpr const char* kSummary = "Lambertian matte (view-independent)";
  static constexpr Inputs kInputs = kPosition | kNormal | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::None;
#define SHADEBAKE_MATTE_PARAMS(P) \
  P(double, Ka, 1)                \
  P(double, Kd, 1)
  SHADEBAKE_PARAMETERS(SHADEBAKE_MATTE_PARAMS)
#undef SHADEBAKE_MATTE_PARAMS
  std::string validate() const { return {}; }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace shading;
    Vec3<S> Nf = front_normal(g);
    Color<S> Ci = g.Cs * (ambient(g.lights) * Ka + diffuse(g.lights, g.Pv(), Nf) * Kd);
    S Oi(g.Os);
    return {Ci * Oi, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Matte, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
