#include "cmd/texture_command.hpp"

#include <CLI/CLI.hpp>

#include "cmd/command_args.hpp"
#include "jobs/plan.hpp"
#include "jobs/texture_job.hpp"
#include "scene/bake_object.hpp"

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

io::BakeSettings command_line_layer(const TextureOptions& o) {
  io::BakeSettings b;
  if (o.res) b.resolution = parse_size("--res", *o.res, 1, 16384);
  if (o.tol) b.tolerance = parse_tolerance("--tol", *o.tol);
  if (o.arith) {
    if (*o.arith != "aa" && *o.arith != "ia" && *o.arith != "ps")
      bad("--arith: expected aa, ia or ps, got \"" + *o.arith + "\"");
    b.arith = *o.arith;
  }
  // Their ranges are checked by the options themselves (CLI::Range).
  b.spp = o.spp;
  b.subtexel = o.subtexel;
  b.texel_budget = o.texel_budget;
  b.dilate = o.dilate;
  return b;
}

}  // namespace

CLI::App* add_texture_command(CLI::App& app, TextureOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("texture", "Bake objects into textures with guaranteed per-texel bounds");
  add_object_options(*cmd, o.objects);
  cmd->add_option("--res", o.res, "Texture resolution N or WxH (default 256, or the scene's)");
  cmd->add_option("--tol", o.tol,
                  "Tolerance on each texel's value: width of its guaranteed bound on the box-filtered mean, x or "
                  "r,g,b,a (default 1/256)");
  cmd->add_option("--arith", o.arith, "aa (affine), ia (interval) or ps (stratified point sampling)");
  cmd->add_option("--spp", o.spp, "Point samples per texel for --arith ps (default 16)")->check(range_of(kSppRange));
  cmd->add_option("--subtexel", o.subtexel, "Most halvings of a texel where its value needs them (default 8)")
      ->check(range_of(kSubtexelRange));
  cmd->add_option("--texel-budget", o.texel_budget, "Most area samples one texel's refinement may take (default 512)")
      ->check(range_of(kTexelBudgetRange));
  cmd->add_option("--dilate", o.dilate, "Texels to dilate beyond the UV charts (default 4)")
      ->check(range_of(kDilateRange));
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(range_of(kSymbolsRange));
  cmd->add_option("--mesh-resolution", o.mesh_resolution,
                  "Quads per chart side in the glTF copy of a parametric surface (default 16)")
      ->check(range_of(kMeshResolutionRange));
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->add_flag("--keep-unbounded", o.keep_unbounded,
                "Write the outputs even when texels have unbounded or non-finite bounds (counted in stats.json)");
  cmd->callback([&o, &exit_code] { exit_code = run_texture(o); });
  return cmd;
}

int run_texture(const TextureOptions& o) {
  io::BakeSettings cli;
  if (const int rc = with_exit_code([&] { cli = command_line_layer(o); }); rc != 0) return rc;
  // A whole-scene bake starts a fresh manifest; --only keeps the other objects.
  return run_product_command(o.objects, !o.objects.only.empty(), {o.threads, o.quiet},
                             [&](const io::Scene& scene, const io::Model& model) {
                               TextureJob settings = texture_job(cli.over(model.bake.over(scene.bake)));
                               settings.symbols = o.symbols;
                               settings.mesh_resolution = o.mesh_resolution;
                               settings.keep_unbounded = o.keep_unbounded;
                               return settings;
                             });
}

}  // namespace bake
