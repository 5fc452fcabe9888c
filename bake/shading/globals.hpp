#pragma once
// The shading globals over a number type S (RenderMan's names), as the shaders read them, and the
// shader outputs. P and N carry their partial derivatives with respect to the surface parameters
// u and v (dual numbers), so Du, Dv, calculatenormal and area are exact.

#include <span>

#include "shading/dual.hpp"
#include "shading/light.hpp"
#include "shading/vec.hpp"

namespace shading {

template <class S>
struct ShadingGlobals {
  Vec3<Dual<S>> P;                  // world-space position; P.x.du = dPdu.x etc.
  Vec3<Dual<S>> N;                  // shading normal (not necessarily unit), with its derivatives
  Vec3<S> Ng;                       // geometric normal (not necessarily unit)
  Dual<S> s, t;                     // texture coordinates (glTF TEXCOORD_0) with their u, v derivatives
  S u, v;                           // surface parameters
  S du, dv;                         // size of the area being sampled in u and v
  Vec3<S> I;                        // incident direction: P - E, or minus the view direction input
  Vec3<double> E;                   // eye position
  Color<double> Cs{1.0, 1.0, 1.0};  // surface colour
  double Os = 1.0;                  // surface opacity (grey: Oi is one channel)
  // +1 where dPdu x dPdv points along N, -1 where the parametrisation is left-handed (glTF texture
  // space has t downwards): calculatenormal multiplies by it so its result is oriented like N.
  double orientation = 1.0;
  Transform shader_from_world;  // shader space = shader_from_world * world
  std::span<const Light<S>> lights;

  Vec3<S> Pv() const { return value_of(P); }
  Vec3<S> Nv() const { return value_of(N); }
  Vec3<S> dPdu() const { return Du(P); }
  Vec3<S> dPdv() const { return Dv(P); }
};

// calculatenormal oriented like N (see ShadingGlobals::orientation).
template <class S>
Vec3<S> calculatenormal(const Vec3<Dual<S>>& p, const ShadingGlobals<S>& g) {
  Vec3<S> n = cross(Du(p), Dv(p));
  return g.orientation < 0 ? -n : n;
}

template <class S>
struct Shaded {
  Color<S> Ci;  // premultiplied by Oi
  S Oi;
};

}  // namespace shading
