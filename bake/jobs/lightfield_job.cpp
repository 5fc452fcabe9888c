#include "jobs/lightfield_job.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <glm/geometric.hpp>

#include "io/staged_folder.hpp"
#include "jobs/lightfield_outputs.hpp"
#include "lightfield/lightfield_bake.hpp"
#include "lightfield/slab_geometry.hpp"
#include "lightfield/triangle_mesh.hpp"
#include "shaders/registry.hpp"
#include "surface/gltf_io.hpp"

namespace fs = std::filesystem;
namespace lf = lightfield;

namespace bake {

namespace {

[[noreturn]] void bad(const std::string& what) { throw io::InputError(what); }

std::optional<lf::SlabId> parse_slab(const std::string& name) {
  for (const lf::SlabId id : lf::all_slab_ids())
    if (lf::slab_name(id) == name) return id;
  return std::nullopt;
}

// The acquisition and resampling options of a job (check_settings has checked it).
lf::LightFieldBakeOptions bake_options(const LightFieldJob& s, int threads) {
  lf::LightFieldBakeOptions b;
  lf::AcquisitionSettings& a = b.acquisition;
  a.surface_resolution = s.surface_res;
  a.view_resolution = s.view_res;
  a.tolerance = s.tolerance;
  a.arithmetic = s.arith == "ia" ? sample::Arithmetic::Interval : sample::Arithmetic::Affine;
  a.symbols = s.symbols;
  a.max_point_bound = s.max_point_bound;
  a.threads = threads;
  b.resample.grid = lf::SlabGrid{s.camera_res[0], s.camera_res[1], s.image_res[0], s.image_res[1]};
  b.resample.camera_distance = s.camera_distance;
  // Block compression starts from exact floats: its change to each value is then all that R gains.
  b.compress = s.format == "bc";
  b.resample.value_format = b.compress ? lf::ValueFormat::Rgba32f : *lf::parse_value_format(s.format);
  for (const std::string& name : s.slabs) b.resample.slabs.push_back(*parse_slab(name));
  b.resample.estimate_interpolation = s.interpolation_estimate;
  b.acquire = s.arith != "ps";
  b.brute_force = s.brute_force && b.acquire;  // without an acquisition the slabs are the brute force
  return b;
}

// The image plane's sample spacing (the largest over the slabs of the padded box) in texture space,
// through the mesh's mean speed sqrt(world area / texture area); 1/64 without texture area.
double sample_footprint(const surface::TriangleMesh& mesh, const lf::ResampleOptions& o) {
  double world_area = 0, uv_area = 0;
  for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const auto& p0 = mesh.positions[mesh.indices[k]];
    const auto& p1 = mesh.positions[mesh.indices[k + 1]];
    const auto& p2 = mesh.positions[mesh.indices[k + 2]];
    const shading::Vec3<double> n = shading::cross(p1 - p0, p2 - p0);
    world_area += 0.5 * std::sqrt(shading::dot(n, n));
    if (mesh.texcoords.empty()) continue;
    const auto& t0 = mesh.texcoords[mesh.indices[k]];
    const auto& t1 = mesh.texcoords[mesh.indices[k + 1]];
    const auto& t2 = mesh.texcoords[mesh.indices[k + 2]];
    uv_area += 0.5 * std::abs((t1[0] - t0[0]) * (t2[1] - t0[1]) - (t2[0] - t0[0]) * (t1[1] - t0[1]));
  }
  if (!(uv_area > 0) || !(world_area > 0)) return 1.0 / 64;
  double spacing = 0;
  for (const lf::Slab& slab : lf::default_slabs(lf::bounds(mesh), o.camera_distance))
    spacing = std::max(
        {spacing, glm::length(slab.image.edge_a) / (o.grid.nu - 1), glm::length(slab.image.edge_b) / (o.grid.nv - 1)});
  return std::min(1.0, spacing / std::sqrt(world_area / uv_area));
}

// The slab whose rays the scene camera sends, if the field has it; else the first.
int sheet_slab(const lf::LightField& field, const io::Camera& camera, const std::string& requested) {
  if (!requested.empty()) {
    const int k = field.find_slab(*parse_slab(requested));
    if (k < 0) bad("--sheet-slab: the light field has no slab " + requested + " (see --slabs)");
    return k;
  }
  const glm::dvec3 d(camera.target[0] - camera.eye[0], camera.target[1] - camera.eye[1],
                     camera.target[2] - camera.eye[2]);
  const int k = glm::length(d) > 0 ? field.find_slab(lf::slab_for_direction(d)) : -1;
  return k >= 0 ? k : 0;
}

void print_compression(const lf::LightFieldBake& b) {
  if (const auto& c = b.stats.compression)
    std::printf(
        "  block compression: %s, %.1f MiB -> %.1f MiB on the GPU (%.1f:1), value change max %.4g, mean "
        "%.4g (added to R), %.3f s\n",
        lf::to_string(c->format).c_str(), double(c->bytes_before) / double(1 << 20),
        double(c->bytes_after) / double(1 << 20), double(c->bytes_before) / double(c->bytes_after), c->max_value_change,
        c->mean_value_change, c->seconds);
}

void print_summary(const LightFieldRunInfo& info, const lf::LightFieldBakeOptions& o, const lf::LightFieldBake& b) {
  const lf::LightFieldBakeStats& st = b.stats;
  const lf::SlabGrid& g = b.field.grid;
  std::printf("%s: light field of %s on %s (mesh %d: %zu triangles), %zu slabs, camera %dx%d, image %dx%d, %s\n",
              info.object.c_str(), info.shader.c_str(), info.model.c_str(), info.mesh_resolution, info.triangles,
              b.field.slabs.size(), g.ns, g.nt, g.nu, g.nv, lf::to_string(b.field.value_format).c_str());
  if (!o.acquire) {
    std::printf(
        "  no acquisition (--arith ps): every slab sample shaded directly (footprint %.4g), %.3f s (%llu rays, %llu "
        "hits)\n",
        info.footprint, st.resample.seconds, static_cast<unsigned long long>(st.resample.rays),
        static_cast<unsigned long long>(st.resample.hits));
    print_compression(b);
    std::fflush(stdout);
    return;
  }
  const lf::AcquisitionSettings& a = o.acquisition;
  std::printf(
      "  acquisition: surface %dx%d, view %dx%d per face, %s, tolerance %.6g, points with bounds above %.4g shaded "
      "directly\n",
      a.surface_resolution, a.surface_resolution, a.view_resolution, a.view_resolution,
      a.arithmetic == sample::Arithmetic::Interval ? "ia" : "aa", a.tolerance[0], a.max_point_bound);
  std::printf("  %-4s %-5s %10s %12s %12s %9s %12s %9s %8s\n", "face", "side", "cells", "area samples", "evaluations",
              "leaves", "view-refined", "declined", "seconds");
  if (b.acquisition)
    for (const lf::FaceAcquisitionStats& f : b.acquisition->stats())
      std::printf("  %-4s %-5s %10llu %12llu %12llu %9llu %12llu %9llu %8.2f\n", lf::slab_name(f.face).c_str(),
                  f.front ? "front" : "back", static_cast<unsigned long long>(f.visible_cells),
                  static_cast<unsigned long long>(f.area_samples),
                  static_cast<unsigned long long>(f.sampler.shader_evaluations),
                  static_cast<unsigned long long>(f.leaves), static_cast<unsigned long long>(f.view_refined_leaves),
                  static_cast<unsigned long long>(f.declined), f.sampler.seconds);
  std::printf(
      "  hierarchical: %.3f s in all: visibility %.3f s (%llu rays), acquisition %.3f s (%llu area samples, %llu "
      "shader "
      "evaluations over regions), resampling %.3f s (%llu rays, %llu hits, %llu shaded directly)\n",
      st.hierarchical_seconds(), st.visibility.seconds, static_cast<unsigned long long>(st.visibility.rays),
      st.acquisition_seconds, static_cast<unsigned long long>(st.area_samples),
      static_cast<unsigned long long>(st.acquisition_evaluations), st.resample.seconds,
      static_cast<unsigned long long>(st.resample.rays), static_cast<unsigned long long>(st.resample.hits),
      static_cast<unsigned long long>(st.direct_fallbacks));
  if (st.brute_force_run) {
    const lf::BruteForceComparison& c = st.comparison;
    std::printf("  brute force: %.3f s, %llu shader evaluations (point samples) for %llu sample rays\n",
                st.brute_force.seconds, static_cast<unsigned long long>(st.brute_force.source_evaluations),
                static_cast<unsigned long long>(st.brute_force.rays));
    std::printf(
        "  hierarchical against brute force over %llu covered samples: max |error| %.6g, mean %.6g, rms %.6g; "
        "bound R max %.6g, mean %.6g; samples outside their bound: %llu\n",
        static_cast<unsigned long long>(c.covered), c.max_abs_error, c.mean_abs_error, c.rms_error, c.max_bound,
        c.mean_bound, static_cast<unsigned long long>(c.outside_bound));
  }
  print_compression(b);
  std::fflush(stdout);
}

}  // namespace

void run_light_field_job(const Job& job, const LightFieldJob& s, const io::Scene& scene, const BakeObject& object,
                         const fs::path& scene_folder, const RunSettings& run) {
  const auto start = std::chrono::steady_clock::now();
  // The mesh the slabs are cast against is the viewer's proxy (model.gltf).
  const surface::TriangleMesh mesh = object.surface->tessellate(s.mesh_resolution);
  lf::ShadingScene shading = lf::make_shading_scene(mesh, object.material, object.lights);
  shading.eye = object.eye;
  lf::LightFieldBakeOptions options = bake_options(s, run.threads);
  // The shader's footprint (what it filters over): the acquisition's cell, or without one the
  // image plane's sample spacing on the surface.
  shading.ds = shading.dt = options.acquire ? 1.0 / s.surface_res : sample_footprint(mesh, options.resample);
  options.resample.source = {{"object", object.name},
                             {"material", object.material_name},
                             {"shader", object.material->shader_name()},
                             {"model", object.model}};
  if (!run.quiet) std::fprintf(stderr, "%s: baking the light field...\n", object.name.c_str());
  const lf::LightFieldBake result = lf::bake_light_field(shading, options);

  LightFieldRunInfo info;
  info.object = object.name;
  info.material = object.material_name;
  info.shader = object.material->shader_name();
  info.model = object.model;
  info.inputs = shaders::inputs_to_string(object.material->inputs());
  info.mesh_resolution = s.mesh_resolution;
  info.triangles = mesh.triangle_count();
  info.footprint = shading.ds;
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The object's folder is replaced whole: lightfield/ (and the glTF copy, unless the object's
  // texture job writes it) new, the rest kept.
  std::vector<std::string> replaced = {"lightfield"};
  if (s.writes_model) replaced.insert(replaced.end(), {"model.gltf", "model.bin"});
  io::StagedFolder stage(scene_folder / object.name, replaced);
  const fs::path object_folder = stage.path();
  fs::create_directories(object_folder / "lightfield");
  write_light_field_outputs(object_folder / "lightfield", info, options, result,
                            sheet_slab(result.field, scene.camera, s.sheet_slab));
  io::write_json_atomically(object_folder / "lightfield" / "job.json", job_json(job));
  if (s.writes_model) {
    surface::GltfWriteOptions go;
    if (fs::exists(object_folder / "texture" / "preview.png")) go.base_color_uri = "texture/preview.png";
    go.unlit = true;
    go.double_sided = true;
    go.name = object.material_name;
    surface::write_gltf(mesh, (object_folder / "model.gltf").string(), go);
  }
  stage.commit();
  print_summary(info, options, result);
  std::printf("  %.2f s in all\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  std::fflush(stdout);
}

}  // namespace bake
