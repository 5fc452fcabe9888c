// Image comparison for the image tests: PSNR of 8-bit RGB, mean FLIP (flip.hpp), silhouette masks
// and their intersection over union, and the actual / reference / difference / FLIP PNGs written
// on failure.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace reftest {

struct Rgba8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // RGBA, top row first
};

// Reads a PNG as stored (straight alpha). Throws on failure.
Rgba8 read_png(const std::filesystem::path& path);

// Peak signal-to-noise ratio over the RGB channels (peak 255); +infinity for identical images.
// `mask`, when given, restricts the comparison to pixels where it is non-zero.
double psnr_rgb(const Rgba8& a, const Rgba8& b, const std::vector<std::uint8_t>* mask = nullptr);

// 1 where alpha >= 128.
std::vector<std::uint8_t> alpha_mask(const Rgba8& image);

// |A and B| / |A or B|; 1 when both are empty.
double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

std::size_t count(const std::vector<std::uint8_t>& mask);

// Writes <dir>/<name>-actual.png, -reference.png, -difference.png (|a - b| x 4) and -flip.png
// (the FLIP map as a heat map, black 0 to pale yellow 1) and returns the folder, for the failure
// message. <dir> is the running test case's own folder (test_support::test_case_folder()).
std::filesystem::path write_failure_images(const std::string& name, const Rgba8& actual, const Rgba8& reference);

// Mean LDR-FLIP of `actual` against `reference` for the default observer (67 pixels per degree):
// printed as "<name>: mean FLIP x" and recorded as the test property <name>_mean_flip.
double report_mean_flip(const std::string& name, const Rgba8& actual, const Rgba8& reference);

// gtest assertion: mean FLIP at most `threshold`; on failure writes the images above and says
// where.
::testing::AssertionResult flip_at_most(const std::string& name, const Rgba8& actual, const Rgba8& reference,
                                        double threshold, double* flip_out = nullptr);

}  // namespace reftest
