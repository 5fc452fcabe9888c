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
  bake::io::installInterruptCleanup();
  CLI::App app(
      "bake: sample procedural shaders over areas with affine arithmetic into textures with guaranteed bounds");
  app.require_subcommand(1);
  // Bad input: one clear line and a non-zero exit.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("bake: error: ") + e.what() + " (see bake --help)\n";
  });
  int exitCode = 0;
  bake::TextureOptions texture;
  bake::addTextureCommand(app, texture, exitCode);
  bake::AutoOptions automatic;
  bake::addAutoCommand(app, automatic, exitCode);
  bake::LightFieldOptions lightfield;
  bake::addLightFieldCommand(app, lightfield, exitCode);
  bake::SvbrdfOptions svbrdf;
  bake::addSvbrdfCommand(app, svbrdf, exitCode);
  bake::AutoOptions plan;
  bake::addPlanCommand(app, plan, exitCode);
  bake::RunOptions run;
  bake::addRunCommand(app, run, exitCode);
  std::string planFolder;
  bake::addMergeCommand(app, planFolder, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return exitCode;
}
