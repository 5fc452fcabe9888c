#pragma once
// The entry point the sampler calls: evaluate a material on one piece of a surface at texture
// coordinates (s, t) given as values of a number type S (double for a point sample, aa::Interval
// or aa::Affine for an area sample), and get Ci (premultiplied RGB) and Oi.
//
//   shaders::Material m = shaders::make_material("marble", {{"Ks", 0.3}});
//   auto surf = surface::make_teapot();
//   std::vector<shading::Light<S>> lights = shading::make_lights<S>(specs);
//   shaders::ShadeInput<S> in{s, t, ds, dt};          // s, t, ds, dt of type S
//   for (surface::PieceId p : pieces overlapping the region)   // surf->pieces_overlapping(...)
//     shading::Shaded<S> r = shaders::evaluate(m, *surf, p, lights, eye, in);  // r.Ci, r.Oi
//
// Inputs:
//  - s, t: texture coordinates (TEXCOORD_0). May reach a little outside the piece's chart or
//    triangle: the piece's formula extends smoothly there.
//  - ds, dt: the size of the area sampled in s and t (RenderMan's du, dv after the chart's
//    scale); use the texel size for a point sample that stands for a texel, 0 for a pure point.
//    Only footprint-aware shaders (marble) read them.
//  - view (optional): unit direction from the surface towards the eye, as S (the light-field bake
//    passes it as range inputs); then I = -view. Without it I = P - eye.
//  - lights: Light<S>, whose direction/position may be S-valued (the SVBRDF bake's light inputs).
// The material's Inputs (material.inputs()) say which of these the shader reads at all, and
// material.derivatives() which derivatives the surface must compute (evaluate passes it on).
#include <span>

#include "shaders/material.hpp"
#include "surface/texture_surface.hpp"

namespace shaders {

template <class S>
struct ShadeInput {
  S s, t;                         // texture coordinates
  S ds, dt;                       // footprint in texture space
  const Vec3<S>* view = nullptr;  // optional view direction (surface -> eye), unit length
};

// The shading globals for a piece's geometry (exposed so tests can drive any number type).
template <class S>
ShadingGlobals<S> make_globals(const Material& material, const surface::Geometry<S>& geo,
                               std::span<const shading::Light<S>> lights, const Vec3<double>& eye,
                               const ShadeInput<S>& in) {
  ShadingGlobals<S> g;
  g.P = geo.P;
  g.N = geo.N;
  g.Ng = geo.Ng;
  g.s = geo.s;
  g.t = geo.t;
  g.u = geo.u;
  g.v = geo.v;
  g.du = in.ds * geo.du_per_ds;
  g.dv = in.dt * geo.dv_per_dt;
  g.E = eye;
  if (in.view)
    g.I = -*in.view;
  else
    g.I = shading::value_of(geo.P) - Vec3<S>(S(eye.x), S(eye.y), S(eye.z));
  g.orientation = geo.orientation;
  g.lights = lights;
  material.apply(g);
  return g;
}

template <class S>
Shaded<S> evaluate(const Material& material, const surface::TextureSurface& surf, surface::PieceId piece,
                   std::span<const shading::Light<S>> lights, const Vec3<double>& eye, const ShadeInput<S>& in) {
  surface::Geometry<S> geo = surf.geometry(piece, in.s, in.t, material.derivatives());
  return material.shade(make_globals(material, geo, lights, eye, in));
}

}  // namespace shaders
