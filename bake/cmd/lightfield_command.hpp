#pragma once
// `bake lightfield`: bake objects of a scene (or one object given on the command line) into
// light-field slabs: a hierarchical AA acquisition over UV x view direction, resampled into
// two-plane slabs around the object, with brute-force shading of every slab sample's ray beside it
// for comparison. Writes <out>/<scene>/<object>/lightfield/{lightfield.sblf, stats.json,
// contact_sheet.png}, the model's glTF copy (the viewer's proxy) and the manifest entry.
#include <CLI/App.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cmd/command_args.hpp"
#include "jobs/job.hpp"

namespace bake {

struct LightFieldOptions {
  ObjectOptions objects;         // the scene file or one object, --only, --out
  int surfaceRes = 128;          // acquisition cells along s and t
  int viewRes = 8;               // acquisition cells along each view axis of a face
  std::string tol = "0.015625";  // x or r,g,b,a
  std::string arith = "aa";      // aa or ia
  int symbols = 16;
  double maxPointBound = 0.125;
  std::string cameraRes = "16";  // N or NsxNt
  std::string imageRes = "64";   // N or NuxNv
  double cameraDistance = 0;     // <= 0: the box diagonal
  std::string slabs;             // comma list of +x,-x,+y,-y,+z,-z; empty: all six
  std::string format = "rgba16f";
  int meshResolution = 16;
  bool noBruteForce = false;
  bool noInterpolationEstimate = false;
  std::string sheetSlab;  // the slab of the contact sheet; default: the one facing the scene camera
  int threads = 0;
  bool quiet = false;
};

CLI::App* addLightFieldCommand(CLI::App& app, LightFieldOptions& options, int& exitCode);

// The command line's settings, checked (InputError naming the option).
LightFieldJob lightFieldJob(const LightFieldOptions& options);

// Returns the exit code (0 ok, 2 bad input, 1 failure while baking or writing).
int runLightField(const LightFieldOptions& options);

}  // namespace bake
