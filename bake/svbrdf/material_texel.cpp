#include "svbrdf/material_texel.hpp"

#include "shaders/evaluate.hpp"

#include <stdexcept>

namespace svbrdf {

namespace {

shading::Vec3<double> to_shading(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 from_shading(const shading::Vec3<double>& v) { return {v.x, v.y, v.z}; }

}  // namespace

MaterialTexel::MaterialTexel(const shaders::Material& material, const surface::TextureSurface& surface,
                             const surface::Rect& texel)
    : material_(material), surface_(surface), texel_(texel) {
  double sc = 0.5 * (texel.s0 + texel.s1), tc = 0.5 * (texel.t0 + texel.t1);
  std::optional<surface::PieceId> piece = surface.piece_at(sc, tc);
  if (!piece) throw std::invalid_argument("svbrdf texel: its centre lies outside every chart");
  centre_piece_ = *piece;
  frame_ = frame_at({0.5, 0.5});
}

surface::PieceId MaterialTexel::piece_at(double s, double t) const {
  return surface_.piece_at(s, t).value_or(centre_piece_);
}

TexelFrame MaterialTexel::frame_at(const Eigen::Vector2d& offset) const {
  const double s = texel_.s0 + offset.x() * (texel_.s1 - texel_.s0);
  const double t = texel_.t0 + offset.y() * (texel_.t1 - texel_.t0);
  surface::Geometry<double> g = surface_.geometry(piece_at(s, t), s, t);
  try {
    return TexelFrame::from_normal_tangent(from_shading(shading::value_of(g.N)), from_shading(shading::Du(g.P)));
  } catch (const std::invalid_argument&) {
    // dP/ds vanishes (a pole or an apex): the centre's frame, if the texel has one.
    if (offset == Eigen::Vector2d(0.5, 0.5)) throw;
    return frame_;
  }
}

MaterialTexel::Evaluation MaterialTexel::shade(const Eigen::Vector2d& offset,
                                               const std::vector<shading::LightSpec>& specs,
                                               const Vec3& view_world) const {
  double w = texel_.s1 - texel_.s0, h = texel_.t1 - texel_.t0;
  double s = texel_.s0 + offset.x() * w, t = texel_.t0 + offset.y() * h;
  const surface::PieceId piece = piece_at(s, t);
  std::vector<shading::Light<double>> lights = shading::make_lights<double>(specs);
  shading::Vec3<double> view = to_shading(view_world.normalized());
  shaders::ShadeInput<double> in{s, t, w, h, &view};
  surface::Geometry<double> geo = surface_.geometry(piece, s, t);
  shading::Vec3<double> eye = shading::value_of(geo.P) + view;  // unused when the view is given
  shading::Shaded<double> r =
      shaders::evaluate(material_, surface_, piece, std::span<const shading::Light<double>>(lights), eye, in);
  return {Rgb(r.Ci.r, r.Ci.g, r.Ci.b), r.Oi};
}

Rgb MaterialTexel::point(const Eigen::Vector2d& offset, const Vec3& light_local, const Vec3& view_local) const {
  const TexelFrame f = frame_at(offset);
  return point_world(offset, f.to_world(light_local), f.to_world(view_local));
}

Rgb MaterialTexel::point_world(const Eigen::Vector2d& offset, const Vec3& light_world, const Vec3& view_world) const {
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
