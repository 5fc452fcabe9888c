#pragma once
// Command-line pieces that `bake texture`, `bake lightfield` and `bake svbrdf` share: number and
// list parsing with one-line errors, shader parameters given as name=value, and the one-object
// scene that --model/--shader/--param stand for. Every error is an io::InputError (exit 2).
#include <CLI/App.hpp>
#include <CLI/Validators.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <functional>

#include "io/json_io.hpp"
#include "jobs/plan.hpp"
#include "io/scene.hpp"

namespace bake {

[[noreturn]] void bad_argument(const std::string& what);

// Splits on sep, keeping empty pieces (a trailing separator gives a last empty piece).
std::vector<std::string> split_on(const std::string& s, char sep);

// The whole text as a finite number, else "<option>: "<text>" is not a number".
double parse_number(const std::string& option, const std::string& text);

// The check of an option whose job setting has a range (jobs/job.hpp).
inline CLI::Range range_of(SettingRange r) { return CLI::Range(r.lo, r.hi); }

// A size "N" (N x N) or "WxH", each a whole number in [lo, hi]; otherwise an InputError naming
// the option. The one parser of --res, --camera-res and --image-res.
std::array<std::int64_t, 2> parse_size(const std::string& option, const std::string& text, std::int64_t lo,
                                       std::int64_t hi);

// A tolerance "x" (all four channels) or "r,g,b,a", each > 0; the one parser of every --tol.
std::array<double, 4> parse_tolerance(const std::string& option, const std::string& text);

// A --param value: any JSON value, else a number or a comma list of numbers (r,g,b).
io::Json parse_param_value(const std::string& name, const std::string& text);

// The options every product command shares, declared once: the scene file (positional) or one
// object (--model, --shader with the registered shaders' names, --param, --material), --only
// and --out.
struct ObjectOptions {
  std::string scene;  // scene file, or empty
  std::string model;  // one object: a builtin surface name, or a .gltf/.glb file
  std::string shader;
  std::vector<std::string> params;  // name=value, value a number, r,g,b or JSON
  std::string material;             // empty: the shader's name
  std::vector<std::string> only;    // bake only these objects of the scene
  std::string out = "out";
};
void add_object_options(CLI::App& cmd, ObjectOptions& options);

// A scene with that one object under the default camera and lights, named "<model>-<shader>".
io::Scene single_object_scene(const ObjectOptions& options);

// What a product command bakes: the scene file when one is given, else the single object of
// --model/--shader/--param (an InputError when both are given).
io::Scene command_scene(const ObjectOptions& options);

// The scene's models that --only names (all of them when it names none), in the scene's order; a
// name the scene lacks is an error.
std::vector<const io::Model*> select_models(const io::Scene& scene, const std::vector<std::string>& only);

// What `bake texture`, `bake lightfield` and `bake svbrdf` do: read the scene (command_scene) and
// check every model that --only names (make_bake_object) before anything is written, plan one job
// per model with the settings `settings_of(scene, model)` gives (checked), and run the plan here.
// `keep_other_objects`: the manifest keeps what the plan does not make. Returns the exit code.
int run_product_command(const ObjectOptions& options, bool keep_other_objects, const RunSettings& run,
                        const std::function<JobSettings(const io::Scene&, const io::Model&)>& settings_of);

}  // namespace bake
