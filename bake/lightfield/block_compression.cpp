#include "lightfield/block_compression.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <squish.h>

namespace lightfield {

namespace {

int squish_flags(ValueFormat format) {
  switch (format) {
    case ValueFormat::Bc1Srgb:
      return squish::kDxt1 | squish::kColourRangeFit;
    case ValueFormat::Bc3Srgb:
      return squish::kDxt5 | squish::kColourRangeFit;
    default:
      throw std::invalid_argument("light field: " + to_string(format) + " is not a block-compressed format");
  }
}

// The BC4 palette of a block's endpoint codes (0..255) with the rounding of llvmpipe (gallivm's
// s3tc_dxt5_alpha_channel): entry k + 1 (k = 1..6) is e0 + floor((e1 - e0) w / 256) with
// w = floor(2331 k / 64) when e0 > e1 (eight entries), else w = 51 k for k = 1..4 followed by the
// exact 0 and 255. The specification leaves this rounding to the device (exact interpolation is
// at most a code away).
void depth_palette(int e0, int e1, int (&palette)[8]) {
  palette[0] = e0;
  palette[1] = e1;
  const int delta = e1 - e0;
  auto lerp = [&](int w) { return e0 + int(std::floor(double(delta) * double(w) / 256.0)); };
  if (e0 > e1) {
    for (int k = 1; k <= 6; ++k) palette[k + 1] = lerp((255 * 64 / 7) * k / 64);
  } else {
    for (int k = 1; k <= 4; ++k) palette[k + 1] = lerp((255 * 64 / 5) * k / 64);
    palette[6] = 0;
    palette[7] = 255;
  }
}

}  // namespace

void block_samples(const SlabGrid& g, std::size_t b, std::size_t (&index)[kBlockTexels]) {
  const std::size_t bx = std::size_t(g.nu / kBlockSide), per_layer = bx * std::size_t(g.nv / kBlockSide);
  const std::size_t layer = b / per_layer, row = (b % per_layer) / bx, col = b % bx;
  for (int y = 0; y < kBlockSide; ++y)
    for (int x = 0; x < kBlockSide; ++x)
      index[kBlockSide * y + x] = (layer * std::size_t(g.nv) + row * kBlockSide + std::size_t(y)) * std::size_t(g.nu) +
                                  col * kBlockSide + std::size_t(x);
}

std::size_t blocks_per_slab(const SlabGrid& g) {
  return g.layers() * std::size_t(g.nv / kBlockSide) * std::size_t(g.nu / kBlockSide);
}

std::size_t value_block_bytes(ValueFormat format) { return format == ValueFormat::Bc1Srgb ? 8 : 16; }

float srgb_to_linear(std::uint8_t code) {
  const double c = double(code) / 255.0;
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

std::uint8_t linear_to_srgb(float linear) {
  const double v = std::clamp(double(linear), 0.0, 1.0);
  const double c = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return std::uint8_t(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

void encode_value_block(const float (&rgba)[kBlockTexels][4], ValueFormat format, std::byte* out) {
  squish::u8 texels[kBlockTexels * 4];
  for (int i = 0; i < kBlockTexels; ++i) {
    for (int c = 0; c < 3; ++c) texels[4 * i + c] = linear_to_srgb(rgba[i][c]);
    texels[4 * i + 3] = squish::u8(std::lround(std::clamp(double(rgba[i][3]), 0.0, 1.0) * 255.0));
  }
  squish::Compress(texels, out, squish_flags(format));
}

// The colour block of BC1 and BC3 (8 bytes) to 8-bit texels, with the rounding of Mesa's llvmpipe
// (gallivm's s3tc decoder): the two interpolated colours c0 + floor(85 (c1 - c0) / 256) and
// c0 + floor(85 (c1 - c0) / 128) per channel, the three-colour mode's midpoint rounded up. The
// specification leaves this rounding to the device (others interpolate (2 c0 + c1) / 3 exactly, at
// most a code away), so the lookup test on lavapipe can hold the GPU to the CPU within 1/255.
void decode_colour_block(const std::byte* in, bool four_colour_only, squish::u8 (&texels)[kBlockTexels * 4]) {
  const unsigned c0 = unsigned(in[0]) | unsigned(in[1]) << 8, c1 = unsigned(in[2]) | unsigned(in[3]) << 8;
  auto expand = [](unsigned c, int(&rgb)[3]) {
    const int r = int(c >> 11) & 31, g = int(c >> 5) & 63, b = int(c) & 31;
    rgb[0] = (r << 3) | (r >> 2);
    rgb[1] = (g << 2) | (g >> 4);
    rgb[2] = (b << 3) | (b >> 2);
  };
  int palette[4][4];
  int e0[3], e1[3];
  expand(c0, e0);
  expand(c1, e1);
  const bool four = four_colour_only || c0 > c1;
  for (int c = 0; c < 3; ++c) {
    const int delta = e1[c] - e0[c];
    palette[0][c] = e0[c];
    palette[1][c] = e1[c];
    if (four) {
      palette[2][c] = e0[c] + int(std::floor(85.0 * delta / 256.0));
      palette[3][c] = e0[c] + int(std::floor(85.0 * delta / 128.0));
    } else {
      palette[2][c] = (e0[c] + e1[c] + 1) >> 1;
      palette[3][c] = 0;
    }
  }
  for (int k = 0; k < 4; ++k) palette[k][3] = four || k < 3 ? 255 : 0;
  const std::uint32_t indices =
      std::uint32_t(in[4]) | std::uint32_t(in[5]) << 8 | std::uint32_t(in[6]) << 16 | std::uint32_t(in[7]) << 24;
  for (int i = 0; i < kBlockTexels; ++i)
    for (int c = 0; c < 4; ++c) texels[4 * i + c] = squish::u8(palette[(indices >> (2 * i)) & 3][c]);
}

void decode_value_block(const std::byte* in, ValueFormat format, float (&rgba)[kBlockTexels][4]) {
  squish::u8 texels[kBlockTexels * 4];
  if (format == ValueFormat::Bc1Srgb) {
    decode_colour_block(in, false, texels);
  } else {
    // The alpha block as libsquish decodes it (exact interpolation; llvmpipe's own rounding of BC3
    // alpha is not mirrored, and the GPU lookup test covers BC1 only).
    squish::Decompress(texels, in, squish_flags(format));
    squish::u8 colour[kBlockTexels * 4];
    decode_colour_block(in + 8, true, colour);
    for (int i = 0; i < kBlockTexels; ++i)
      for (int c = 0; c < 3; ++c) texels[4 * i + c] = colour[4 * i + c];
  }
  for (int i = 0; i < kBlockTexels; ++i) {
    for (int c = 0; c < 3; ++c) rgba[i][c] = srgb_to_linear(texels[4 * i + c]);
    rgba[i][3] = float(texels[4 * i + 3]) / 255.0f;
  }
}

float code_step(float linear) {
  const std::uint8_t code = linear_to_srgb(linear);
  const float here = srgb_to_linear(code);
  const float up = code < 255 ? srgb_to_linear(std::uint8_t(code + 1)) - here : 0.0f;
  const float down = code > 0 ? here - srgb_to_linear(std::uint8_t(code - 1)) : 0.0f;
  return std::max(up, down);
}

void encode_depth_block(const float (&depth)[kBlockTexels], std::byte* out) {
  float code[kBlockTexels];
  bool miss = false;
  float lo = 255.0f, hi = 1.0f;
  for (int i = 0; i < kBlockTexels; ++i) {
    if (depth[i] == kMissDepth) {
      miss = true;
      code[i] = -1.0f;
      continue;
    }
    code[i] = 1.0f + 254.0f * std::clamp(depth[i], 0.0f, 1.0f);
    lo = std::min(lo, code[i]);
    hi = std::max(hi, code[i]);
  }
  const int clo = int(std::lround(std::min(lo, hi))), chi = int(std::lround(hi));
  // The six-value mode (e0 <= e1) where a miss needs the exact 0 or the hits share one code; else
  // the eight-value mode. Hits are codes >= 1 and take any entry but the 0 of a miss.
  const bool six = miss || clo == chi;
  const int e0 = six ? clo : chi, e1 = six ? chi : clo;
  int palette[8];
  depth_palette(e0, e1, palette);
  std::uint64_t indices = 0;
  for (int i = 0; i < kBlockTexels; ++i) {
    int best = 6;  // a miss: the exact 0
    if (code[i] >= 0.0f) {
      float best_error = 1e30f;
      best = 0;
      for (int k = 0; k < 8; ++k) {
        if (palette[k] == 0) continue;  // 0 means a miss
        const float e = std::abs(float(palette[k]) - code[i]);
        if (e < best_error) best_error = e, best = k;
      }
    }
    indices |= std::uint64_t(best) << (3 * i);
  }
  out[0] = std::byte(e0);
  out[1] = std::byte(e1);
  for (int b = 0; b < 6; ++b) out[2 + b] = std::byte((indices >> (8 * b)) & 0xff);
}

void decode_depth_block(const std::byte* in, float (&depth)[kBlockTexels]) {
  int palette[8];
  depth_palette(int(in[0]), int(in[1]), palette);
  std::uint64_t indices = 0;
  for (int b = 0; b < 6; ++b) indices |= std::uint64_t(in[2 + b]) << (8 * b);
  for (int i = 0; i < kBlockTexels; ++i) depth[i] = depth_from_unorm(float(palette[(indices >> (3 * i)) & 7]) / 255.0f);
}

float depth_from_unorm(float unorm) {
  if (!(unorm >= 0.5f / 255.0f)) return kMissDepth;
  return std::clamp((255.0f * unorm - 1.0f) / 254.0f, 0.0f, 1.0f);
}

}  // namespace lightfield
