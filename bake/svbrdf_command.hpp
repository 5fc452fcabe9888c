#pragma once
// `bake svbrdf`: fit every object of a scene (or one object given on the command line) as a
// space-variant BRDF (bake/svbrdf): per texel a Lambertian + anisotropic Ward lobe fitted to the
// shader's response to one distant light, acquired adaptively (affine area samples over texel x
// light x view, refined where the highlights are) or uniformly. Writes per object
//   <out>/<scene>/<object>/svbrdf/{diffuse,specular,lobe,normal,ambient,fit_error}.exr, stats.json,
//   fit_error.png, gltf_*.png and model.gltf/.bin (the glTF copy with KHR_materials_anisotropy,
//   KHR_materials_specular and TANGENT),
// and the object's "svbrdf" entry in <out>/<scene>/manifest.json (display "svbrdf"; an existing
// entry keeps its texture and glTF).
#include <CLI/App.hpp>
#include <optional>
#include <string>
#include <vector>

namespace bake {

struct SvbrdfOptions {
  std::string scene;
  std::string model;
  std::string shader;
  std::vector<std::string> params;
  std::string material;
  std::optional<std::string> res;       // N or WxH; default 64 (the scene's texture resolution is not used)
  std::optional<int> dilate;            // default: the scene's, else 4
  std::string acquisition = "uniform";  // README "Acquisition": uniform wins at equal fit error
  double tolerance = 0.125;             // adaptive: 2 x the non-linear remainder allowed
  int cells = 4;                        // adaptive base grid: cells x 2 cells per hemisphere
  int subLevels = 1;
  int texelLevels = 1;
  bool texelCentre = false;
  int uniform = 4;    // uniform: n x 2n lights x n x 2n views
  int texelGrid = 2;  // uniform: each sample the mean of n x n points of the texel
  std::string weighting = "cos";
  double relativeFloor = 0.0;  // > 0: relative residuals (fit_weights.hpp)
  double fitCutDeg = 90.0;     // samples with light or view beyond this angle get no weight
  double maxViewDeg = 85.0;
  int tile = 8;
  int threads = 0;
  int symbols = 24;
  int meshResolution = 16;
  std::string out = "out";
  std::vector<std::string> only;
  bool quiet = false;
};

CLI::App* addSvbrdfCommand(CLI::App& app, SvbrdfOptions& options, int& exitCode);

// 0 ok, 2 bad input, 1 failure while fitting or writing. Messages on stderr, one line each.
int runSvbrdf(const SvbrdfOptions& options);

}  // namespace bake
