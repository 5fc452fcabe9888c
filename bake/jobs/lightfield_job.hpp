#pragma once
// The light-field product of one object: the job that acquires it (bake/lightfield), resamples it
// into slabs and writes lightfield/ (lightfield_outputs.hpp) and, when it is the proxy's writer,
// the glTF copy.
#include <filesystem>

#include "io/scene.hpp"
#include "jobs/job.hpp"
#include "jobs/plan.hpp"
#include "scene/bake_object.hpp"

namespace bake {

// Bakes one light-field job into <scene_folder>/<object>/lightfield/ (with job.json), and the glTF
// copy when the job writes it, replaced together.
void run_light_field_job(const Job& job, const LightFieldJob& settings, const io::Scene& scene,
                         const BakeObject& object, const std::filesystem::path& scene_folder, const RunSettings& run);

}  // namespace bake
