#include "svbrdf/material_texel.hpp"

#include "shaders/evaluate.hpp"

#include "sample/aa_forms.hpp"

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

bool MaterialTexel::area(const sample::Domain& domain, const sample::Region& region, sample::AreaSample& out) const {
  using aa::Affine;
  using namespace aa;
  out = sample::AreaSample{};
  const double w = texel_.s1 - texel_.s0, h = texel_.t1 - texel_.t0;
  const sample::AxisRange ru = sample::axis_range(domain, region, kTexelU);
  const sample::AxisRange rv = sample::axis_range(domain, region, kTexelV);
  thread_local std::vector<surface::PieceId> pieces;
  pieces.clear();
  surface_.pieces_overlapping(
      surface::Rect{texel_.s0 + ru.lo * w, texel_.t0 + rv.lo * h, texel_.s0 + ru.hi * w, texel_.t0 + rv.hi * h},
      pieces);
  // Near a chart border the part of the texel outside every chart is shaded by the centre's
  // piece extended smoothly (as point() does).
  if (pieces.empty()) pieces.push_back(centre_piece_);
  out.evaluations = 0;
  // Directions are relative to the frame at the centre of the region's texel part.
  const TexelFrame frame = frame_at({ru.centre, rv.centre});
  bool first = true;
  for (const surface::PieceId piece : pieces) {
    sample::AffineInputs in(domain, region, symbols_);
    const Affine s = texel_.s0 + in.x[kTexelU] * w;
    const Affine t = texel_.t0 + in.x[kTexelV] * h;
    // A (theta, phi) box of directions through the reference frame into world space.
    auto direction = [&](const Affine& theta, const Affine& phi) {
      const Affine r = sin(theta), z = cos(theta);
      const Affine x = r * cos(phi), y = r * sin(phi);
      const Vec3 &T = frame.tangent(), &B = frame.bitangent(), &N = frame.normal();
      return shading::Vec3<Affine>(x * T.x() + y * B.x() + z * N.x(), x * T.y() + y * B.y() + z * N.y(),
                                   x * T.z() + y * B.z() + z * N.z());
    };
    const shading::Vec3<Affine> light = direction(in.x[kLightTheta], in.x[kLightPhi]);
    const shading::Vec3<Affine> view = direction(in.x[kViewTheta], in.x[kViewPhi]);
    shading::Light<Affine> distant;
    distant.type = shading::LightType::Distant;
    distant.intensity = 1.0;
    distant.direction = -light;  // where the light travels
    const std::vector<shading::Light<Affine>> lights{distant};
    const shaders::ShadeInput<Affine> input{s, t, Affine(w), Affine(h), &view};
    const shading::Vec3<double> eye(0.0, 0.0, 0.0);  // unused: the view is given
    const shading::Shaded<Affine> r = shaders::evaluate<Affine>(
        material_, surface_, piece, std::span<const shading::Light<Affine>>(lights), eye, input);
    sample::AreaSample one;
    sample::fill_sample(std::array<Affine, 3>{r.Ci.r, r.Ci.g, r.Ci.b}, 3, in.id, domain.axes, one);
    one.evaluations = 1;
    if (first)
      out = one;
    else
      sample::join_into(out, one, 3, domain.axes);
    first = false;
  }
  return true;
}

double MaterialTexel::opacity() const { return shade({0.5, 0.5}, {}, frame_.normal()).oi; }

}  // namespace svbrdf
