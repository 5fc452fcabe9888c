// The SVBRDF product on disk: per-texel Ward/GMD parameter maps, the fit-error map, statistics.
//
// Format (version 2; version 1 had no lobe model and a 3-channel lobe.exr). One folder per object, beside its texture/ folder:
//
//   out/<scene>/<object>/svbrdf/
//     diffuse.exr    RGBA float32  RGB = rho_d (diffuse albedo, linear), A = coverage: 1 where the
//                                  texel lies in a UV chart and was fitted, 0 elsewhere
//     specular.exr   RGB  float32  rho_s (specular albedo of the lobe, linear)
//     lobe.exr       RGBA float32  A = the lobe model (brdf_params.hpp: 0 = Ward, 1 = RenderMan).
//                                  Ward: R = a_t (roughness along the lobe tangent), G = a_b (along
//                                  the bitangent), B = psi, the tangent angle in radians, in the
//                                  canonical range (-pi/4, pi/4] (canonical()). RenderMan: R = G =
//                                  the roughness (lobe pow(n.h, 1 / roughness)), B = 0
//     normal.exr     RGB  float32  the lobe normal n, unit, in the texel reference frame
//                                  (T0, B0, N0) of frame.hpp (z > 0; not encoded to [0, 1])
//     ambient.exr    RGBA float32  RGB = the shader's Ci under an ambient light of intensity 1
//                                  alone (RenderMan's Ka * ambient() terms, which one distant light
//                                  never shows, so the fit cannot hold them), A = Oi, the opacity;
//                                  both taken with the view along N0 (our shaders' ambient term and
//                                  opacity do not depend on the view or the lights)
//     fit_error.exr  Y    float32  the fit error: relative RMS of the fit over all the texel's
//                                  acquired samples (sample.hpp: relative_rms), weighted by their
//                                  measure and, with the default weighting, the view cosine, but
//                                  never by the fit's cut or relative residuals (fit_weights.hpp:
//                                  error_weighting); 0 outside the charts
//     stats.json     statistics, see map_statistics() below and the bake's additions
//     gltf_*.png     the glTF copy's textures (gltf_material.hpp)
//
// All images have the texture's size and orientation: texel (i, j) covers s in [i/W, (i+1)/W],
// t in [j/H, (j+1)/H], row j = 0 at the top of the image (t = 0, glTF convention). Texels outside
// the charts hold neutral parameters (albedos 0, roughness (1, 1), psi 0, n = (0, 0, 1)), which
// the bake's dilation replaces near chart borders (coverage stays 0 there); their ambient and
// opacity are 0.
//
// Evaluating a texel (the viewer's BRDF mode does the same per pixel): rebuild the reference frame
// from the mesh's interpolated normal N0 and tangent T0 = dP/ds (B0 = N0 x T0), turn n into world
// space, build t from psi as ward.hpp's lobe_frame() does (Ward texels), and evaluate the texel's
// model's Ci (brdf_params.hpp: radiance) for each distant light (Ci scales with the light's intensity and colour); add the ambient light's
// intensity * colour * ambient.rgb. Ci is premultiplied by Oi like RenderMan's (and the texture
// product's): blend with ambient.a as premultiplied alpha.
//
// Manifest entry (manifest.json, bake/io/README.md, per object, paths relative to the manifest):
//   "svbrdf": {"diffuse": "<object>/svbrdf/diffuse.exr", "specular": ".../specular.exr",
//              "lobe": ".../lobe.exr", "normal": ".../normal.exr", "ambient": ".../ambient.exr",
//              "error": ".../fit_error.exr", "stats": ".../stats.json"}
// with "display": "svbrdf" selecting the viewer's BRDF mode.
#pragma once

#include "io/svbrdf_files.hpp"
#include "svbrdf/brdf_params.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace svbrdf {

inline constexpr const char* kSvbrdfFormat = "shadebake-svbrdf";
inline constexpr int kSvbrdfVersion = 2;

struct SvbrdfMaps {
  int width = 0, height = 0;
  std::vector<BrdfParams> params;     // row-major, row 0 = top (t = 0)
  std::vector<Rgb> ambient;           // Ci under an ambient light of intensity 1 alone
  std::vector<float> opacity;         // Oi
  std::vector<float> fit_error;       // per texel, 0 where not covered
  std::vector<std::uint8_t> covered;  // 1 = fitted texel inside a chart

  SvbrdfMaps() = default;
  SvbrdfMaps(int width, int height);  // all texels neutral and uncovered
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * width + i; }
  static BrdfParams neutral();
};

// The file names inside the svbrdf/ folder (the format, with its reader, is in bake/io).
using io::SvbrdfFiles;

// Statistics of the maps themselves: format, version, model and conventions, resolution, the
// files, covered texels, the fit error over covered texels (mean, median, p95, max) and parameter
// ranges. The bake adds "acquisition" and "fit" objects (counters, times) before writing.
nlohmann::json map_statistics(const SvbrdfMaps& maps);

// Writes the six EXR files and stats.json into `folder` (created if needed) atomically: nothing
// is replaced unless every file was written. `stats` is written as given (start from
// map_statistics()). Throws std::runtime_error with a one-line message on failure and
// std::invalid_argument on inconsistent maps.
void write_svbrdf_maps(const std::filesystem::path& folder, const SvbrdfMaps& maps, const nlohmann::json& stats);

// Reads the six EXR files back (io::read_svbrdf_images: sizes and channels checked, io::InputError
// on a mismatch).
SvbrdfMaps read_svbrdf_maps(const std::filesystem::path& folder);

}  // namespace svbrdf
