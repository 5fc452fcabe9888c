// CPU images for the renderer and its tests: decoding and writing through OpenImageIO, the
// sRGB transfer function, and the mip chain that the GPU textures use (built here on the CPU so
// that the tests' reference renderer can sample exactly the same levels).
#pragma once

#include "io/image_io.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace render {

// How the stored numbers relate to light: linear (EXR bakes) or sRGB-encoded (glTF colour PNGs).
// Alpha is always linear.
enum class ColorEncoding { Linear, Srgb };

// A float image, row-major with the top row first (glTF: t = 0 at the top row), interleaved.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> pixels;

  bool empty() const { return pixels.empty(); }
  float at(int x, int y, int c) const {
    return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)];
  }
  float& at(int x, int y, int c) {
    return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)];
  }
};

// Reads an image file into `channels` channels (4: missing alpha becomes 1, grey is replicated;
// 1: the first channel). Throws LoadError with a one-line message when the file is missing or
// cannot be decoded.
Image read_image(const std::filesystem::path& path, int channels);

// The bake's image (io::Image, as io::read_image gives it) in `channels` channels, as read_image
// converts them.
Image with_channels(const io::Image& image, int channels);

// Decodes an encoded image held in memory (PNG, JPEG, ...); `name` is used in messages.
Image decode_image(std::span<const unsigned char> bytes, const std::string& name, int channels);

// Writes a float RGBA image as 8-bit sRGB PNG (straight alpha in, clamped to [0, 1]).
void write_png_srgb(const std::filesystem::path& path, const Image& rgba_linear);

float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);

// Mip chain down to 1x1: level 0 is `base`; each next level halves each dimension (rounding down,
// at least 1) and is the 2x2 box average of the level above, computed on linear values (sRGB
// images are decoded first and encoded again, alpha stays linear).
std::vector<Image> build_mip_chain(const Image& base, ColorEncoding encoding);

}  // namespace render
