#include "texture_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "aa/flags.hpp"
#include "chart_coverage.hpp"
#include "command_args.hpp"
#include "io/manifest.hpp"
#include "io/scene.hpp"
#include "io/staged_folder.hpp"
#include "progress_bar.hpp"
#include "sample/texture_bake.hpp"
#include "scene_object.hpp"
#include "shader_evaluator.hpp"
#include "shaders/registry.hpp"
#include "surface/gltf_io.hpp"
#include "texture_outputs.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

// Resolved settings of one object: command line over model over scene over defaults.
struct Resolved {
  std::int64_t width = 256, height = 256;
  std::array<double, 4> tolerance{1.0 / 256, 1.0 / 256, 1.0 / 256, 1.0 / 256};
  sample::Arithmetic arith = sample::Arithmetic::Affine;
  // The tolerance bounds each texel's value (its box-filtered mean): texels are refined below
  // themselves, up to subtexel halvings and texelBudget area samples each.
  int spp = 16, subtexel = sample::kDefaultSubLevels, texelBudget = sample::kDefaultTexelBudget, dilate = 4;
};

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

sample::Arithmetic arithmeticFrom(const std::string& s) {
  if (s == "aa") return sample::Arithmetic::Affine;
  if (s == "ia") return sample::Arithmetic::Interval;
  if (s == "ps") return sample::Arithmetic::Point;
  bad("--arith: expected aa, ia or ps, got \"" + s + "\"");
}

io::BakeSettings commandLineLayer(const TextureOptions& o) {
  io::BakeSettings b;
  if (o.res) b.resolution = parseSize("--res", *o.res, 1, 16384);
  if (o.tol) {
    const std::vector<std::string> parts = splitOn(*o.tol, ',');
    if (parts.size() != 1 && parts.size() != 4) bad("--tol: expected a number or r,g,b,a");
    std::array<double, 4> t{};
    for (int c = 0; c < 4; ++c) {
      t[static_cast<std::size_t>(c)] = parseNumber("--tol", parts[parts.size() == 1 ? 0 : static_cast<std::size_t>(c)]);
      if (!(t[static_cast<std::size_t>(c)] > 0)) bad("--tol: the tolerance must be > 0, got \"" + *o.tol + "\"");
    }
    b.tolerance = t;
  }
  if (o.arith) {
    arithmeticFrom(*o.arith);
    b.arith = *o.arith;
  }
  if (o.spp) {
    if (*o.spp < 1 || *o.spp > 65536) bad("--spp: must be between 1 and 65536");
    b.spp = *o.spp;
  }
  if (o.subtexel) {
    if (*o.subtexel < 0 || *o.subtexel > 8) bad("--subtexel: must be between 0 and 8");
    b.subtexel = *o.subtexel;
  }
  if (o.texelBudget) {
    if (*o.texelBudget < 1 || *o.texelBudget > 4096) bad("--texel-budget: must be between 1 and 4096");
    b.texelBudget = *o.texelBudget;
  }
  if (o.dilate) {
    if (*o.dilate < 0 || *o.dilate > 64) bad("--dilate: must be between 0 and 64");
    b.dilate = *o.dilate;
  }
  return b;
}

Resolved resolve(const io::BakeSettings& b) {
  Resolved r;
  if (b.resolution) r.width = (*b.resolution)[0], r.height = (*b.resolution)[1];
  if (b.tolerance) r.tolerance = *b.tolerance;
  if (b.arith) r.arith = arithmeticFrom(*b.arith);
  if (b.spp) r.spp = static_cast<int>(*b.spp);
  if (b.subtexel) r.subtexel = static_cast<int>(*b.subtexel);
  if (b.texelBudget) r.texelBudget = static_cast<int>(*b.texelBudget);
  if (b.dilate) r.dilate = static_cast<int>(*b.dilate);
  return r;
}

sample::TextureSettings textureSettings(const Resolved& r) {
  sample::TextureSettings ts;
  ts.width = r.width;
  ts.height = r.height;
  ts.subLevels = r.subtexel;
  ts.dilate = r.dilate;
  ts.sampler.tolerance = r.tolerance;
  ts.sampler.acceptance = sample::Acceptance::MeanBound;
  ts.sampler.cellBudget = r.texelBudget;
  return ts;
}

std::vector<std::string> flagNames(std::uint32_t bits) {
  std::vector<std::string> out;
  if (bits == 0) return out;
  const std::string all = aa::to_string(aa::Flags::from_bits(static_cast<std::uint8_t>(bits)));
  for (const std::string& f : splitOn(all, '|'))
    if (!f.empty() && f != "none") out.push_back(f);
  return out;
}

void printSummary(const std::string& name, const TextureRunInfo& info, const Resolved& r,
                  const sample::TextureSummary& s) {
  std::printf("%s: %s on %s, %s, %lldx%lld, tolerance %.6g, max level %d\n", name.c_str(), info.shader.c_str(),
              info.model.c_str(), sample::arithmeticName(r.arith), static_cast<long long>(r.width),
              static_cast<long long>(r.height), r.tolerance[0], s.maxDepth);
  std::printf("  %-5s %14s %10s %10s %10s\n", "level", "area samples", "accepted", "unresolved", "skipped");
  for (std::size_t k = 0; k < s.sampler.levels.size(); ++k) {
    const auto& l = s.sampler.levels[k];
    if (l.evaluated == 0 && l.skipped == 0) continue;
    std::printf("  %-5zu %14llu %10llu %10llu %10llu\n", k, static_cast<unsigned long long>(l.evaluated - l.deferred),
                static_cast<unsigned long long>(l.accepted), static_cast<unsigned long long>(l.unresolved),
                static_cast<unsigned long long>(l.skipped));
  }
  std::printf("  %llu area samples, %llu shader evaluations, %.3f s on %d threads\n",
              static_cast<unsigned long long>(s.sampler.areaSamples),
              static_cast<unsigned long long>(s.sampler.shaderEvaluations), s.sampler.seconds, s.sampler.threads);
  if (r.arith != sample::Arithmetic::Point)
    std::printf(
        "  %lld of %lld texels certified (value within +-tolerance/2 of the box-filtered shader), %lld not; "
        "largest value bound %.6g\n",
        static_cast<long long>(s.certifiedTexels), static_cast<long long>(s.coveredTexels),
        static_cast<long long>(s.uncertifiedTexels), s.largestMeanBound);
  std::printf("  largest bound %.6g, mean bound %.6g%s; %lld texels baked, %lld dilated; flags: %s\n", s.largestBound,
              s.meanBound, r.arith == sample::Arithmetic::Point ? " (sample range: an estimate)" : "",
              static_cast<long long>(s.coveredTexels), static_cast<long long>(s.dilatedTexels),
              info.flags.empty() ? "none" : [&] {
                std::string j;
                for (const auto& f : info.flags) j += (j.empty() ? "" : ",") + f;
                return j;
              }().c_str());
  std::fflush(stdout);
}

constexpr int kSurfaceGroup = 0;  // aa::Group::Surface

struct Job {
  const io::Model* model;
  SceneObject object;
  Resolved settings;
};

// Names what makes a bake's texels unbounded: the parameters given (by the scene or --param) that,
// each reset to the shader's default on its own, make a small bake of the object bounded; empty
// when none does (then the model's geometry or the shader itself is the cause).
std::vector<std::string> unboundedCauses(const io::Scene& scene, const io::Model& model, const Resolved& r,
                                         int symbols) {
  auto unboundedTexels = [&](const io::Model& m) {
    const SceneObject object = makeSceneObject(scene, m);
    constexpr std::int64_t kSize = 16;
    const sample::ChartMask mask = chartMask(*object.surface, kSize, kSize);
    EvaluatorSettings es;
    es.width = es.height = kSize;
    es.symbols = symbols;
    es.spp = r.spp;
    const auto evaluator = makeAreaEvaluator(object, r.arith, es);
    sample::TextureSettings ts = textureSettings(r);
    ts.width = ts.height = kSize;
    ts.subLevels = 0;  // finiteness is decided per texel: no refinement below it
    ts.sampler.cellBudget = 1;
    sample::TextureBuffers buffers(1, 1, 4);
    return sample::bakeTexture(*evaluator, &mask, ts, kSurfaceGroup, buffers, nullptr).nonFiniteTexels;
  };
  std::vector<std::string> causes;
  if (!model.material.params.is_object() || unboundedTexels(model) == 0) return causes;
  for (const auto& [name, value] : model.material.params.items()) {
    io::Model without = model;
    without.material.params.erase(name);
    if (unboundedTexels(without) == 0) causes.push_back(name + "=" + value.dump());
  }
  return causes;
}

}  // namespace

CLI::App* addTextureCommand(CLI::App& app, TextureOptions& o, int& exitCode) {
  CLI::App* cmd = app.add_subcommand("texture", "Bake objects into textures with guaranteed per-texel bounds");
  addObjectOptions(*cmd, {o.scene, o.model, o.shader, o.params, o.material, o.only, o.out});
  cmd->add_option("--res", o.res, "Texture resolution N or WxH (default 256, or the scene's)");
  cmd->add_option("--tol", o.tol,
                  "Tolerance on each texel's value: width of its guaranteed bound on the box-filtered mean, x or "
                  "r,g,b,a (default 1/256)");
  cmd->add_option("--arith", o.arith, "aa (affine), ia (interval) or ps (stratified point sampling)");
  cmd->add_option("--spp", o.spp, "Point samples per texel for --arith ps (default 16)");
  cmd->add_option("--subtexel", o.subtexel, "Most halvings of a texel where its value needs them (default 8)");
  cmd->add_option("--texel-budget", o.texelBudget, "Most area samples one texel's refinement may take (default 512)");
  cmd->add_option("--dilate", o.dilate, "Texels to dilate beyond the UV charts (default 4)");
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--symbols", o.symbols, "Affine symbol budget K (default 16)")->check(CLI::Range(2, 32));
  cmd->add_option("--mesh-resolution", o.meshResolution,
                  "Quads per chart side in the glTF copy of a parametric surface (default 16)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", o.quiet, "No progress bar");
  cmd->add_flag("--keep-unbounded", o.keepUnbounded,
                "Write the outputs even when texels have unbounded or non-finite bounds (counted in stats.json)");
  cmd->callback([&o, &exitCode] { exitCode = runTexture(o); });
  return cmd;
}

int runTexture(const TextureOptions& o) {
  std::vector<Job> jobs;
  io::Scene scene;
  fs::path sceneFolder;
  try {
    // 1. Everything is read and checked before any output is touched.
    scene = commandScene(o.scene, {o.model, o.shader, o.material, o.params});
    const io::BakeSettings cli = commandLineLayer(o);
    for (const io::Model* model : selectModels(scene, o.only)) {
      const io::Model& m = *model;
      Job job{&m, makeSceneObject(scene, m), resolve(cli.over(m.bake.over(scene.bake)))};
      jobs.push_back(std::move(job));
    }
    sceneFolder = createSceneFolder(o.out, scene.name);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "bake: error: %s\n", e.what());
    return 2;
  }

  // 2. Bake and write each object.
  try {
    const fs::path manifestPath = sceneFolder / "manifest.json";
    // A whole-scene bake starts a fresh manifest; --only keeps the objects not baked this time.
    io::Manifest manifest = manifestToExtend(manifestPath, scene, !o.only.empty());
    for (const Job& job : jobs) {
      const Resolved& r = job.settings;
      const auto start = std::chrono::steady_clock::now();
      const sample::ChartMask mask = chartMask(*job.object.surface, r.width, r.height);
      EvaluatorSettings es;
      es.width = r.width;
      es.height = r.height;
      es.symbols = o.symbols;
      es.spp = r.spp;
      const auto evaluator = makeAreaEvaluator(job.object, r.arith, es);
      sample::TextureSettings ts = textureSettings(r);
      ts.sampler.threads = o.threads;
      sample::TextureBuffers buffers(1, 1, 4);
      sample::Progress progress;
      sample::TextureSummary summary;
      {
        ProgressBar bar(job.object.name, progress, !o.quiet);
        summary = sample::bakeTexture(*evaluator, &mask, ts, kSurfaceGroup, buffers, &progress);
      }
      if (summary.nonFiniteTexels > 0 && !o.keepUnbounded) {
        const std::vector<std::string> causes = unboundedCauses(scene, *job.model, r, o.symbols);
        std::string why = causes.empty()
                              ? "no single shader parameter explains it (the model's geometry or the shader itself)"
                              : "caused by the parameter";
        if (causes.size() > 1) why += "s";
        for (std::size_t k = 0; k < causes.size(); ++k) why += (k == 0 ? " " : ", ") + causes[k];
        const std::vector<std::string> flags = flagNames(summary.sampler.flags);
        std::string flagText;
        for (const auto& f : flags) flagText += (flagText.empty() ? "" : ",") + f;
        std::fprintf(
            stderr,
            "bake: error: %s: %llu of %llu texels have unbounded or non-finite bounds (shader %s; %s; flags: %s); "
            "nothing written (--keep-unbounded writes them anyway)\n",
            job.object.name.c_str(), static_cast<unsigned long long>(summary.nonFiniteTexels),
            static_cast<unsigned long long>(summary.coveredTexels), job.object.material->shader_name().c_str(),
            why.c_str(), flagText.empty() ? "none" : flagText.c_str());
        return 3;
      }
      TextureRunInfo info;
      info.object = job.object.name;
      info.material = job.object.materialName;
      info.shader = job.object.material->shader_name();
      info.model = job.object.model;
      info.arith = r.arith;
      info.spp = r.spp;
      info.tolerance = r.tolerance;
      info.subLevels = r.arith == sample::Arithmetic::Point ? 0 : r.subtexel;
      info.texelBudget = r.arith == sample::Arithmetic::Point ? 0 : r.texelBudget;
      info.dilate = r.dilate;
      info.flags = flagNames(summary.sampler.flags);
      info.inputs = shaders::inputs_to_string(job.object.material->inputs());
      info.modelNotes = job.object.modelNotes;
      const auto written = std::chrono::steady_clock::now();
      // The object's folder is replaced whole: texture/ and the glTF copy new, the rest kept.
      io::StagedFolder stage(sceneFolder / job.object.name, {"texture", "model.gltf", "model.bin"});
      const fs::path objectFolder = stage.path();
      fs::create_directories(objectFolder / "texture");
      writeTextureOutputs(objectFolder / "texture", info, summary, buffers);
      surface::GltfWriteOptions go;
      go.base_color_uri = "texture/preview.png";
      go.unlit = true;
      go.blend = hasTransparency(buffers);
      go.double_sided = true;
      go.name = job.object.materialName;
      surface::write_gltf(job.object.surface->tessellate(o.meshResolution), (objectFolder / "model.gltf").string(), go);
      stage.commit();
      io::ManifestObject entry;
      entry.name = job.object.name;
      entry.material = job.object.materialName;
      entry.shader = info.shader;
      entry.gltf = job.object.name + "/model.gltf";
      entry.texture = {job.object.name + "/texture/value.exr", job.object.name + "/texture/error.exr",
                       job.object.name + "/texture/stats.json"};
      io::objectEntry(manifest, entry.name) = entry;  // the texture replaces the object's entry
      printSummary(job.object.name, info, r, summary);
      for (const std::string& note : info.modelNotes) std::printf("  note: %s\n", note.c_str());
      const auto end = std::chrono::steady_clock::now();
      std::printf("  %.2f s in all (%.2f s writing the outputs)\n", std::chrono::duration<double>(end - start).count(),
                  std::chrono::duration<double>(end - written).count());
    }
    io::writeManifest(manifestPath, manifest);
    std::printf("wrote %s\n", manifestPath.string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bake: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace bake
