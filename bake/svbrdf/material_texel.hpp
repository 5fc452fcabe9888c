// One texel of a material on a surface, seen as a TexelShader (acquisition.hpp): the shader's
// point sample under one distant light of intensity 1 and colour (1, 1, 1) and no ambient light,
// with the view direction given as an input (I = -view), as the SVBRDF fit needs it.
//
// The reference frame (frame.hpp) at a point of the texel: N0 = the surface's shading normal
// there (normalised, before any bump the shader applies; the fit's normal then carries the bump),
// T0 = dP/du, which runs along s on every surface (parametric charts map u to s with a positive
// scale, meshes use u = s). Directions handed to point() are in the frame of the
// point sampled (acquisition.hpp), and turned into world space here.
#pragma once

#include "svbrdf/acquisition.hpp"

#include "shaders/material.hpp"
#include "surface/texture_surface.hpp"

namespace svbrdf {

class MaterialTexel final : public TexelProbe {
 public:
  // texel: the texel's rectangle in texture space. Throws std::invalid_argument when the texel's
  // centre lies outside every chart of the surface.
  MaterialTexel(const shaders::Material& material, const surface::TextureSurface& surface, const surface::Rect& texel);

  Rgb point(const Eigen::Vector2d& texel_offset, const Vec3& light_local, const Vec3& view_local) const override;

  // The reference frame at the texel's centre, and at any point of the texel.
  const TexelFrame& frame() const { return frame_; }
  TexelFrame frame_at(const Eigen::Vector2d& texel_offset) const;
  // Ci for world-space directions at a point of the texel (tests, references).
  Rgb point_world(const Eigen::Vector2d& texel_offset, const Vec3& light_world, const Vec3& view_world) const;

  // Ci under an ambient light of intensity 1 alone, and Oi, at the texel's centre with the view
  // along N0 (maps.hpp: ambient.exr).
  Rgb ambient_response() const override;
  double opacity() const override;

 private:
  struct Evaluation {
    Rgb ci;
    double oi;
  };
  Evaluation shade(const Eigen::Vector2d& texel_offset, const std::vector<shading::LightSpec>& lights,
                   const Vec3& view_world) const;
  // The piece under a point of the texel (near a chart border, the centre's piece extended).
  surface::PieceId piece_at(double s, double t) const;

  const shaders::Material& material_;
  const surface::TextureSurface& surface_;
  surface::Rect texel_;
  surface::PieceId centre_piece_;
  TexelFrame frame_;
};

}  // namespace svbrdf
