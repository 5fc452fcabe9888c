#include "jobs/texture_job.hpp"

#include <chrono>
#include <cstdio>

#include "aa/flags.hpp"
#include "io/staged_folder.hpp"
#include "jobs/progress_bar.hpp"
#include "jobs/texture_outputs.hpp"
#include "sample/texture_bake.hpp"
#include "scene/chart_coverage.hpp"
#include "scene/shader_evaluator.hpp"
#include "surface/gltf_io.hpp"

namespace fs = std::filesystem;

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

sample::Arithmetic arithmeticFrom(const std::string& s) {
  if (s == "aa") return sample::Arithmetic::Affine;
  if (s == "ia") return sample::Arithmetic::Interval;
  if (s == "ps") return sample::Arithmetic::Point;
  bad("--arith: expected aa, ia or ps, got \"" + s + "\"");
}

sample::TextureSettings textureSettings(const TextureJob& r) {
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
  std::size_t begin = 0;
  while (begin <= all.size()) {
    const std::size_t end = std::min(all.find('|', begin), all.size());
    const std::string f = all.substr(begin, end - begin);
    if (!f.empty() && f != "none") out.push_back(f);
    begin = end + 1;
  }
  return out;
}

void printSummary(const std::string& name, const TextureRunInfo& info, const TextureJob& r,
                  const sample::TextureSummary& s) {
  std::printf("%s: %s on %s, %s, %lldx%lld, tolerance %.6g, max level %d\n", name.c_str(), info.shader.c_str(),
              info.model.c_str(), sample::arithmeticName(info.arith), static_cast<long long>(r.width),
              static_cast<long long>(r.height), info.tolerance[0], s.maxDepth);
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
  if (info.arith != sample::Arithmetic::Point)
    std::printf(
        "  %lld of %lld texels certified (value within +-tolerance/2 of the box-filtered shader), %lld not; "
        "largest value bound %.6g\n",
        static_cast<long long>(s.certifiedTexels), static_cast<long long>(s.coveredTexels),
        static_cast<long long>(s.uncertifiedTexels), s.largestMeanBound);
  std::printf("  largest bound %.6g, mean bound %.6g%s; %lld texels baked, %lld dilated; flags: %s\n", s.largestBound,
              s.meanBound, info.arith == sample::Arithmetic::Point ? " (sample range: an estimate)" : "",
              static_cast<long long>(s.coveredTexels), static_cast<long long>(s.dilatedTexels),
              info.flags.empty() ? "none" : [&] {
                std::string j;
                for (const auto& f : info.flags) j += (j.empty() ? "" : ",") + f;
                return j;
              }().c_str());
  std::fflush(stdout);
}

constexpr int kSurfaceGroup = 0;  // aa::Group::Surface

// Names what makes a bake's texels unbounded: the parameters given (by the scene or --param) that,
// each reset to the shader's default on its own, make a small bake of the object bounded; empty
// when none does (then the model's geometry or the shader itself is the cause).
std::vector<std::string> unboundedCauses(const io::Scene& scene, const io::Model& model, const TextureJob& r) {
  auto unboundedTexels = [&](const io::Model& m) {
    const SceneObject object = makeSceneObject(scene, m);
    constexpr std::int64_t kSize = 16;
    const sample::ChartMask mask = chartMask(*object.surface, kSize, kSize);
    EvaluatorSettings es;
    es.width = es.height = kSize;
    es.symbols = r.symbols;
    es.spp = r.spp;
    const auto evaluator = makeAreaEvaluator(object, arithmeticFrom(r.arith), es);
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

TextureJob textureJob(const io::BakeSettings& layers) {
  TextureJob r;
  if (layers.resolution) r.width = (*layers.resolution)[0], r.height = (*layers.resolution)[1];
  if (layers.tolerance) r.tolerance = *layers.tolerance;
  if (layers.arith) r.arith = *layers.arith;
  if (layers.spp) r.spp = static_cast<int>(*layers.spp);
  if (layers.subtexel) r.subtexel = static_cast<int>(*layers.subtexel);
  if (layers.texelBudget) r.texelBudget = static_cast<int>(*layers.texelBudget);
  if (layers.dilate) r.dilate = static_cast<int>(*layers.dilate);
  return r;
}

void runTextureJob(const Job& job, const TextureJob& r, const io::Scene& scene, const SceneObject& object,
                   const fs::path& sceneFolder, const RunSettings& run) {
  const auto start = std::chrono::steady_clock::now();
  const sample::Arithmetic arith = arithmeticFrom(r.arith);
  const sample::ChartMask mask = chartMask(*object.surface, r.width, r.height);
  EvaluatorSettings es;
  es.width = r.width;
  es.height = r.height;
  es.symbols = r.symbols;
  es.spp = r.spp;
  const auto evaluator = makeAreaEvaluator(object, arith, es);
  sample::TextureSettings ts = textureSettings(r);
  ts.sampler.threads = run.threads;
  sample::TextureBuffers buffers(1, 1, 4);
  sample::Progress progress;
  sample::TextureSummary summary;
  {
    ProgressBar bar(object.name, progress, !run.quiet);
    summary = sample::bakeTexture(*evaluator, &mask, ts, kSurfaceGroup, buffers, &progress);
  }
  if (summary.nonFiniteTexels > 0 && !r.keepUnbounded) {
    const std::vector<std::string> causes = unboundedCauses(scene, jobModel(scene, job), r);
    std::string why = causes.empty()
                          ? "no single shader parameter explains it (the model's geometry or the shader itself)"
                          : "caused by the parameter";
    if (causes.size() > 1) why += "s";
    for (std::size_t k = 0; k < causes.size(); ++k) why += (k == 0 ? " " : ", ") + causes[k];
    std::string flagText;
    for (const auto& f : flagNames(summary.sampler.flags)) flagText += (flagText.empty() ? "" : ",") + f;
    throw UnboundedTexels(object.name + ": " + std::to_string(summary.nonFiniteTexels) + " of " +
                          std::to_string(summary.coveredTexels) +
                          " texels have unbounded or non-finite bounds (shader " + object.material->shader_name() +
                          "; " + why + "; flags: " + (flagText.empty() ? "none" : flagText) +
                          "); nothing written (--keep-unbounded writes them anyway)");
  }
  TextureRunInfo info;
  info.object = object.name;
  info.material = object.materialName;
  info.shader = object.material->shader_name();
  info.model = object.model;
  info.arith = arith;
  info.spp = r.spp;
  info.tolerance = r.tolerance;
  info.subLevels = arith == sample::Arithmetic::Point ? 0 : r.subtexel;
  info.texelBudget = arith == sample::Arithmetic::Point ? 0 : r.texelBudget;
  info.dilate = r.dilate;
  info.flags = flagNames(summary.sampler.flags);
  info.inputs = shaders::inputs_to_string(object.material->inputs());
  info.modelNotes = object.modelNotes;
  info.decisions = job.decisions;
  const auto written = std::chrono::steady_clock::now();
  // The object's folder is replaced whole: texture/ and the glTF copy new, the rest kept.
  io::StagedFolder stage(sceneFolder / object.name, {"texture", "model.gltf", "model.bin"});
  const fs::path objectFolder = stage.path();
  fs::create_directories(objectFolder / "texture");
  writeTextureOutputs(objectFolder / "texture", info, summary, buffers);
  io::writeJsonAtomically(objectFolder / "texture" / "job.json", jobJson(job));
  surface::GltfWriteOptions go;
  go.base_color_uri = "texture/preview.png";
  go.unlit = true;
  go.blend = hasTransparency(buffers);
  go.double_sided = true;
  go.name = object.materialName;
  surface::write_gltf(object.surface->tessellate(r.meshResolution), (objectFolder / "model.gltf").string(), go);
  stage.commit();
  printSummary(object.name, info, r, summary);
  for (const std::string& note : info.modelNotes) std::printf("  note: %s\n", note.c_str());
  const auto end = std::chrono::steady_clock::now();
  std::printf("  %.2f s in all (%.2f s writing the outputs)\n", std::chrono::duration<double>(end - start).count(),
              std::chrono::duration<double>(end - written).count());
  std::fflush(stdout);
}

}  // namespace bake
