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
  std::optional<int> texel_budget;
  std::optional<int> dilate;
  int threads = 0;
  int symbols = 16;
  int mesh_resolution = 16;  // quads per chart side in the glTF copy of a parametric surface
  bool quiet = false;
  bool keep_unbounded = false;  // write the outputs even when texels are unbounded or non-finite
};

// Adds the subcommand; the callback stores its exit code in *exit_code.
CLI::App* add_texture_command(CLI::App& app, TextureOptions& options, int& exit_code);

// Runs it; returns the exit code (0 ok, 2 bad input, 1 failure while baking or writing, 3 texels
// unbounded or non-finite: nothing is written then unless keep_unbounded). Messages go to stderr,
// one line each; the summary to stdout.
int run_texture(const TextureOptions& options);

}  // namespace bake
