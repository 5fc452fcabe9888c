#pragma once
// Command-line pieces that `bake texture`, `bake lightfield` and `bake svbrdf` share: number and
// list parsing with one-line errors, shader parameters given as name=value, and the one-object
// scene that --model/--shader/--param stand for. Every error is an io::InputError (exit 2).
#include <CLI/App.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/json_io.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"

namespace bake {

[[noreturn]] void badArgument(const std::string& what);

// Splits on sep, keeping empty pieces (a trailing separator gives a last empty piece).
std::vector<std::string> splitOn(const std::string& s, char sep);

// The whole text as a finite number, else "<option>: "<text>" is not a number".
double parseNumber(const std::string& option, const std::string& text);

// A size "N" (N x N) or "WxH", each a whole number in [lo, hi]; otherwise an InputError naming
// the option. The one parser of --res, --camera-res and --image-res.
std::array<std::int64_t, 2> parseSize(const std::string& option, const std::string& text, std::int64_t lo,
                                      std::int64_t hi);

// A tolerance "x" (all four channels) or "r,g,b,a", each > 0; the one parser of every --tol.
std::array<double, 4> parseTolerance(const std::string& option, const std::string& text);

// A --param value: any JSON value, else a number or a comma list of numbers (r,g,b).
io::Json parseParamValue(const std::string& name, const std::string& text);

// What the command line says about a single object instead of a scene file.
struct SingleObjectArgs {
  std::string model;  // a builtin surface name, or a .gltf/.glb file
  std::string shader;
  std::string material;             // empty: the shader's name
  std::vector<std::string> params;  // name=value
};

// The options every product command shares, declared once: the scene file (positional) or one
// object (--model, --shader with the registered shaders' names, --param, --material), --only
// and --out.
struct ObjectOptionTargets {
  std::string& scene;
  std::string& model;
  std::string& shader;
  std::vector<std::string>& params;
  std::string& material;
  std::vector<std::string>& only;
  std::string& out;
};
void addObjectOptions(CLI::App& cmd, const ObjectOptionTargets& to);

// A scene with that one object under the default camera and lights, named "<model>-<shader>".
io::Scene singleObjectScene(const SingleObjectArgs& args);

// What a product command bakes: the scene file when one is given, else the single object of
// --model/--shader/--param (an InputError when both are given).
io::Scene commandScene(const std::string& sceneFile, const SingleObjectArgs& args);

// The scene's models that --only names (all of them when it names none), in the scene's order; a
// name the scene lacks is an error.
std::vector<const io::Model*> selectModels(const io::Scene& scene, const std::vector<std::string>& only);

// <out>/<scene name>, created (and cleared of temporaries that killed bakes left behind); an error
// names --out when it cannot be.
std::filesystem::path createSceneFolder(const std::string& out,
                                        const std::string& sceneName);  // and removes stale temporaries in it

// The manifest a command adds its objects to: the one already in the folder (so that other objects
// and other products stay), or an empty one when there is none or it cannot be read; then the
// scene's name, camera and lights.
io::Manifest manifestToExtend(const std::filesystem::path& manifestPath, const io::Scene& scene,
                              bool keepExisting = true);

}  // namespace bake
