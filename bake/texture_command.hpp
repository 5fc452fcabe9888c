#pragma once
// `bake texture`: bake every object of a scene (or one object given on the command line) into
// textures with guaranteed per-texel bounds, and write the outputs of bake/io/README.md.
#include <CLI/App.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "job.hpp"
#include "plan.hpp"
#include "scene_object.hpp"

namespace bake {

struct TextureOptions {
  std::string scene;  // scene file, or empty
  std::string model;  // builtin surface or glTF path (single object)
  std::string shader;
  std::vector<std::string> params;  // name=value, value a number, r,g,b or JSON
  std::string material;             // single object: material name (defaults to the shader's)
  std::optional<std::string> res;   // N or WxH
  std::optional<std::string> tol;   // x or r,g,b,a
  std::optional<std::string> arith;
  std::optional<int> spp;
  std::optional<int> subtexel;
  std::optional<int> texelBudget;
  std::optional<int> dilate;
  int threads = 0;
  int symbols = 16;
  int meshResolution = 16;  // quads per chart side in the glTF copy of a parametric surface
  std::string out = "out";
  std::vector<std::string> only;  // bake only these objects of the scene
  bool quiet = false;
  bool keepUnbounded = false;  // write the outputs even when texels are unbounded or non-finite
};

// Adds the subcommand; the callback stores its exit code in *exitCode.
CLI::App* addTextureCommand(CLI::App& app, TextureOptions& options, int& exitCode);

// The texture settings of one model: `layers` (command line over model over scene) over the
// defaults; symbols, meshResolution and keepUnbounded keep TextureJob's defaults.
TextureJob textureJob(const io::BakeSettings& layers);

// Bakes one texture job into <sceneFolder>/<object>/: texture/ (with job.json) and the glTF copy
// model.gltf/.bin, replaced together. Throws UnboundedTexels (nothing written) unless the job keeps them.
void runTextureJob(const Job& job, const TextureJob& settings, const io::Scene& scene, const SceneObject& object,
                   const std::filesystem::path& sceneFolder, const RunSettings& run);

// Runs it; returns the exit code (0 ok, 2 bad input, 1 failure while baking or writing, 3 texels
// unbounded or non-finite: nothing is written then unless keepUnbounded). Messages go to stderr,
// one line each; the summary to stdout.
int runTexture(const TextureOptions& options);

}  // namespace bake
