#pragma once
// `bake auto`: bake what each object of a scene needs, and nothing else.
//  - texture: always (through `bake texture`'s code, at the capped resolution);
//  - light field: only when the material is view-dependent (auto_analysis.hpp: a witness, or no
//    proof of independence);
//  - BRDF fit: only when it is light-dependent;
//  - the texture's finest level (its resolution) capped at what the scene's closest camera can
//    resolve (auto_resolution.hpp);
//  - texels outside the UV charts are never sampled (the sampler's chart mask).
// Every decision is printed with its reason and recorded in the object's stats.json ("auto") and
// in <out>/<scene>/auto.json.
#include <CLI/App.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "auto/auto_analysis.hpp"
#include "jobs/plan.hpp"

namespace bake {

struct AutoOptions {
  std::string scene;
  std::string out = "out";
  std::vector<std::string> only;
  std::optional<std::string> tol;
  std::optional<std::string> arith;
  int threads = 0;
  int symbols = 16;
  bool no_cap = false;
  bool no_light_field = false;  // needed light fields are built unless this is set
  bool no_svbrdf = false;       // needed BRDF fits likewise
  // The light field's settings. The image plane follows the closest camera, both planes fit the
  // budget (auto/lightfield_resolution.hpp). Point sampling by default: the affine acquisition costs
  // more than it saves at these sizes (bake/lightfield/README.md, "Measured").
  struct LightFieldSettings {
    std::string arith = "ps";  // ps: every slab sample shaded directly; aa or ia: the acquisition
    int surface_res = 32;      // the acquisition's (aa, ia)
    int view_res = 4;
    std::string camera_res = "16";
    std::string image_res = "auto";  // auto: one sample per pixel of the closest camera, within the budget
    // Values and depths on the GPU, per object. 32 MiB: 8 x 8 x 240 x 240 block-compressed for the
    // demo, as good as 128 MiB's 480 x 480 there and a quarter of the bake time
    // (bake/lightfield/README.md, "Measured").
    double budget_mib = 32;
    std::string format = "bc";  // the container's sample format (bc: block-compressed)
    int mesh_resolution = 16;   // quads per chart side of the tessellated proxy (`bake lightfield`'s default)
  } light_field;
  std::int64_t svbrdf_res = 128;
  bool quiet = false;
  bool keep_unbounded = false;  // as bake texture's --keep-unbounded
  DirectionAnalysisSettings analysis;
};

CLI::App* add_auto_command(CLI::App& app, AutoOptions& options, int& exit_code);
// The options of `bake auto`, which `bake plan` takes too.
void add_auto_options(CLI::App* cmd, AutoOptions& options);

// Reads the scene, analyses each object, prints the decisions and returns the jobs: per object its
// texture (with the decisions), then the light field and BRDF maps it needs. Throws io::InputError.
Plan plan_auto(const AutoOptions& options);

// plan_auto, then run_plan: 0 ok, 2 bad input, 3 unbounded texels, 1 failure while baking or writing.
int run_auto(const AutoOptions& options);

}  // namespace bake
