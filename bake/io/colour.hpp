#pragma once
// Turning linear bake data into pictures for people: the sRGB preview and the error heat map.
#include <cstdint>
#include <vector>

#include "io/image_io.hpp"

namespace io {

double srgb_from_linear(double linear);  // the sRGB transfer function, input clamped to [0, 1]
std::uint8_t to8bit(double unit);        // round to nearest of [0, 255]

// Linear premultiplied RGBA -> sRGB 8-bit RGBA with straight alpha.
Image8 preview_from_premultiplied(const Image& rgba);

// The heat map's fixed logarithmic scale, so maps of different bakes compare by eye: widths at or
// below 2^kHeatLowLog2 are darkest, widths of 1 or more brightest.
inline constexpr double kHeatLowLog2 = -12.0;
// A colour for a bound width (inferno-like ramp, black -> purple -> orange -> pale yellow).
void heat_colour(double width, std::uint8_t rgb[3]);
// Error plane (1 channel) -> RGBA heat map; texels with inside[k] == 0 are transparent.
Image8 heat_map(const Image& error, const std::vector<std::uint8_t>& inside);

}  // namespace io
