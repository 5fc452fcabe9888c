#include "cmd/lightfield_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>

#include "cmd/command_args.hpp"
#include "jobs/plan.hpp"
#include "lightfield/lightfield_bake.hpp"
#include "scene/bake_object.hpp"

namespace lf = lightfield;

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

// N or WxH, each in [lo, hi].
std::array<int, 2> parse_pair(const std::string& option, const std::string& text, int lo, int hi) {
  const auto r = parse_size(option, text, lo, hi);
  return {static_cast<int>(r[0]), static_cast<int>(r[1])};
}

bool is_slab_name(const std::string& name) {
  for (const lightfield::SlabId id : lightfield::all_slab_ids())
    if (lightfield::slab_name(id) == name) return true;
  return false;
}

}  // namespace

CLI::App* add_light_field_command(CLI::App& app, LightFieldOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "lightfield", "Bake objects into light-field slabs (hierarchical AA acquisition over UV x view direction)");
  add_object_options(*cmd, o.objects);
  cmd->add_option("--surface-res", o.surface_res, "Acquisition cells along s and t (default 128)");
  cmd->add_option("--view-res", o.view_res, "Acquisition cells along each view axis of a cube face (default 8)");
  cmd->add_option("--tol", o.tol, "Tolerance on each acquisition cell's bound width, x or r,g,b,a (default 1/64)");
  cmd->add_option("--arith", o.arith,
                  "aa (affine acquisition, default), ia (interval) or ps (no acquisition: every slab sample shaded "
                  "directly)");
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(CLI::Range(5, 32));
  cmd->add_option("--max-point-bound", o.max_point_bound,
                  "Shade a slab sample directly where the acquired bound exceeds this (default 0.125)");
  cmd->add_option("--camera-res", o.camera_res, "Camera-plane samples per slab, N or NsxNt (default 16)");
  cmd->add_option("--image-res", o.image_res, "Image-plane samples per slab, N or NuxNv (default 64)");
  cmd->add_option("--camera-distance", o.camera_distance, "Image plane to camera plane (default: the box diagonal)");
  cmd->add_option("--slabs", o.slabs, "Slabs to build, comma list of +x,-x,+y,-y,+z,-z (default: all six)");
  cmd->add_option("--format", o.format,
                  "Sample format: rgba16f (default), rgba32f, or bc (block-compressed as the GPU decodes it: BC1 or "
                  "BC3 values, BC4 depths; image resolutions multiples of 4)");
  cmd->add_option("--mesh-resolution", o.mesh_resolution,
                  "Quads per chart side when tessellating a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--no-brute-force", o.no_brute_force, "Skip brute-force shading of every sample (and the comparison)");
  cmd->add_flag("--no-interpolation-estimate", o.no_interpolation_estimate,
                "Skip the interpolation estimate G (stored as 0)");
  cmd->add_option("--sheet-slab", o.sheet_slab,
                  "Slab shown in contact_sheet.png (default: the one the scene camera looks through)");
  cmd->add_option("--threads", o.threads, "Worker threads of the acquisition (default: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o.quiet, "Less output");
  cmd->callback([&o, &exit_code] { exit_code = run_light_field(o); });
  return cmd;
}

LightFieldJob light_field_job(const LightFieldOptions& o) {
  LightFieldJob s;
  if (o.surface_res < 1 || o.surface_res > 8192) bad("--surface-res: must be between 1 and 8192");
  if (o.view_res < 1 || o.view_res > 1024) bad("--view-res: must be between 1 and 1024");
  s.surface_res = o.surface_res;
  s.view_res = o.view_res;
  s.tolerance = parse_tolerance("--tol", o.tol);
  if (o.arith != "aa" && o.arith != "ia" && o.arith != "ps")
    bad("--arith: expected aa, ia or ps, got \"" + o.arith + "\"");
  s.arith = o.arith;
  s.symbols = o.symbols;
  if (!(o.max_point_bound > 0)) bad("--max-point-bound: must be > 0");
  s.max_point_bound = o.max_point_bound;
  s.camera_res = parse_pair("--camera-res", o.camera_res, 2, 4096);
  s.image_res = parse_pair("--image-res", o.image_res, 2, 16384);
  if (o.camera_distance < 0 || !std::isfinite(o.camera_distance)) bad("--camera-distance: must be >= 0");
  s.camera_distance = o.camera_distance;
  if (o.format != "bc" && o.format != "rgba16f" && o.format != "rgba32f")
    bad("--format: expected rgba16f, rgba32f or bc, got \"" + o.format + "\"");
  if (o.format == "bc" && (s.image_res[0] % 4 != 0 || s.image_res[1] % 4 != 0))
    bad("--image-res: must be a multiple of 4 with --format bc (4x4 blocks), got " + std::to_string(s.image_res[0]) +
        "x" + std::to_string(s.image_res[1]));
  s.format = o.format;
  if (!o.slabs.empty())
    for (const std::string& name : split_on(o.slabs, ',')) {
      if (!is_slab_name(name)) bad("--slabs: unknown slab \"" + name + "\" (known: +x,-x,+y,-y,+z,-z)");
      if (std::find(s.slabs.begin(), s.slabs.end(), name) != s.slabs.end())
        bad("--slabs: slab " + name + " given twice");
      s.slabs.push_back(name);
    }
  if (!o.sheet_slab.empty()) {
    if (!is_slab_name(o.sheet_slab)) bad("--sheet-slab: unknown slab \"" + o.sheet_slab + "\"");
    if (!s.slabs.empty() && std::find(s.slabs.begin(), s.slabs.end(), o.sheet_slab) == s.slabs.end())
      bad("--sheet-slab: slab " + o.sheet_slab + " is not among --slabs");
  }
  s.sheet_slab = o.sheet_slab;
  s.mesh_resolution = o.mesh_resolution;
  s.interpolation_estimate = !o.no_interpolation_estimate;
  s.brute_force = !o.no_brute_force;
  check_settings(s);
  return s;
}
int run_light_field(const LightFieldOptions& o) {
  LightFieldJob settings;
  if (const int rc = with_exit_code([&] { settings = light_field_job(o); }); rc != 0) return rc;
  // Other objects, and this one's texture, stay in the manifest.
  return run_product_command(o.objects, true, {o.threads, o.quiet},
                             [&](const io::Scene&, const io::Model&) { return settings; });
}

}  // namespace bake
