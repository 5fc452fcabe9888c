#pragma once
// Images through OpenImageIO: float EXR (linear data) and 8-bit PNG (for people), always written
// atomically.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace io {

// Interleaved float pixels, row 0 at the top (glTF t = 0).
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c, 0.0f) {}
  float& at(int x, int y, int c) { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
  float at(int x, int y, int c) const { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
};

// 8-bit pixels for PNG.
struct Image8 {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;

  Image8() = default;
  Image8(int w, int h, int c) : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c, 0) {}
  std::uint8_t& at(int x, int y, int c) { return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c]; }
};

// Writes a float EXR (full 32-bit float channels, ZIP compression); channel names R,G,B,A for 4
// channels, Y for 1. Throws std::runtime_error with the path on failure.
void write_exr(const std::filesystem::path& path, const Image& image);
// Writes 8-bit PNG (straight alpha when there are 4 channels). Throws std::runtime_error with the
// path on failure; an existing file is replaced only by a complete one.
void write_png(const std::filesystem::path& path, const Image8& image);
void write_png(const std::filesystem::path& path, int width, int height, int channels,
               std::span<const std::uint8_t> pixels);

// Reads any image OIIO knows as float pixels. raw_alpha keeps PNG colour as stored (straight);
// otherwise OIIO premultiplies it on read.
Image read_image(const std::filesystem::path& path, bool raw_alpha = true);

}  // namespace io
