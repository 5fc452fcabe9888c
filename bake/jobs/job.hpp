#pragma once
// A bake job: one product of one object of a scene file, every setting resolved. It is the unit of
// work of every bake command: `bake texture|lightfield|svbrdf|auto` plan jobs and run them in this
// process; `bake plan` writes them as files instead, `bake run JOB.json` runs one anywhere (a batch
// engine's task), and `bake merge` collects what they made into the manifest (plan.hpp).
//
// Job files (<plan>/jobs/<object>.<product>.json) are JSON:
//   {"format": "shadebake-job", "version": 1,
//    "scene": "/abs/scene.json", "object": "teapot", "product": "texture" | "lightfield" | "svbrdf",
//    "settings": {... the product's fields below, all of them ...},
//    "decisions": {... bake auto's decisions for the object (texture jobs of an auto plan), else null},
//    "out": ".."}      // the output folder, relative to the job file's folder (or absolute)
// The product's folder keeps the job that made it as <object>/<product>/job.json (without "out"),
// which is how `bake merge` knows that a job has run and that its outputs are this plan's.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "io/json_io.hpp"
#include "sample/texture_bake.hpp"

namespace bake {

enum class Product { Texture, LightField, Svbrdf };
// "texture", "lightfield", "svbrdf": the name in job files and of the product's folder.
const char* product_name(Product product);

// The accepted range of an integer setting: check_settings and the command-line options use the
// same ones.
struct SettingRange {
  int lo, hi;
};
inline constexpr SettingRange kSppRange{1, 65536}, kSubtexelRange{0, 8}, kTexelBudgetRange{1, 4096},
    kDilateRange{0, 64}, kSymbolsRange{2, 32}, kMeshResolutionRange{1, 256};

// `bake texture`'s settings of one object: command line over model over scene over defaults.
struct TextureJob {
  std::int64_t width = 256, height = 256;
  std::array<double, 4> tolerance{1.0 / 256, 1.0 / 256, 1.0 / 256, 1.0 / 256};  // on each texel's value
  std::string arith = "aa";                                                     // aa, ia or ps
  int spp = 16;                                                                 // point samples per texel (ps)
  int subtexel = sample::kDefaultSubLevels;                                     // most halvings of a texel
  int texel_budget = sample::kDefaultTexelBudget;  // most area samples one texel's refinement may take
  int dilate = 4;
  int symbols = 16;          // affine symbol budget K
  int mesh_resolution = 16;  // quads per chart side of model.gltf (a parametric surface)
  bool keep_unbounded = false;
};

// `bake lightfield`'s settings.
struct LightFieldJob {
  int surface_res = 128;  // acquisition cells along s and t
  int view_res = 8;       // acquisition cells along each view axis of a cube face
  std::array<double, 4> tolerance{1.0 / 64, 1.0 / 64, 1.0 / 64, 1.0 / 64};
  std::string arith = "aa";  // aa or ia (the acquisition's), or ps: no acquisition, every slab sample shaded
  int symbols = 16;
  double max_point_bound = 0.125;
  std::array<int, 2> camera_res{16, 16};  // camera-plane samples per slab
  std::array<int, 2> image_res{64, 64};   // image-plane samples per slab
  double camera_distance = 0;             // <= 0: the box diagonal
  std::vector<std::string> slabs;         // of +x,-x,+y,-y,+z,-z; empty: all six
  std::string format = "rgba16f";
  int mesh_resolution = 16;
  bool brute_force = true;
  bool interpolation_estimate = true;
  std::string sheet_slab;  // empty: the one facing the scene camera
  // Whether this job writes the object's model.gltf (the viewer's proxy). False when the object's
  // texture job of the same plan writes it, so that two jobs never write the same file.
  bool writes_model = true;
};

// `bake svbrdf`'s settings.
struct SvbrdfJob {
  int width = 64, height = 64;
  int dilate = 4;
  bool texel_centre = false;
  int uniform = 2;     // n x 2n lights x n x 2n views (bake/svbrdf/README.md "Acquisition")
  int texel_grid = 2;  // uniform: each sample the mean of n x n points of the texel
  std::string weighting = "cos";
  double relative_floor = 0.0;  // > 0: relative residuals (fit_weights.hpp)
  double fit_cut_deg = 90.0;    // samples with light or view beyond this angle get no weight
  double max_view_deg = 85.0;
  int tile = 8;
  int mesh_resolution = 16;
  std::string lobe = "auto";  // ward, renderman, or auto: the model that fits a sample of texels better
};

using JobSettings = std::variant<TextureJob, LightFieldJob, SvbrdfJob>;

struct Job {
  std::filesystem::path scene;  // the scene file (absolute); empty for a scene given on the command line
  std::string object;           // the scene's model
  std::filesystem::path out;    // the output folder: the product goes to <out>/<scene name>/<object>/<product>/
  JobSettings settings;
  io::OrderedJson decisions;  // bake auto's decisions for the object (its texture's stats.json "auto"), or null

  Product product() const { return static_cast<Product>(settings.index()); }
};

// Throws io::InputError naming the setting when one is out of its range; the one check of a job's
// settings, whether they come from a command line, a scene file or a job file.
void check_settings(const TextureJob& settings);
void check_settings(const LightFieldJob& settings);
void check_settings(const SvbrdfJob& settings);

// The job as JSON, without "out": what a product folder's job.json holds.
io::OrderedJson job_json(const Job& job);
// <object>.<product>.json
std::string job_file_name(const Job& job);
// A job file: job_json plus "out" written relative to the file's folder when `out` lies below it.
void write_job_file(const std::filesystem::path& file, const Job& job);
// Reads and checks a job file (format, version, product, every setting); InputError naming the
// file and the key otherwise. A relative "out" is resolved against the file's folder.
Job read_job_file(const std::filesystem::path& file);

}  // namespace bake
