#include "jobs/job.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "io/scene.hpp"

namespace fs = std::filesystem;

namespace bake {

// Every field, in the JSON under its own name: a setting added to a struct and not here fails to
// round-trip in the job test.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TextureJob, width, height, tolerance, arith, spp, subtexel, texelBudget, dilate,
                                   symbols, meshResolution, keepUnbounded)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LightFieldJob, surfaceRes, viewRes, tolerance, arith, symbols, maxPointBound,
                                   cameraRes, imageRes, cameraDistance, slabs, format, meshResolution, bruteForce,
                                   interpolationEstimate, sheetSlab, writesModel)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SvbrdfJob, width, height, dilate, acquisition, tolerance, cells, subLevels,
                                   texelLevels, texelCentre, uniform, texelGrid, weighting, relativeFloor, fitCutDeg,
                                   maxViewDeg, tile, symbols, meshResolution)

namespace {

constexpr const char* kFormat = "shadebake-job";

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

void inRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    bad(std::string(name) + ": must be between " + io::Json(lo).dump() + " and " + io::Json(hi).dump() + ", got " +
        io::Json(value).dump());
}

void positive(const char* name, const std::array<double, 4>& tolerance) {
  for (const double t : tolerance)
    if (!(t > 0) || !std::isfinite(t)) bad(std::string(name) + ": the tolerance must be > 0 and finite");
}

void oneOf(const char* name, const std::string& value, std::initializer_list<const char*> allowed) {
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  bad(std::string(name) + ": expected one of " + list + ", got \"" + value + "\"");
}

template <class Settings>
io::Json settingsJson(const Settings& s) {
  io::Json j;
  to_json(j, s);
  return j;
}

// from_json with the file's name in every message, and no key the struct does not have.
template <class Settings>
Settings settingsFrom(const io::Json& j, const std::string& where) {
  if (!j.is_object()) bad(where + ": settings: expected an object");
  const io::Json known = settingsJson(Settings{});
  for (const auto& [key, value] : j.items())
    if (!known.contains(key)) bad(where + ": settings: unknown key \"" + key + "\"");
  Settings s;
  try {
    from_json(j, s);
  } catch (const io::Json::exception& e) {
    bad(where + ": settings: " + e.what());
  }
  try {
    checkSettings(s);
  } catch (const io::InputError& e) {
    bad(where + ": settings." + e.what());
  }
  return s;
}

}  // namespace

const char* productName(Product product) {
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

void checkSettings(const TextureJob& s) {
  inRange("width", static_cast<double>(s.width), 1, 16384);
  inRange("height", static_cast<double>(s.height), 1, 16384);
  positive("tolerance", s.tolerance);
  oneOf("arith", s.arith, {"aa", "ia", "ps"});
  inRange("spp", s.spp, 1, 65536);
  inRange("subtexel", s.subtexel, 0, 8);
  inRange("texelBudget", s.texelBudget, 1, 4096);
  inRange("dilate", s.dilate, 0, 64);
  inRange("symbols", s.symbols, 2, 32);
  inRange("meshResolution", s.meshResolution, 1, 256);
}

void checkSettings(const LightFieldJob& s) {
  inRange("surfaceRes", s.surfaceRes, 1, 8192);
  inRange("viewRes", s.viewRes, 1, 1024);
  positive("tolerance", s.tolerance);
  oneOf("arith", s.arith, {"aa", "ia"});
  inRange("symbols", s.symbols, 5, 32);
  if (!(s.maxPointBound > 0) || !std::isfinite(s.maxPointBound)) bad("maxPointBound: must be > 0");
  for (const int n : s.cameraRes) inRange("cameraRes", n, 2, 4096);
  for (const int n : s.imageRes) inRange("imageRes", n, 2, 16384);
  if (!(s.cameraDistance >= 0) || !std::isfinite(s.cameraDistance)) bad("cameraDistance: must be >= 0");
  for (const std::string& slab : s.slabs) oneOf("slabs", slab, {"+x", "-x", "+y", "-y", "+z", "-z"});
  for (std::size_t k = 0; k < s.slabs.size(); ++k)
    if (std::find(s.slabs.begin() + static_cast<std::ptrdiff_t>(k) + 1, s.slabs.end(), s.slabs[k]) != s.slabs.end())
      bad("slabs: slab " + s.slabs[k] + " given twice");
  oneOf("format", s.format, {"rgba16f", "rgba32f"});
  inRange("meshResolution", s.meshResolution, 1, 256);
  if (!s.sheetSlab.empty()) {
    oneOf("sheetSlab", s.sheetSlab, {"+x", "-x", "+y", "-y", "+z", "-z"});
    if (!s.slabs.empty() && std::find(s.slabs.begin(), s.slabs.end(), s.sheetSlab) == s.slabs.end())
      bad("sheetSlab: slab " + s.sheetSlab + " is not among the slabs");
  }
}

void checkSettings(const SvbrdfJob& s) {
  inRange("width", s.width, 1, 4096);
  inRange("height", s.height, 1, 4096);
  inRange("dilate", s.dilate, 0, 64);
  oneOf("acquisition", s.acquisition, {"uniform", "adaptive"});
  if (!(s.tolerance > 0) || !std::isfinite(s.tolerance)) bad("tolerance: must be > 0");
  inRange("cells", s.cells, 1, 16);
  inRange("subLevels", s.subLevels, 0, 6);
  inRange("texelLevels", s.texelLevels, 0, 6);
  inRange("uniform", s.uniform, 1, 32);
  inRange("texelGrid", s.texelGrid, 1, 8);
  oneOf("weighting", s.weighting, {"cos", "measure"});
  if (!(s.relativeFloor >= 0) || !std::isfinite(s.relativeFloor)) bad("relativeFloor: must be >= 0");
  inRange("fitCutDeg", s.fitCutDeg, 1, 90);
  inRange("maxViewDeg", s.maxViewDeg, 1, 90);
  inRange("tile", s.tile, 1, 1024);
  inRange("symbols", s.symbols, 8, 32);
  inRange("meshResolution", s.meshResolution, 1, 256);
}

io::OrderedJson jobJson(const Job& job) {
  io::OrderedJson j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["scene"] = job.scene.string();
  j["object"] = job.object;
  j["product"] = productName(job.product());
  const io::Json settings = std::visit([](const auto& s) { return settingsJson(s); }, job.settings);
  j["settings"] = io::OrderedJson::parse(settings.dump());  // its keys sorted: the same text for the same job
  j["decisions"] = job.decisions;
  return j;
}

std::string jobFileName(const Job& job) { return job.object + "." + productName(job.product()) + ".json"; }

void writeJobFile(const fs::path& file, const Job& job) {
  io::OrderedJson j = jobJson(job);
  j["out"] = fs::absolute(job.out)
                 .lexically_normal()
                 .lexically_relative(fs::absolute(file.parent_path()).lexically_normal())
                 .string();
  io::writeJsonAtomically(file, j);
}

Job readJobFile(const fs::path& file) {
  const io::Json j = io::readJsonFile(file);
  const std::string where = file.string();
  const io::JsonNode root(j, where, "");
  root.requireObject({"format", "version", "scene", "object", "product", "settings", "decisions", "out"});
  if (root.at("format").string() != kFormat) root.at("format").fail("expected \"" + std::string(kFormat) + "\"");
  if (root.at("version").integer() != 1) root.at("version").fail("expected 1");
  Job job;
  job.scene = root.at("scene").string();
  if (!job.scene.is_absolute()) root.at("scene").fail("expected an absolute path");
  job.object = root.at("object").string();
  if (!io::isSafeName(job.object)) root.at("object").fail("not a valid object name");
  const fs::path out = root.at("out").string();
  job.out = out.is_absolute() ? out : (file.parent_path() / out).lexically_normal();
  const std::string product = root.at("product").string();
  const io::Json& settings = root.at("settings").raw();
  if (product == productName(Product::Texture))
    job.settings = settingsFrom<TextureJob>(settings, where);
  else if (product == productName(Product::LightField))
    job.settings = settingsFrom<LightFieldJob>(settings, where);
  else if (product == productName(Product::Svbrdf))
    job.settings = settingsFrom<SvbrdfJob>(settings, where);
  else
    root.at("product").fail("expected texture, lightfield or svbrdf");
  const io::Json& decisions = root.at("decisions").raw();
  if (!decisions.is_null() && !decisions.is_object()) root.at("decisions").fail("expected an object or null");
  // Again in the file's key order: the texture's stats.json shows them as `bake auto` wrote them.
  std::ifstream in(file);
  job.decisions = io::OrderedJson::parse(in)["decisions"];
  return job;
}

}  // namespace bake
