// The bake command: `bake texture`, `bake lightfield`, `bake svbrdf` and `bake auto` (one *_command.cpp
// each), and `bake plan`, `bake run` and `bake merge` (fanout_commands.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cmd/auto_command.hpp"
#include "cmd/fanout_commands.hpp"
#include "io/temporaries.hpp"
#include "cmd/lightfield_command.hpp"
#include "cmd/svbrdf_command.hpp"
#include "cmd/texture_command.hpp"

int main(int argc, char** argv) {
  // SIGINT/SIGTERM remove the outputs in progress.
  io::install_interrupt_cleanup();
  CLI::App app(
      "bake: sample procedural shaders over areas with affine arithmetic into textures with guaranteed bounds");
  app.require_subcommand(1);
  // Bad input: one clear line and a non-zero exit.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("bake: error: ") + e.what() + " (see bake --help)\n";
  });
  int exit_code = 0;
  bake::TextureOptions texture;
  bake::add_texture_command(app, texture, exit_code);
  bake::AutoOptions automatic;
  bake::add_auto_command(app, automatic, exit_code);
  bake::LightFieldOptions lightfield;
  bake::add_light_field_command(app, lightfield, exit_code);
  bake::SvbrdfOptions svbrdf;
  bake::add_svbrdf_command(app, svbrdf, exit_code);
  bake::AutoOptions plan;
  bake::add_plan_command(app, plan, exit_code);
  bake::RunOptions run;
  bake::add_run_command(app, run, exit_code);
  std::string plan_folder;
  bake::add_merge_command(app, plan_folder, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exit_code;
}
