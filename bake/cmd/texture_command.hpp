#pragma once
// `bake texture`: bake every object of a scene (or one object given on the command line) into
// textures with guaranteed per-texel bounds, and write the outputs of bake/io/README.md.
#include <CLI/App.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cmd/command_args.hpp"

namespace bake {

struct TextureOptions {
  ObjectOptions objects;           // the scene file or one object, --only, --out
  std::optional<std::string> res;  // N or WxH
  std::optional<std::string> tol;  // x or r,g,b,a
  std::optional<std::string> arith;
  std::optional<int> spp;
  std::optional<int> subtexel;
  std::optional<int> texelBudget;
  std::optional<int> dilate;
  int threads = 0;
  int symbols = 16;
  int meshResolution = 16;  // quads per chart side in the glTF copy of a parametric surface
  bool quiet = false;
  bool keepUnbounded = false;  // write the outputs even when texels are unbounded or non-finite
};

// Adds the subcommand; the callback stores its exit code in *exitCode.
CLI::App* addTextureCommand(CLI::App& app, TextureOptions& options, int& exitCode);

// Runs it; returns the exit code (0 ok, 2 bad input, 1 failure while baking or writing, 3 texels
// unbounded or non-finite: nothing is written then unless keepUnbounded). Messages go to stderr,
// one line each; the summary to stdout.
int runTexture(const TextureOptions& options);

}  // namespace bake
