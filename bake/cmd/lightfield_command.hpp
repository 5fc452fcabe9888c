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
  int surface_res = 128;         // acquisition cells along s and t
  int view_res = 8;              // acquisition cells along each view axis of a face
  std::string tol = "0.015625";  // x or r,g,b,a
  std::string arith = "aa";      // aa or ia
  int symbols = 16;
  double max_point_bound = 0.125;
  std::string camera_res = "16";  // N or NsxNt
  std::string image_res = "64";   // N or NuxNv
  double camera_distance = 0;     // <= 0: the box diagonal
  std::string slabs;              // comma list of +x,-x,+y,-y,+z,-z; empty: all six
  std::string format = "rgba16f";
  int mesh_resolution = 16;
  bool no_brute_force = false;
  bool no_interpolation_estimate = false;
  std::string sheet_slab;  // the slab of the contact sheet; default: the one facing the scene camera
  int threads = 0;
  bool quiet = false;
};

CLI::App* add_light_field_command(CLI::App& app, LightFieldOptions& options, int& exit_code);

// The command line's settings, checked (InputError naming the option).
LightFieldJob light_field_job(const LightFieldOptions& options);

// Returns the exit code (0 ok, 2 bad input, 1 failure while baking or writing).
int run_light_field(const LightFieldOptions& options);

}  // namespace bake
