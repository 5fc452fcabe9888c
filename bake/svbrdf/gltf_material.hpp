// The glTF copy's material: an approximation of the fitted Ward/GMD texels in glTF 2.0's own
// metallic-roughness model with KHR_materials_anisotropy and KHR_materials_specular, so that any
// glTF viewer shows something close to the BRDF maps.
//
// Per texel (brdf_params.hpp parameters -> glTF):
//   - metallic = 0: every texel is the dielectric BRDF, whose specular layer carries the lobe.
//   - Roughness. The Ward exponent tan^2(th_h) (cos^2 / a_t^2 + sin^2 / a_b^2) is the Beckmann
//     distribution's; glTF's GGX with the same alpha has the same peak density 1 / (pi alpha^2)
//     and nearly the same core (GGX has longer tails). So alpha_ggx = alpha_ward on each axis.
//     glTF's anisotropy keeps the bitangent roughness at alpha = roughness^2 and widens the
//     anisotropy direction's to mix(alpha, 1, strength^2). Hence, with a_min = min(a_t, a_b),
//     a_max = max(a_t, a_b): roughness = sqrt(a_min), strength = sqrt((a_max - a_min) / (1 - a_min)),
//     and the anisotropy direction is the Ward axis of the larger roughness: angle psi if
//     a_t >= a_b, else psi + pi/2 (from the mesh tangent, counter-clockwise about the normal).
//     RenderMan texels (brdf_params.hpp): isotropic, alpha = sqrt(2 / (e + 2)) for the exponent
//     e = 1 / roughness (the usual Blinn-Phong to microfacet match); their rho_s is taken as F0
//     like Ward's, which is rough: the RenderMan lobe is not normalised. Only approximate, as
//     the copy is meant to be; the viewer's BRDF mode shows the model itself.
//   - Specular colour. The lobe's albedo is close to rho_s for every incidence (the GMD bound);
//     glTF's specular layer reflects about F0 at normal incidence, rising to 1 at grazing
//     (Schlick; the Ward lobe has no Fresnel rise: the largest deviation, at grazing angles).
//     So F0 = rho_s: specularColorTexture = rho_s (sRGB-encoded) with specularColorFactor 25,
//     since glTF's F0 is min(0.04 * specularColor, 1) for its default ior 1.5; specularFactor 1.
//   - Base colour. glTF weights the diffuse base by 1 - max(F) (about 1 - max_c rho_s at normal
//     incidence), so baseColor = rho_d / (1 - max_c rho_s), clamped to [0, 1], keeps rho_d there.
//   - Normal: the lobe normal in the reference frame is a tangent-space normal when the mesh's
//     TANGENT attribute is (T0, w = +1) (frame.hpp); normalTexture = n * 0.5 + 0.5.
// Not representable: the ambient response and opacity beyond baseColor alpha (the glTF copy
// shows opacity through baseColor's alpha channel = Oi).
//
// Textures (8-bit PNG, written beside the EXR maps, same size and orientation):
//   gltf_base_color.png          RGBA sRGB: baseColor, A = Oi
//   gltf_metallic_roughness.png  RGB linear: R 0, G roughness, B metallic (0)
//   gltf_normal.png              RGB linear: n * 0.5 + 0.5
//   gltf_anisotropy.png          RGB linear: RG = (cos, sin) of the direction * 0.5 + 0.5, B = strength
//   gltf_specular_color.png      RGB sRGB: F0 = rho_s
#pragma once

#include "svbrdf/maps.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace svbrdf {

struct GltfTexel {
  Rgb base_color = Rgb::Zero();      // linear
  double roughness = 1.0;            // glTF perceptual roughness (alpha = roughness^2)
  double anisotropy_strength = 0.0;  // [0, 1]
  double anisotropy_angle = 0.0;     // radians from the tangent, counter-clockwise about n
  Rgb specular_color = Rgb::Zero();  // F0, linear
  Vec3 normal = Vec3::UnitZ();       // tangent space
};

GltfTexel to_gltf(const BrdfParams& p);

// glTF's anisotropic GGX roughness pair (along the anisotropy direction, across it) for a texel,
// from the glTF parameters (KHR_materials_anisotropy: a_t = mix(r^2, 1, s^2), a_b = r^2).
std::pair<double, double> gltf_alphas(const GltfTexel& g);

struct GltfTextureFiles {
  static constexpr const char* base_color = "gltf_base_color.png";
  static constexpr const char* metallic_roughness = "gltf_metallic_roughness.png";
  static constexpr const char* normal = "gltf_normal.png";
  static constexpr const char* anisotropy = "gltf_anisotropy.png";
  static constexpr const char* specular_color = "gltf_specular_color.png";
};

// Writes the five PNGs into `folder` atomically (all or none replaced).
void write_gltf_textures(const std::filesystem::path& folder, const SvbrdfMaps& maps);

// Where the glTF document keeps the five textures (indices into its "textures" array).
struct GltfTextureIndices {
  int base_color = 0, metallic_roughness = 1, normal = 2, anisotropy = 3, specular_color = 4;
};

// The material object for the glTF copy's "materials" array; the document must also list
// "KHR_materials_anisotropy" and "KHR_materials_specular" in extensionsUsed. alphaMode BLEND when
// `blend` (some texel has opacity < 1), else OPAQUE.
nlohmann::json gltf_material(const std::string& name, const GltfTextureIndices& textures, bool blend);

// 8-bit encodings used by the textures (bake/io's sRGB transfer and rounding; exposed for tests).
std::uint8_t encode_srgb8(double linear);
std::uint8_t encode_unorm8(double value);

}  // namespace svbrdf
