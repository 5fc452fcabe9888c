#pragma once
// Shading a scene object at one point with 200-bit MPFR floats: the concrete shader and patch
// types, reached through the registry's instances, evaluate their templates over the MPFR type.
#include <boost/multiprecision/mpfr.hpp>
#include <stdexcept>

#include "aa/aa.hpp"
#include "scene/bake_object.hpp"
#include "shaders/all_shaders.hpp"
#include "shaders/evaluate.hpp"
#include "shading/noise_impl.hpp"
#include "shading/spline.hpp"
#include "surface/parametric_surface.hpp"
#include "scene/world_surface.hpp"

namespace bake::testing {

using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<200>, boost::multiprecision::et_off>;

template <class Sh>
bool try_shade(const shaders::Material& m, const shading::ShadingGlobals<Mp>& g, shading::Shaded<Mp>& out) {
  const auto* inst = dynamic_cast<const shaders::ShaderInstanceOf<Sh>*>(&m.instance());
  if (!inst) return false;
  out = inst->shader().template shade<Mp>(g);
  return true;
}

template <class... Sh>
bool try_shade_any(shaders::ShaderList<Sh...>, const shaders::Material& m, const shading::ShadingGlobals<Mp>& g,
                   shading::Shaded<Mp>& out) {
  return (try_shade<Sh>(m, g, out) || ...);
}

inline shading::Shaded<Mp> shade_mp(const shaders::Material& m, const shading::ShadingGlobals<Mp>& g) {
  shading::Shaded<Mp> r;
  if (try_shade_any(shaders::AllShaders{}, m, g, r)) return r;
  throw std::runtime_error("shade_mp: unknown shader");
}

template <class Shape>
bool try_patch(const surface::Patch& p, const Mp& u, const Mp& v, surface::PatchPoint<Mp>& out) {
  const auto* sp = dynamic_cast<const surface::ShapePatch<Shape>*>(&p);
  if (!sp) return false;
  out = sp->template evaluate<Mp>(u, v);
  return true;
}

// The object's channels (Ci premultiplied, Oi) at (s, t) on `piece` with MPFR; parametric
// surfaces only.
inline std::array<Mp, 4> shade_object_mp(const BakeObject& o, surface::PieceId piece, double s, double t, double ds,
                                         double dt) {
  const auto* world = dynamic_cast<const WorldSurface*>(o.surface.get());
  const auto* surf = world ? dynamic_cast<const surface::ParametricSurface*>(&world->object()) : nullptr;
  if (!surf) throw std::runtime_error("shade_object_mp: parametric surfaces only");
  const Mp ms(s), mt(t);
  const surface::Geometry<Mp> object = surf->geometry_with(piece, ms, mt, [&](const Mp& u, const Mp& v) {
    surface::PatchPoint<Mp> r;
    const surface::Patch& p = surf->patch(piece);
    if (try_patch<surface::SphereShape>(p, u, v, r) || try_patch<surface::BezierShape>(p, u, v, r) ||
        try_patch<surface::PlaneShape>(p, u, v, r) || try_patch<surface::TorusShape>(p, u, v, r) ||
        try_patch<surface::CylinderShape>(p, u, v, r))
      return r;
    throw std::runtime_error("shade_object_mp: unknown patch");
  });
  const surface::Geometry<Mp> geo = world->to_world(object);
  const std::vector<shading::Light<Mp>> lights = shading::make_lights<Mp>(o.lights);
  const shaders::ShadeInput<Mp> in{ms, mt, Mp(ds), Mp(dt)};
  const shading::ShadingGlobals<Mp> g =
      shaders::make_globals<Mp>(*o.material, geo, std::span<const shading::Light<Mp>>(lights), o.eye, in);
  const shading::Shaded<Mp> r = shade_mp(*o.material, g);
  return {r.Ci.r, r.Ci.g, r.Ci.b, r.Oi};
}

}  // namespace bake::testing
