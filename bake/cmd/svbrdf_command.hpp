#pragma once
// `bake svbrdf`: fit every object of a scene (or one object given on the command line) as a
// space-variant BRDF (bake/svbrdf): per texel a Lambertian term and one lobe (RenderMan's
// specular() or an anisotropic Ward lobe, one model per material) fitted to the shader's response
// to one distant light, sampled at stratified light and view directions. Writes per object
//   <out>/<scene>/<object>/svbrdf/{diffuse,specular,lobe,normal,ambient,fit_error}.exr, stats.json,
//   fit_error.png, gltf_*.png and model.gltf/.bin (the glTF copy with KHR_materials_anisotropy,
//   KHR_materials_specular and TANGENT),
// and the object's "svbrdf" entry in <out>/<scene>/manifest.json (display "svbrdf"; an existing
// entry keeps its texture and glTF).
#include <CLI/App.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cmd/command_args.hpp"
#include "jobs/job.hpp"

namespace bake {

struct SvbrdfOptions {
  ObjectOptions objects;           // the scene file or one object, --only, --out
  std::optional<std::string> res;  // N or WxH; default 64 (the scene's texture resolution is not used)
  std::optional<int> dilate;       // default: the scene's, else 4
  SvbrdfJob fit;                   // every other setting (width, height and dilate come from the two above)
  int threads = 0;
  bool quiet = false;
};

CLI::App* add_svbrdf_command(CLI::App& app, SvbrdfOptions& options, int& exit_code);

// 0 ok, 2 bad input, 1 failure while fitting or writing. Messages on stderr, one line each.
int run_svbrdf(const SvbrdfOptions& options);

}  // namespace bake
