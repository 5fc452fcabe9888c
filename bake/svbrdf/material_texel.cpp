#include "svbrdf/material_texel.hpp"

#include "shaders/evaluate.hpp"

#include <stdexcept>

namespace svbrdf {

namespace {

shading::Vec3<double> to_shading(const Vec3 &v) { return {v.x(), v.y(), v.z()}; }
Vec3 from_shading(const shading::Vec3<double> &v) { return {v.x, v.y, v.z}; }

}  // namespace

MaterialTexel::MaterialTexel(const shaders::Material &material,
                             const surface::TextureSurface &surface, const surface::Rect &texel)
    : material_(material), surface_(surface), texel_(texel) {
  double sc = 0.5 * (texel.s0 + texel.s1), tc = 0.5 * (texel.t0 + texel.t1);
  std::optional<surface::PieceId> piece = surface.piece_at(sc, tc);
  if (!piece) throw std::invalid_argument("svbrdf texel: its centre lies outside every chart");
  centre_piece_ = *piece;
  surface::Geometry<double> g = surface.geometry(centre_piece_, sc, tc);
  frame_ = TexelFrame::from_normal_tangent(from_shading(shading::value_of(g.N)),
                                           from_shading(shading::Du(g.P)));
}

MaterialTexel::Evaluation MaterialTexel::shade(const Eigen::Vector2d &offset,
                                               const std::vector<shading::LightSpec> &specs,
                                               const Vec3 &view_world) const {
  double w = texel_.s1 - texel_.s0, h = texel_.t1 - texel_.t0;
  double s = texel_.s0 + offset.x() * w, t = texel_.t0 + offset.y() * h;
  // The piece under the sample; near a chart border, the centre's piece extended smoothly.
  surface::PieceId piece = surface_.piece_at(s, t).value_or(centre_piece_);
  std::vector<shading::Light<double>> lights = shading::make_lights<double>(specs);
  shading::Vec3<double> view = to_shading(view_world.normalized());
  shaders::ShadeInput<double> in{s, t, w, h, &view};
  surface::Geometry<double> geo = surface_.geometry(piece, s, t);
  shading::Vec3<double> eye = shading::value_of(geo.P) + view;  // unused when the view is given
  shading::Shaded<double> r = shaders::evaluate(material_, surface_, piece,
                                                std::span<const shading::Light<double>>(lights), eye, in);
  return {Rgb(r.Ci.r, r.Ci.g, r.Ci.b), r.Oi};
}

Rgb MaterialTexel::point(const Eigen::Vector2d &offset, const Vec3 &light_world,
                         const Vec3 &view_world) const {
  shading::LightSpec distant;
  distant.type = shading::LightType::Distant;
  distant.intensity = 1.0;
  distant.direction = to_shading(-light_world.normalized());  // where the light travels
  return shade(offset, {distant}, view_world).ci;
}

Rgb MaterialTexel::ambient_response() const {
  shading::LightSpec ambient;
  ambient.type = shading::LightType::Ambient;
  ambient.intensity = 1.0;
  return shade({0.5, 0.5}, {ambient}, frame_.normal()).ci;
}

double MaterialTexel::opacity() const { return shade({0.5, 0.5}, {}, frame_.normal()).oi; }

}  // namespace svbrdf
