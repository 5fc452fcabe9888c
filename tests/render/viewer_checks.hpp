// Running the viewer headless in tests: always with the validation layer, and a run only counts
// as clean when it exits 0, reports zero validation messages and printed no Vulkan message.
#pragma once

#include "cpu_reference.hpp"
#include "image_compare.hpp"
#include "viewer_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace reftest {

// gtest assertion: the run was clean (see above).
::testing::AssertionResult clean_run(const ProcessResult& r);

// `viewer <input> --headless --validate --out <out> <extra...>`; fails the test unless clean;
// returns the image.
Rgba8 headless(const std::filesystem::path& input, const std::filesystem::path& out,
               const std::vector<std::string>& extra);

std::string numbers(std::initializer_list<double> values);  // "a,b,c"

// Camera arguments (--camera, --target) for an orbit camera.
std::vector<std::string> camera_args(const render::OrbitCamera& camera);

// PSNR of the viewer image against the reference (its mean FLIP is printed too); on failure below
// `threshold`, writes the images and says where.
::testing::AssertionResult psnr_at_least(const std::string& name, const Rgba8& actual, const Rgba8& reference,
                                         double threshold, double* psnr_out = nullptr);

}  // namespace reftest
