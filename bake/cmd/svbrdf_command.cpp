#include "cmd/svbrdf_command.hpp"

#include <CLI/CLI.hpp>

#include "cmd/command_args.hpp"
#include "jobs/plan.hpp"
#include "scene/bake_object.hpp"

namespace bake {

CLI::App* add_svbrdf_command(CLI::App& app, SvbrdfOptions& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "svbrdf", "Fit objects as space-variant BRDFs (Lambert + a RenderMan or anisotropic Ward lobe per texel)");
  add_object_options(*cmd, o.objects);
  cmd->add_option("--res", o.res, "Map resolution N or WxH (default 64; the scene's texture resolution is not used)");
  cmd->add_option("--dilate", o.dilate, "Texels to dilate beyond the UV charts (default: the scene's, else 4)")
      ->check(CLI::Range(0, 64));
  cmd->add_flag("--texel-centre", o.fit.texel_centre, "Sample each texel at its centre only (no sub-texel averaging)");
  cmd->add_option("--texel-grid", o.fit.texel_grid,
                  "Each sample the mean over N x N jittered points of the texel, its box-filtered "
                  "response, the same points for every direction (default 2; with --texel-centre: the centre only)")
      ->check(CLI::Range(1, 8));
  cmd->add_option("--uniform", o.fit.uniform, "N x 2N light and N x 2N view directions per texel (default 2)")
      ->check(CLI::Range(1, 32));
  cmd->add_option("--weighting", o.fit.weighting,
                  "Fit weights: cos (view cosine, as pictures weigh texels; default) or measure")
      ->check(CLI::IsMember({"cos", "measure"}));
  cmd->add_option("--relative", o.fit.relative_floor,
                  "Fit relative errors: weights / (radiance + X)^2 (0 = absolute errors)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fit-cut-deg", o.fit.fit_cut_deg,
                  "Fit only samples with light and view within this angle of the normal (default 90: all)")
      ->check(CLI::Range(1.0, 90.0));
  cmd->add_option("--max-view-deg", o.fit.max_view_deg, "Largest view angle from the normal acquired (default 85)")
      ->check(CLI::Range(1.0, 90.0));
  cmd->add_option("--lobe", o.fit.lobe,
                  "Lobe model: renderman (RenderMan's specular() itself), ward (anisotropic Ward), or auto "
                  "(default: whichever fits a sample of the texels better; bake/svbrdf/README.md)")
      ->check(CLI::IsMember({"auto", "ward", "renderman"}));
  cmd->add_option("--tile", o.fit.tile, "Tile side for the parallel fit with warm starts (default 8)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--mesh-resolution", o.fit.mesh_resolution,
                  "Quads per chart side in the glTF copy of a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->callback([&o, &exit_code] { exit_code = run_svbrdf(o); });
  return cmd;
}
int run_svbrdf(const SvbrdfOptions& o) {
  SvbrdfJob fit = o.fit;
  const int rc = with_exit_code([&] {
    if (!o.res) return;
    const auto r = parse_size("--res", *o.res, 1, 4096);
    fit.width = static_cast<int>(r[0]);
    fit.height = static_cast<int>(r[1]);
  });
  if (rc != 0) return rc;
  // Other objects, and this one's other products, stay in the manifest.
  return run_product_command(o.objects, true, {o.threads, o.quiet},
                             [&](const io::Scene& scene, const io::Model& model) {
                               SvbrdfJob settings = fit;
                               const io::BakeSettings b = model.bake.over(scene.bake);
                               settings.dilate = o.dilate ? *o.dilate : (b.dilate ? static_cast<int>(*b.dilate) : 4);
                               return settings;
                             });
}

}  // namespace bake
