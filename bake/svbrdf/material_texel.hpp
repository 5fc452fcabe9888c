// One texel of a material on a surface, seen as a TexelShader (acquisition.hpp): the shader's
// point sample under one distant light of intensity 1 and colour (1, 1, 1) and no ambient light,
// with the view direction given as an input (I = -view), as the SVBRDF fit needs it.
//
// The texel's reference frame (frame.hpp) is taken at its centre: N0 = the surface's shading
// normal (normalised, before any bump the shader applies; the fit's normal then carries the bump),
// T0 = dP/du, which runs along s on every surface (parametric charts map u to s with a positive
// scale, meshes use u = s).
#pragma once

#include "svbrdf/acquisition.hpp"

#include "shaders/material.hpp"
#include "surface/texture_surface.hpp"

namespace svbrdf {

class MaterialTexel final : public TexelShader {
 public:
  // texel: the texel's rectangle in texture space. Throws std::invalid_argument when the texel's
  // centre lies outside every chart of the surface.
  MaterialTexel(const shaders::Material &material, const surface::TextureSurface &surface,
                const surface::Rect &texel);

  Rgb point(const Eigen::Vector2d &texel_offset, const Vec3 &light_world,
            const Vec3 &view_world) const override;
  // No area evaluation yet: it needs the affine number type (aa branch) in the shaders.
  std::optional<AreaResponse> area(const BrdfDomainBox &) const override { return std::nullopt; }

  const TexelFrame &frame() const { return frame_; }

  // Ci under an ambient light of intensity 1 alone, and Oi, at the texel's centre with the view
  // along N0 (maps.hpp: ambient.exr).
  Rgb ambient_response() const;
  double opacity() const;

 private:
  struct Evaluation {
    Rgb ci;
    double oi;
  };
  Evaluation shade(const Eigen::Vector2d &texel_offset, const std::vector<shading::LightSpec> &lights,
                   const Vec3 &view_world) const;

  const shaders::Material &material_;
  const surface::TextureSurface &surface_;
  surface::Rect texel_;
  surface::PieceId centre_piece_;
  TexelFrame frame_;
};

}  // namespace svbrdf
