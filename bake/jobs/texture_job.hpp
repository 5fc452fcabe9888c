#pragma once
// The texture product of one object: its settings from the scene's layers, and the job that bakes
// it (sample/texture_bake.hpp) and writes texture/ (texture_outputs.hpp) and the glTF copy.
#include <filesystem>

#include "io/scene.hpp"
#include "jobs/job.hpp"
#include "jobs/plan.hpp"
#include "scene/bake_object.hpp"

namespace bake {

// The texture settings of one model: `layers` (command line over model over scene) over the
// defaults; symbols, mesh_resolution and keep_unbounded keep TextureJob's defaults.
TextureJob texture_job(const io::BakeSettings& layers);

// Bakes one texture job into <scene_folder>/<object>/: texture/ (with job.json) and the glTF copy
// model.gltf/.bin, replaced together. Throws UnboundedTexels (nothing written) unless the job keeps them.
void run_texture_job(const Job& job, const TextureJob& settings, const io::Scene& scene, const BakeObject& object,
                     const std::filesystem::path& scene_folder, const RunSettings& run);

}  // namespace bake
