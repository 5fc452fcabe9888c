#include "cmd/lightfield_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>

#include "cmd/command_args.hpp"
#include "jobs/plan.hpp"
#include "lightfield/lightfield_bake.hpp"
#include "scene/scene_object.hpp"

namespace lf = lightfield;

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

// N or WxH, each in [lo, hi].
std::array<int, 2> parsePair(const std::string& option, const std::string& text, int lo, int hi) {
  const auto r = parseSize(option, text, lo, hi);
  return {static_cast<int>(r[0]), static_cast<int>(r[1])};
}

bool isSlabName(const std::string& name) {
  for (const lightfield::SlabId id : lightfield::all_slab_ids())
    if (lightfield::slab_name(id) == name) return true;
  return false;
}

}  // namespace

CLI::App* addLightFieldCommand(CLI::App& app, LightFieldOptions& o, int& exitCode) {
  CLI::App* cmd = app.add_subcommand(
      "lightfield", "Bake objects into light-field slabs (hierarchical AA acquisition over UV x view direction)");
  addObjectOptions(*cmd, o.objects);
  cmd->add_option("--surface-res", o.surfaceRes, "Acquisition cells along s and t (default 128)");
  cmd->add_option("--view-res", o.viewRes, "Acquisition cells along each view axis of a cube face (default 8)");
  cmd->add_option("--tol", o.tol, "Tolerance on each acquisition cell's bound width, x or r,g,b,a (default 1/64)");
  cmd->add_option("--arith", o.arith, "aa (affine, default) or ia (interval)");
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(CLI::Range(5, 32));
  cmd->add_option("--max-point-bound", o.maxPointBound,
                  "Shade a slab sample directly where the acquired bound exceeds this (default 0.125)");
  cmd->add_option("--camera-res", o.cameraRes, "Camera-plane samples per slab, N or NsxNt (default 16)");
  cmd->add_option("--image-res", o.imageRes, "Image-plane samples per slab, N or NuxNv (default 64)");
  cmd->add_option("--camera-distance", o.cameraDistance, "Image plane to camera plane (default: the box diagonal)");
  cmd->add_option("--slabs", o.slabs, "Slabs to build, comma list of +x,-x,+y,-y,+z,-z (default: all six)");
  cmd->add_option("--format", o.format, "Sample format: rgba16f (default) or rgba32f");
  cmd->add_option("--mesh-resolution", o.meshResolution,
                  "Quads per chart side when tessellating a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--no-brute-force", o.noBruteForce, "Skip brute-force shading of every sample (and the comparison)");
  cmd->add_flag("--no-interpolation-estimate", o.noInterpolationEstimate,
                "Skip the interpolation estimate G (stored as 0)");
  cmd->add_option("--sheet-slab", o.sheetSlab,
                  "Slab shown in contact_sheet.png (default: the one the scene camera looks through)");
  cmd->add_option("--threads", o.threads, "Worker threads of the acquisition (default: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o.quiet, "Less output");
  cmd->callback([&o, &exitCode] { exitCode = runLightField(o); });
  return cmd;
}

LightFieldJob lightFieldJob(const LightFieldOptions& o) {
  LightFieldJob s;
  if (o.surfaceRes < 1 || o.surfaceRes > 8192) bad("--surface-res: must be between 1 and 8192");
  if (o.viewRes < 1 || o.viewRes > 1024) bad("--view-res: must be between 1 and 1024");
  s.surfaceRes = o.surfaceRes;
  s.viewRes = o.viewRes;
  s.tolerance = parseTolerance("--tol", o.tol);
  if (o.arith != "aa" && o.arith != "ia") bad("--arith: expected aa or ia, got \"" + o.arith + "\"");
  s.arith = o.arith;
  s.symbols = o.symbols;
  if (!(o.maxPointBound > 0)) bad("--max-point-bound: must be > 0");
  s.maxPointBound = o.maxPointBound;
  s.cameraRes = parsePair("--camera-res", o.cameraRes, 2, 4096);
  s.imageRes = parsePair("--image-res", o.imageRes, 2, 16384);
  if (o.cameraDistance < 0 || !std::isfinite(o.cameraDistance)) bad("--camera-distance: must be >= 0");
  s.cameraDistance = o.cameraDistance;
  if (!lf::parse_value_format(o.format)) bad("--format: expected rgba16f or rgba32f, got \"" + o.format + "\"");
  s.format = o.format;
  if (!o.slabs.empty())
    for (const std::string& name : splitOn(o.slabs, ',')) {
      if (!isSlabName(name)) bad("--slabs: unknown slab \"" + name + "\" (known: +x,-x,+y,-y,+z,-z)");
      if (std::find(s.slabs.begin(), s.slabs.end(), name) != s.slabs.end())
        bad("--slabs: slab " + name + " given twice");
      s.slabs.push_back(name);
    }
  if (!o.sheetSlab.empty()) {
    if (!isSlabName(o.sheetSlab)) bad("--sheet-slab: unknown slab \"" + o.sheetSlab + "\"");
    if (!s.slabs.empty() && std::find(s.slabs.begin(), s.slabs.end(), o.sheetSlab) == s.slabs.end())
      bad("--sheet-slab: slab " + o.sheetSlab + " is not among --slabs");
  }
  s.sheetSlab = o.sheetSlab;
  s.meshResolution = o.meshResolution;
  s.interpolationEstimate = !o.noInterpolationEstimate;
  s.bruteForce = !o.noBruteForce;
  checkSettings(s);
  return s;
}
int runLightField(const LightFieldOptions& o) {
  LightFieldJob settings;
  if (const int rc = withExitCode([&] { settings = lightFieldJob(o); }); rc != 0) return rc;
  // Other objects, and this one's texture, stay in the manifest.
  return runProductCommand(o.objects, true, {o.threads, o.quiet},
                           [&](const io::Scene&, const io::Model&) { return settings; });
}

}  // namespace bake
