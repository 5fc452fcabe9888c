#include "jobs/job.hpp"

#include <algorithm>
#include <cmath>

#include "io/scene.hpp"

namespace fs = std::filesystem;

namespace bake {

// Every field, in the JSON under its own name: a setting added to a struct and not here fails to
// round-trip in the job test.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TextureJob, width, height, tolerance, arith, spp, subtexel, texel_budget, dilate,
                                   symbols, mesh_resolution, keep_unbounded)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LightFieldJob, surface_res, view_res, tolerance, arith, symbols, max_point_bound,
                                   camera_res, image_res, camera_distance, slabs, format, mesh_resolution, brute_force,
                                   interpolation_estimate, sheet_slab, writes_model)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SvbrdfJob, width, height, dilate, texel_centre, uniform, texel_grid, weighting,
                                   relative_floor, fit_cut_deg, max_view_deg, tile, mesh_resolution, lobe)

namespace {

constexpr const char* kFormat = "shadebake-job";

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

void in_range(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    bad(std::string(name) + ": must be between " + io::Json(lo).dump() + " and " + io::Json(hi).dump() + ", got " +
        io::Json(value).dump());
}

void in_range(const char* name, int value, SettingRange range) { in_range(name, value, range.lo, range.hi); }

void positive(const char* name, const std::array<double, 4>& tolerance) {
  for (const double t : tolerance)
    if (!(t > 0) || !std::isfinite(t)) bad(std::string(name) + ": the tolerance must be > 0 and finite");
}

void one_of(const char* name, const std::string& value, std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  bad(std::string(name) + ": expected one of " + list + ", got \"" + value + "\"");
}

template <class Settings>
io::Json settings_json(const Settings& s) {
  io::Json j;
  to_json(j, s);
  return j;
}

// from_json with the file's name in every message, and no key the struct does not have.
template <class Settings>
Settings settings_from(const io::Json& j, const std::string& where) {
  if (!j.is_object()) bad(where + ": settings: expected an object");
  const io::Json known = settings_json(Settings{});
  for (const auto& [key, value] : j.items())
    if (!known.contains(key)) bad(where + ": settings: unknown key \"" + key + "\"");
  Settings s;
  try {
    from_json(j, s);
  } catch (const io::Json::exception& e) {
    bad(where + ": settings: " + e.what());
  }
  try {
    check_settings(s);
  } catch (const io::InputError& e) {
    bad(where + ": settings." + e.what());
  }
  return s;
}

}  // namespace

const char* product_name(Product product) {
  switch (product) {
    case Product::Texture:
      return "texture";
    case Product::LightField:
      return "lightfield";
    case Product::Svbrdf:
      return "svbrdf";
  }
  return "?";
}

void check_settings(const TextureJob& s) {
  in_range("width", static_cast<double>(s.width), 1, 16384);
  in_range("height", static_cast<double>(s.height), 1, 16384);
  positive("tolerance", s.tolerance);
  one_of("arith", s.arith, {"aa", "ia", "ps"});
  in_range("spp", s.spp, kSppRange);
  in_range("subtexel", s.subtexel, kSubtexelRange);
  in_range("texel_budget", s.texel_budget, kTexelBudgetRange);
  in_range("dilate", s.dilate, kDilateRange);
  in_range("symbols", s.symbols, kSymbolsRange);
  in_range("mesh_resolution", s.mesh_resolution, kMeshResolutionRange);
}

void check_settings(const LightFieldJob& s) {
  in_range("surface_res", s.surface_res, 1, 8192);
  in_range("view_res", s.view_res, 1, 1024);
  positive("tolerance", s.tolerance);
  one_of("arith", s.arith, {"aa", "ia", "ps"});
  in_range("symbols", s.symbols, 5, 32);
  if (!(s.max_point_bound > 0) || !std::isfinite(s.max_point_bound)) bad("max_point_bound: must be > 0");
  for (const int n : s.camera_res) in_range("camera_res", n, 2, 4096);
  for (const int n : s.image_res) in_range("image_res", n, 2, 16384);
  if (!(s.camera_distance >= 0) || !std::isfinite(s.camera_distance)) bad("camera_distance: must be >= 0");
  for (const std::string& slab : s.slabs) one_of("slabs", slab, {"+x", "-x", "+y", "-y", "+z", "-z"});
  for (std::size_t k = 0; k < s.slabs.size(); ++k)
    if (std::find(s.slabs.begin() + static_cast<std::ptrdiff_t>(k) + 1, s.slabs.end(), s.slabs[k]) != s.slabs.end())
      bad("slabs: slab " + s.slabs[k] + " given twice");
  one_of("format", s.format, {"rgba16f", "rgba32f", "bc"});
  if (s.format == "bc" && (s.image_res[0] % 4 != 0 || s.image_res[1] % 4 != 0))
    bad("image_res: must be multiples of 4 with format bc (4x4 blocks)");
  in_range("mesh_resolution", s.mesh_resolution, 1, 256);
  if (!s.sheet_slab.empty()) {
    one_of("sheet_slab", s.sheet_slab, {"+x", "-x", "+y", "-y", "+z", "-z"});
    if (!s.slabs.empty() && std::find(s.slabs.begin(), s.slabs.end(), s.sheet_slab) == s.slabs.end())
      bad("sheet_slab: slab " + s.sheet_slab + " is not among the slabs");
  }
}

void check_settings(const SvbrdfJob& s) {
  in_range("width", s.width, 1, 4096);
  in_range("height", s.height, 1, 4096);
  in_range("dilate", s.dilate, 0, 64);
  in_range("uniform", s.uniform, 1, 32);
  in_range("texel_grid", s.texel_grid, 1, 8);
  one_of("weighting", s.weighting, {"cos", "measure"});
  if (!(s.relative_floor >= 0) || !std::isfinite(s.relative_floor)) bad("relative_floor: must be >= 0");
  in_range("fit_cut_deg", s.fit_cut_deg, 1, 90);
  in_range("max_view_deg", s.max_view_deg, 1, 90);
  in_range("tile", s.tile, 1, 1024);
  in_range("mesh_resolution", s.mesh_resolution, 1, 256);
  one_of("lobe", s.lobe, {"auto", "ward", "renderman"});
}

io::OrderedJson job_json(const Job& job) {
  io::OrderedJson j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["scene"] = job.scene.string();
  j["object"] = job.object;
  j["product"] = product_name(job.product());
  const io::Json settings = std::visit([](const auto& s) { return settings_json(s); }, job.settings);
  j["settings"] = io::OrderedJson::parse(settings.dump());  // its keys sorted: the same text for the same job
  j["decisions"] = job.decisions;
  return j;
}

std::string job_file_name(const Job& job) { return job.object + "." + product_name(job.product()) + ".json"; }

void write_job_file(const fs::path& file, const Job& job) {
  io::OrderedJson j = job_json(job);
  j["out"] = fs::absolute(job.out)
                 .lexically_normal()
                 .lexically_relative(fs::absolute(file.parent_path()).lexically_normal())
                 .string();
  io::write_json_atomically(file, j);
}

Job read_job_file(const fs::path& file) {
  // Read once, in the file's key order (the texture's stats.json shows the decisions as `bake auto`
  // wrote them); validated through a copy in the reader's type.
  const io::OrderedJson ordered = io::read_ordered_json_file(file);
  const io::Json j(ordered);
  const std::string where = file.string();
  const io::JsonNode root(j, where, "");
  root.require_object({"format", "version", "scene", "object", "product", "settings", "decisions", "out"});
  if (root.at("format").string() != kFormat) root.at("format").fail("expected \"" + std::string(kFormat) + "\"");
  if (root.at("version").integer() != 1) root.at("version").fail("expected 1");
  Job job;
  job.scene = root.at("scene").string();
  if (!job.scene.is_absolute()) root.at("scene").fail("expected an absolute path");
  job.object = root.at("object").string();
  if (!io::is_safe_name(job.object)) root.at("object").fail("not a valid object name");
  const fs::path out = root.at("out").string();
  job.out = out.is_absolute() ? out : (file.parent_path() / out).lexically_normal();
  const std::string product = root.at("product").string();
  const io::Json& settings = root.at("settings").raw();
  if (product == product_name(Product::Texture))
    job.settings = settings_from<TextureJob>(settings, where);
  else if (product == product_name(Product::LightField))
    job.settings = settings_from<LightFieldJob>(settings, where);
  else if (product == product_name(Product::Svbrdf))
    job.settings = settings_from<SvbrdfJob>(settings, where);
  else
    root.at("product").fail("expected texture, lightfield or svbrdf");
  const io::Json& decisions = root.at("decisions").raw();
  if (!decisions.is_null() && !decisions.is_object()) root.at("decisions").fail("expected an object or null");
  job.decisions = ordered.at("decisions");
  return job;
}

}  // namespace bake
