#include "jobs/lightfield_outputs.hpp"

#include <cmath>

#include "aa/flags.hpp"
#include "io/colour.hpp"
#include "lightfield/container.hpp"

namespace bake {

namespace lf = lightfield;

io::Image8 contact_sheet(const lf::LightField& field, int slab) {
  const lf::SlabGrid& g = field.grid;
  const int w = g.ns * (g.nu + 1) - 1, h = g.nt * (g.nv + 1) - 1;
  io::Image linear(w, h, 4);
  const lf::SlabSamples& s = field.slabs.at(std::size_t(slab));
  for (int j = 0; j < g.nt; ++j)
    for (int i = 0; i < g.ns; ++i)
      for (int l = 0; l < g.nv; ++l)
        for (int k = 0; k < g.nu; ++k) {
          const std::size_t n = g.index(i, j, k, l);
          for (int c = 0; c < 4; ++c)
            linear.at(i * (g.nu + 1) + k, j * (g.nv + 1) + l, c) = s.value[4 * n + std::size_t(c)];
        }
  return io::preview_from_premultiplied(linear);
}

namespace {

io::OrderedJson resample_json(const lf::ResampleStats& s) {
  io::OrderedJson j;
  j["rays"] = s.rays;
  j["hits"] = s.hits;
  j["source_evaluations"] = s.source_evaluations;
  j["seconds"] = s.seconds;
  return j;
}

// JSON has no infinity: unbounded numbers are null.
io::OrderedJson number(double x) { return std::isfinite(x) ? io::OrderedJson(x) : io::OrderedJson(nullptr); }

std::string flag_text(std::uint32_t bits) {
  return aa::to_string(aa::Flags::from_bits(static_cast<std::uint8_t>(bits)));
}

}  // namespace

io::OrderedJson light_field_stats_json(const LightFieldRunInfo& info, const lf::LightFieldBakeOptions& o,
                                       const lf::LightFieldBake& bake) {
  const lf::LightFieldBakeStats& st = bake.stats;
  const lf::AcquisitionSettings& a = o.acquisition;
  io::OrderedJson j;
  j["object"] = info.object;
  j["material"] = info.material;
  j["shader"] = info.shader;
  j["inputs"] = info.inputs;
  j["model"] = info.model;
  j["mesh"] = {{"resolution", info.mesh_resolution}, {"triangles", info.triangles}};
  j["footprint"] = info.footprint;
  const lf::SlabGrid& g = bake.field.grid;
  j["slabs"] = io::OrderedJson::array();
  for (const auto& s : bake.field.slabs) j["slabs"].push_back(lf::slab_name(s.geometry.id));
  j["camera_resolution"] = {g.ns, g.nt};
  j["image_resolution"] = {g.nu, g.nv};
  j["camera_distance"] = bake.field.camera_distance;
  j["value_format"] = lf::to_string(bake.field.value_format);
  if (const auto& c = bake.stats.compression) {
    // The values and depths on the GPU before and after block compression, and what it changed.
    j["compression"] = {{"format", lf::to_string(c->format)},
                        {"blocks", c->blocks},
                        {"gpu_bytes_before", c->bytes_before},
                        {"gpu_bytes_after", c->bytes_after},
                        {"ratio", c->bytes_after > 0 ? double(c->bytes_before) / double(c->bytes_after) : 0.0},
                        {"max_value_change", c->max_value_change},
                        {"mean_value_change", c->mean_value_change},
                        {"seconds", c->seconds}};
  }

  io::OrderedJson acq;
  acq["surface_resolution"] = a.surface_resolution;
  acq["view_resolution"] = a.view_resolution;
  acq["view_parameterisation"] = "cube faces, gnomonic (a, b) in [-1, 1]^2 (bake/lightfield/view_directions.hpp)";
  acq["arith"] = !o.acquire ? "ps" : a.arithmetic == sample::Arithmetic::Interval ? "ia" : "aa";
  acq["acquired"] = o.acquire;  // false: no acquisition, every slab sample shaded directly
  acq["tolerance"] = a.tolerance;
  acq["symbols"] = a.symbols;
  acq["max_point_bound"] = a.max_point_bound;
  acq["seconds"] = st.acquisition_seconds;
  acq["area_samples"] = st.area_samples;
  acq["shader_evaluations"] = st.acquisition_evaluations;
  acq["flags"] = flag_text(st.flags);
  std::uint64_t refined = 0, leaves = 0;
  acq["faces"] = io::OrderedJson::array();
  if (bake.acquisition)
    for (const lf::FaceAcquisitionStats& f : bake.acquisition->stats()) {
      io::OrderedJson fj;
      fj["face"] = lf::slab_name(f.face);
      fj["side"] = f.front ? "front" : "back";
      fj["visible_cells"] = f.visible_cells;
      fj["area_samples"] = f.area_samples;
      fj["shader_evaluations"] = f.sampler.shader_evaluations;
      fj["leaves"] = f.leaves;
      fj["view_refined_leaves"] = f.view_refined_leaves;
      fj["max_split_level"] = f.max_split_level;
      fj["declined"] = f.declined;
      fj["unknown_provenance"] = f.unknown_provenance;
      fj["unresolved"] = f.unresolved;
      fj["seconds"] = f.sampler.seconds;
      acq["faces"].push_back(fj);
      refined += f.view_refined_leaves;
      leaves += f.leaves;
    }
  acq["leaves"] = leaves;
  acq["view_refined_leaves"] = refined;
  j["acquisition"] = acq;

  j["visibility"] = resample_json(st.visibility);
  io::OrderedJson rs = resample_json(st.resample);
  rs["direct_fallbacks"] = st.direct_fallbacks;
  rs["unshaded_hits"] = st.unshaded_hits;
  j["resample"] = rs;
  j["hierarchical_seconds"] = st.hierarchical_seconds();
  j["hierarchical_shader_evaluations"] = st.acquisition_evaluations + st.direct_fallbacks;

  io::OrderedJson bf;
  bf["run"] = st.brute_force_run;
  if (st.brute_force_run) {
    bf["rays"] = st.brute_force.rays;
    bf["hits"] = st.brute_force.hits;
    bf["shader_evaluations"] = st.brute_force.source_evaluations;
    bf["seconds"] = st.brute_force.seconds;
    const lf::BruteForceComparison& c = st.comparison;
    io::OrderedJson cj;
    cj["samples"] = c.samples;
    cj["covered"] = c.covered;
    cj["max_abs_error"] = number(c.max_abs_error);
    cj["mean_abs_error"] = number(c.mean_abs_error);
    cj["rms_error"] = number(c.rms_error);
    cj["outside_bound"] = c.outside_bound;
    cj["max_bound"] = number(c.max_bound);
    cj["mean_bound"] = number(c.mean_bound);
    bf["comparison"] = cj;
  }
  j["brute_force"] = bf;

  const lf::ErrorStats e = lf::error_stats(bake.field);
  j["container"] = {{"samples", e.samples},
                    {"covered", e.covered},
                    {"acquisition_bound_max", number(e.acquisition_max)},
                    {"acquisition_bound_mean", number(e.acquisition_mean)},
                    {"interpolation_estimate_max", number(e.interpolation_max)},
                    {"interpolation_estimate_mean", number(e.interpolation_mean)},
                    {"total_max", number(e.total_max)}};
  j["seconds"] = info.seconds;
  return j;
}

void write_light_field_outputs(const std::filesystem::path& folder, const LightFieldRunInfo& info,
                               const lf::LightFieldBakeOptions& options, const lf::LightFieldBake& bake,
                               int sheet_slab) {
  lf::save_lightfield(folder / "lightfield.sblf", bake.field);
  io::write_png(folder / "contact_sheet.png", contact_sheet(bake.field, sheet_slab));
  io::write_json_atomically(folder / "stats.json", light_field_stats_json(info, options, bake));
}

}  // namespace bake
