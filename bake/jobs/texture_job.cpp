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

sample::Arithmetic arithmetic_from(const std::string& s) {
  if (s == "aa") return sample::Arithmetic::Affine;
  if (s == "ia") return sample::Arithmetic::Interval;
  if (s == "ps") return sample::Arithmetic::Point;
  bad("--arith: expected aa, ia or ps, got \"" + s + "\"");
}

sample::TextureSettings texture_settings(const TextureJob& r) {
  sample::TextureSettings ts;
  ts.width = r.width;
  ts.height = r.height;
  ts.sub_levels = r.subtexel;
  ts.dilate = r.dilate;
  ts.sampler.tolerance = r.tolerance;
  ts.sampler.acceptance = sample::Acceptance::MeanBound;
  ts.sampler.cell_budget = r.texel_budget;
  return ts;
}

std::vector<std::string> flag_names(std::uint32_t bits) {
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

void print_summary(const std::string& name, const TextureRunInfo& info, const TextureJob& r,
                   const sample::TextureSummary& s) {
  std::printf("%s: %s on %s, %s, %lldx%lld, tolerance %.6g, max level %d\n", name.c_str(), info.shader.c_str(),
              info.model.c_str(), sample::arithmetic_name(info.arith), static_cast<long long>(r.width),
              static_cast<long long>(r.height), info.tolerance[0], s.max_depth);
  std::printf("  %-5s %14s %10s %10s %10s\n", "level", "area samples", "accepted", "unresolved", "skipped");
  for (std::size_t k = 0; k < s.sampler.levels.size(); ++k) {
    const auto& l = s.sampler.levels[k];
    if (l.evaluated == 0 && l.skipped == 0) continue;
    std::printf("  %-5zu %14llu %10llu %10llu %10llu\n", k, static_cast<unsigned long long>(l.evaluated - l.deferred),
                static_cast<unsigned long long>(l.accepted), static_cast<unsigned long long>(l.unresolved),
                static_cast<unsigned long long>(l.skipped));
  }
  std::printf("  %llu area samples, %llu shader evaluations, %.3f s on %d threads\n",
              static_cast<unsigned long long>(s.sampler.area_samples),
              static_cast<unsigned long long>(s.sampler.shader_evaluations), s.sampler.seconds, s.sampler.threads);
  if (info.arith != sample::Arithmetic::Point)
    std::printf(
        "  %lld of %lld texels certified (value within +-tolerance/2 of the box-filtered shader), %lld not; "
        "largest value bound %.6g\n",
        static_cast<long long>(s.certified_texels), static_cast<long long>(s.covered_texels),
        static_cast<long long>(s.uncertified_texels), s.largest_mean_bound);
  std::printf("  largest bound %.6g, mean bound %.6g%s; %lld texels baked, %lld dilated; flags: %s\n", s.largest_bound,
              s.mean_bound, info.arith == sample::Arithmetic::Point ? " (sample range: an estimate)" : "",
              static_cast<long long>(s.covered_texels), static_cast<long long>(s.dilated_texels),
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
std::vector<std::string> unbounded_causes(const io::Scene& scene, const io::Model& model, const TextureJob& r) {
  auto unbounded_texels = [&](const io::Model& m) {
    const BakeObject object = make_bake_object(scene, m);
    constexpr std::int64_t kSize = 16;
    const sample::ChartMask mask = chart_mask(*object.surface, kSize, kSize);
    EvaluatorSettings es;
    es.width = es.height = kSize;
    es.symbols = r.symbols;
    es.spp = r.spp;
    const auto evaluator = make_area_evaluator(object, arithmetic_from(r.arith), es);
    sample::TextureSettings ts = texture_settings(r);
    ts.width = ts.height = kSize;
    ts.sub_levels = 0;  // finiteness is decided per texel: no refinement below it
    ts.sampler.cell_budget = 1;
    sample::TextureBuffers buffers(1, 1, 4);
    return sample::bake_texture(*evaluator, &mask, ts, kSurfaceGroup, buffers, nullptr).non_finite_texels;
  };
  std::vector<std::string> causes;
  if (!model.material.params.is_object() || unbounded_texels(model) == 0) return causes;
  for (const auto& [name, value] : model.material.params.items()) {
    io::Model without = model;
    without.material.params.erase(name);
    if (unbounded_texels(without) == 0) causes.push_back(name + "=" + value.dump());
  }
  return causes;
}

}  // namespace

TextureJob texture_job(const io::BakeSettings& layers) {
  TextureJob r;
  if (layers.resolution) r.width = (*layers.resolution)[0], r.height = (*layers.resolution)[1];
  if (layers.tolerance) r.tolerance = *layers.tolerance;
  if (layers.arith) r.arith = *layers.arith;
  if (layers.spp) r.spp = static_cast<int>(*layers.spp);
  if (layers.subtexel) r.subtexel = static_cast<int>(*layers.subtexel);
  if (layers.texel_budget) r.texel_budget = static_cast<int>(*layers.texel_budget);
  if (layers.dilate) r.dilate = static_cast<int>(*layers.dilate);
  return r;
}

void run_texture_job(const Job& job, const TextureJob& r, const io::Scene& scene, const BakeObject& object,
                     const fs::path& scene_folder, const RunSettings& run) {
  const auto start = std::chrono::steady_clock::now();
  const sample::Arithmetic arith = arithmetic_from(r.arith);
  const sample::ChartMask mask = chart_mask(*object.surface, r.width, r.height);
  EvaluatorSettings es;
  es.width = r.width;
  es.height = r.height;
  es.symbols = r.symbols;
  es.spp = r.spp;
  const auto evaluator = make_area_evaluator(object, arith, es);
  sample::TextureSettings ts = texture_settings(r);
  ts.sampler.threads = run.threads;
  sample::TextureBuffers buffers(1, 1, 4);
  sample::Progress progress;
  sample::TextureSummary summary;
  {
    ProgressBar bar(object.name, progress, !run.quiet);
    summary = sample::bake_texture(*evaluator, &mask, ts, kSurfaceGroup, buffers, &progress);
  }
  if (summary.non_finite_texels > 0 && !r.keep_unbounded) {
    const std::vector<std::string> causes = unbounded_causes(scene, job_model(scene, job), r);
    std::string why = causes.empty()
                          ? "no single shader parameter explains it (the model's geometry or the shader itself)"
                          : "caused by the parameter";
    if (causes.size() > 1) why += "s";
    for (std::size_t k = 0; k < causes.size(); ++k) why += (k == 0 ? " " : ", ") + causes[k];
    std::string flag_text;
    for (const auto& f : flag_names(summary.sampler.flags)) flag_text += (flag_text.empty() ? "" : ",") + f;
    throw UnboundedTexels(object.name + ": " + std::to_string(summary.non_finite_texels) + " of " +
                          std::to_string(summary.covered_texels) +
                          " texels have unbounded or non-finite bounds (shader " + object.material->shader_name() +
                          "; " + why + "; flags: " + (flag_text.empty() ? "none" : flag_text) +
                          "); nothing written (--keep-unbounded writes them anyway)");
  }
  TextureRunInfo info;
  info.object = object.name;
  info.material = object.material_name;
  info.shader = object.material->shader_name();
  info.model = object.model;
  info.arith = arith;
  info.spp = r.spp;
  info.tolerance = r.tolerance;
  info.sub_levels = arith == sample::Arithmetic::Point ? 0 : r.subtexel;
  info.texel_budget = arith == sample::Arithmetic::Point ? 0 : r.texel_budget;
  info.dilate = r.dilate;
  info.flags = flag_names(summary.sampler.flags);
  info.inputs = shaders::inputs_to_string(object.material->inputs());
  info.model_notes = object.model_notes;
  info.decisions = job.decisions;
  const auto written = std::chrono::steady_clock::now();
  // The object's folder is replaced whole: texture/ and the glTF copy new, the rest kept.
  io::StagedFolder stage(scene_folder / object.name, {"texture", "model.gltf", "model.bin"});
  const fs::path object_folder = stage.path();
  fs::create_directories(object_folder / "texture");
  write_texture_outputs(object_folder / "texture", info, summary, buffers);
  io::write_json_atomically(object_folder / "texture" / "job.json", job_json(job));
  surface::GltfWriteOptions go;
  go.base_color_uri = "texture/preview.png";
  go.unlit = true;
  go.blend = has_transparency(buffers);
  go.double_sided = true;
  go.name = object.material_name;
  surface::write_gltf(object.surface->tessellate(r.mesh_resolution), (object_folder / "model.gltf").string(), go);
  stage.commit();
  print_summary(object.name, info, r, summary);
  for (const std::string& note : info.model_notes) std::printf("  note: %s\n", note.c_str());
  const auto end = std::chrono::steady_clock::now();
  std::printf("  %.2f s in all (%.2f s writing the outputs)\n", std::chrono::duration<double>(end - start).count(),
              std::chrono::duration<double>(end - written).count());
  std::fflush(stdout);
}

}  // namespace bake
