#pragma once
// marble: the RenderMan Companion's blue marble (SHADERS.md).
//   PP = shader-space P * txtscale, pixelsize = sqrt(area(PP))
//   turbulence: see shading/turbulence.hpp (footprint-dependent octaves, at most 16)
//   csp = clamp(4*turbulence - 3, 0, 1);  Ci = spline(csp; 13 blue knots)
//   Ci *= Ka*ambient() + Kd*diffuse(Nf);  Oi = Os;  Ci *= Oi
//   Ci += specularcolor*Ks*specular(Nf, V, roughness)
#include <array>

#include "shaders/shader.hpp"
#include "shaders/shader_macros.hpp"
#include "shading/spline.hpp"
#include "shading/turbulence.hpp"

namespace shaders {

// clang-format off
// a table: kept as written
inline constexpr std::array<Color<double>, 13> kMarbleKnots = {{
    {.25, .25, .35}, {.25, .25, .35}, {.20, .20, .30}, {.20, .20, .30}, {.20, .20, .30},
    {.25, .25, .35}, {.25, .25, .35}, {.15, .15, .26}, {.15, .15, .26}, {.10, .10, .20},
    {.10, .10, .20}, {.25, .25, .35}, {.10, .10, .20}}};
// clang-format on

struct Marble {
  static constexpr const char* kName = "marble";
  static constexpr const char* kSummary = "blue marble: spline of footprint-limited turbulence (Table 1)";
  static constexpr Inputs kInputs = kPosition | kNormal | kFootprint | kView | kLights;
  static constexpr Derivatives kDerivatives = Derivatives::Position;
#define SHADEBAKE_MARBLE_PARAMS(P) \
  P(double, Ks, 0.4)               \
  P(double, Kd, 0.6)               \
  P(double, Ka, 0.1)               \
  P(double, roughness, 0.1)        \
  P(double, txtscale, 1)           \
  P(Color<double>, specularcolor, {1.0, 1.0, 1.0})
  SHADEBAKE_PARAMETERS(SHADEBAKE_MARBLE_PARAMS)
#undef SHADEBAKE_MARBLE_PARAMS
  std::string validate() const { return check_roughness(roughness); }

  template <class S>
  Shaded<S> shade(const ShadingGlobals<S>& g) const {
    using namespace aa;
    using namespace shading;
    Vec3<Dual<S>> PPd = g.shader_from_world.point(g.P) * txtscale;
    S pixelsize = sqrt(area(PPd, g.du, g.dv));
    S turb = turbulence(value_of(PPd), pixelsize);
    S csp = clamp_range(4.0 * turb - 3.0, 0.0, 1.0);
    Color<S> Ci = spline(csp, std::span<const Color<double>>(kMarbleKnots));
    Vec3<S> Nf = front_normal(g), V = view_vector(g), P = g.Pv();
    Ci *= ambient(g.lights) * Ka + diffuse(g.lights, P, Nf) * Kd;
    S Oi(g.Os);
    Ci *= Oi;
    Ci += specularcolor * (specular(g.lights, P, Nf, V, roughness) * Ks);
    return {Ci, Oi};
  }
};
#define SHADEBAKE_X(S) SHADEBAKE_SHADER_EXTERN_ONE(Marble, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

}  // namespace shaders
