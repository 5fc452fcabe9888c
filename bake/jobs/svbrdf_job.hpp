#pragma once
// The BRDF-map product of one object: the job that acquires and fits it (bake/svbrdf) and writes
// svbrdf/ (maps, statistics, glTF copy with the KHR material extensions).
#include <filesystem>

#include "jobs/job.hpp"
#include "jobs/plan.hpp"
#include "scene/bake_object.hpp"

namespace bake {

// Fits one BRDF job into <scene_folder>/<object>/svbrdf/ (with job.json), replaced as a whole.
void run_svbrdf_job(const Job& job, const SvbrdfJob& settings, const BakeObject& object,
                    const std::filesystem::path& scene_folder, const RunSettings& run);

}  // namespace bake
