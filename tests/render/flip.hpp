// LDR-FLIP, the image difference evaluator of Andersson, Nilsson, Akenine-Möller, Oskarsson,
// Åström and Fairchild, "FLIP: A Difference Evaluator for Alternating Images" (HPG 2020): the
// error a person sees when flipping between a reference and a test image, per pixel in [0, 1].
//
// Colour pipeline: sRGB -> linear RGB -> YCxCz; each opponent channel filtered by the contrast
// sensitivity function (sums of Gaussians in degrees of visual angle, from the pixels per
// degree); back to linear RGB, clamped, -> CIELAB with the Hunt adjustment; HyAB distance raised
// to qc = 0.7, remapped to [0, 1] by the distance between green and blue (cmax), with pc = 0.4 and
// pt = 0.95. Feature pipeline: edge (first derivative) and point (second derivative) Gaussian
// detectors, sigma = 0.5 * 0.082 degrees, on the achromatic channel; the larger of the edge and
// point magnitude differences, / sqrt(2), raised to qf = 0.5. Per pixel:
// FLIP = colour error ^ (1 - feature error). Image borders repeat the edge pixels.
//
// Checked against NVIDIA's implementation (flip-evaluator 1.7) in flip_test.cpp.
#pragma once

#include "image_compare.hpp"

#include <vector>

namespace reftest {

// Pixels per degree of visual angle for an observer `distance_m` from a monitor `width_m` wide
// that shows `width_px` pixels across.
double pixels_per_degree(double distance_m, double width_px, double width_m);

// The paper's default observer: 0.7 m from a 0.7 m wide monitor of 3840 pixels (67.02 ppd).
double default_pixels_per_degree();

// One value per pixel, top row first.
struct FlipMap {
  int width = 0;
  int height = 0;
  std::vector<float> values;
  float at(int x, int y) const { return values[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  // Arithmetic mean; with `mask`, over the pixels where it is non-zero. Throws when empty.
  double mean(const std::vector<std::uint8_t>* mask = nullptr) const;
};

struct FlipResult {
  FlipMap color;      // colour error after the remapping, in [0, 1]
  FlipMap feature;    // feature error, in [0, 1]
  FlipMap flip;       // colour ^ (1 - feature)
  double mean = 0.0;  // mean of `flip`
};

// LDR-FLIP of two 8-bit sRGB images of the same size (alpha is ignored, as by the reference
// tool). Symmetric in its arguments. Throws std::invalid_argument when the sizes differ.
FlipResult flip(const Rgba8& reference, const Rgba8& test, double ppd = default_pixels_per_degree());

double mean_flip(const Rgba8& reference, const Rgba8& test, double ppd = default_pixels_per_degree());

// The map as a picture: 0 black through purple, red and orange to pale yellow at 1 (the inferno-
// like ramp of the bake's error.png, bake/io/colour.hpp, on a linear 0..1 scale).
Rgba8 flip_heat_map(const FlipMap& map);

}  // namespace reftest
