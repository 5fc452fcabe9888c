#pragma once
// RenderMan's standard lights and the illumination built-ins ambient(), diffuse(), specular().
//   ambient:  Cl = intensity * lightcolor (no direction).
//   distant:  L = -direction (direction is where the light travels, RenderMan's to - from),
//             Cl = intensity * lightcolor.
//   point:    L = position - P, Cl = intensity * lightcolor / |L|^2.
// A light's direction or position may be S-valued (the SVBRDF bake passes the light direction as
// range inputs); colour and intensity are plain numbers.

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "shading/vec.hpp"

namespace shading {

enum class LightType { Ambient, Distant, Point };

// A light as a scene file gives it.
struct LightSpec {
  LightType type = LightType::Ambient;
  Color<double> color{1.0, 1.0, 1.0};
  double intensity = 1.0;
  Vec3<double> direction{0.0, 0.0, -1.0};  // distant: where the light travels
  Vec3<double> position{0.0, 0.0, 0.0};    // point
};

template <class S>
struct Light {
  LightType type = LightType::Ambient;
  Color<double> color{1.0, 1.0, 1.0};
  double intensity = 1.0;
  Vec3<S> direction;  // distant
  Vec3<S> position;   // point
};

template <class S>
Light<S> make_light(const LightSpec& spec) {
  Light<S> l;
  l.type = spec.type;
  l.color = spec.color;
  l.intensity = spec.intensity;
  l.direction = Vec3<S>(S(spec.direction.x), S(spec.direction.y), S(spec.direction.z));
  l.position = Vec3<S>(S(spec.position.x), S(spec.position.y), S(spec.position.z));
  return l;
}
template <class S>
std::vector<Light<S>> make_lights(std::span<const LightSpec> specs) {
  std::vector<Light<S>> out;
  out.reserve(specs.size());
  for (const auto& s : specs) out.push_back(make_light<S>(s));
  return out;
}

// ambient() = sum of the ambient lights' Cl.
template <class S>
Color<S> ambient(std::span<const Light<S>> lights) {
  Color<double> sum(0.0, 0.0, 0.0);
  for (const auto& l : lights)
    if (l.type == LightType::Ambient) sum = sum + l.color * l.intensity;
  return Color<S>(S(sum.r), S(sum.g), S(sum.b));
}

// Calls f(L, Cl) for each non-ambient light as seen from P: L points from P to the light (not
// normalised), Cl the light's colour arriving at P.
template <class S, class F>
void illuminance(std::span<const Light<S>> lights, const Vec3<S>& P, F&& f) {
  for (const auto& l : lights) {
    if (l.type == LightType::Distant) {
      Color<double> c = l.color * l.intensity;
      f(-l.direction, Color<S>(S(c.r), S(c.g), S(c.b)));
    } else if (l.type == LightType::Point) {
      Vec3<S> L = l.position - P;
      S inv_d2 = 1.0 / dot(L, L);
      Color<double> c = l.color * l.intensity;
      f(L, Color<S>(c.r * inv_d2, c.g * inv_d2, c.b * inv_d2));
    }
  }
}

// diffuse(N) = sum over non-ambient lights of Cl * max(0, normalize(L) . N).  N unit length.
template <class S>
Color<S> diffuse(std::span<const Light<S>> lights, const Vec3<S>& P, const Vec3<S>& N) {
  using namespace aa;
  Color<S> sum(S(0.0), S(0.0), S(0.0));
  illuminance(lights, P, [&](const Vec3<S>& L, const Color<S>& Cl) {
    S cosine = max(S(0.0), unit_component(dot(normalize(L), N)));  // two unit vectors: in [-1, 1]
    sum = sum + Cl * cosine;
  });
  return sum;
}

// pow(x, 1/roughness) for x >= 0: an integer power when 1/roughness is a whole number (the
// defaults 0.1 and 0.25 give 10 and 4), else the real power.
template <class S>
S specular_power(const S& x, double roughness) {
  using namespace aa;
  double e = 1.0 / roughness;
  if (e == std::floor(e) && e >= 1.0 && e <= 1024.0) return pow(x, int(e));
  return pow(x, e);
}

// specular(N, V, roughness) = sum over non-ambient lights of
//   Cl * pow(max(0, N . normalize(normalize(L) + V)), 1/roughness).   N, V unit length.
template <class S>
Color<S> specular(std::span<const Light<S>> lights, const Vec3<S>& P, const Vec3<S>& N, const Vec3<S>& V,
                  double roughness) {
  using namespace aa;
  Color<S> sum(S(0.0), S(0.0), S(0.0));
  illuminance(lights, P, [&](const Vec3<S>& L, const Color<S>& Cl) {
    Vec3<S> H = normalize(normalize(L) + V);
    S c = max(S(0.0), unit_component(dot(N, H)));  // two unit vectors: in [-1, 1]
    sum = sum + Cl * specular_power(c, roughness);
  });
  return sum;
}

}  // namespace shading
