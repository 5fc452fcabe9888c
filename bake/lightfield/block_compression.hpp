#pragma once
// The GPU's block-compressed texture formats for light-field layers: 4 x 4 texels per block, decoded
// by the texture units, so the viewer's lookup filters them as it filters uncompressed layers.
//
//  * Values: BC1 (8 bytes a block, 4 bits a texel) when every texel is opaque or transparent black,
//    else BC3 (16 bytes: BC1's colours plus an 8-bit alpha block). The colours are stored as sRGB
//    (VK_FORMAT_BC1_RGBA_SRGB_BLOCK, BC3_SRGB: the texture unit decodes them to linear before it
//    filters), so that the 5-6-5 endpoints spend their precision where the eye sees it; values are
//    clamped to [0, 1]. Encoded by libsquish's range fit (its cluster fit is 34 times slower for
//    17 % less mean error, bake/lightfield/README.md).
//  * Depths: BC4 (8 bytes a block), encoded here: a code of 0 is a miss, 1 + 254 d a hit at depth d
//    (container.hpp's depth_of); a block with a miss uses BC4's six-value mode, whose code 6 is an
//    exact 0, so a miss always decodes as a miss and a hit never does.
//  * Decoding: the interpolated BC1 colours and BC4 codes with llvmpipe's rounding, so that the CPU
//    lookup and the GLSL one agree on lavapipe (the specification leaves the rounding to the device;
//    with exact interpolation 58 of the GPU lookup test's 80000 channels differed by more than 0.02,
//    because depths a code apart let other samples count). Another device may decode a colour or a
//    depth a code away: R covers the colour (code_step); a depth a code away (1/254 of the box) may
//    change which samples count near the tolerance, as two devices' filtering may.
//
// A layer of Nu x Nv texels (both multiples of 4) is (Nv / 4) rows of (Nu / 4) blocks; texel (x, y)
// of a block is its entry 4 y + x.
#include <cstddef>
#include <cstdint>

#include "lightfield/container.hpp"

namespace lightfield {

inline constexpr int kBlockSide = 4;
inline constexpr int kBlockTexels = kBlockSide * kBlockSide;
inline constexpr std::size_t kDepthBlockBytes = 8;  // BC4

// The samples of block b of a slab's block-compressed region (blocks in the order the file and the
// GPU keep them: layer by layer, rows of Nu / 4 blocks), in the block's texel order (4 y + x): their
// indices in the slab's sample arrays (SlabGrid's sample order).
void block_samples(const SlabGrid& grid, std::size_t b, std::size_t (&index)[kBlockTexels]);
// The number of blocks of one slab's region.
std::size_t blocks_per_slab(const SlabGrid& grid);

// Bytes per block of a block-compressed value format (8 or 16).
std::size_t value_block_bytes(ValueFormat format);

// 16 texels of linear premultiplied RGBA into one block of `format` (Bc1Srgb or Bc3Srgb).
void encode_value_block(const float (&rgba)[kBlockTexels][4], ValueFormat format, std::byte* out);
// The block's 16 texels as llvmpipe's texture unit returns them: linear RGBA in [0, 1].
void decode_value_block(const std::byte* in, ValueFormat format, float (&rgba)[kBlockTexels][4]);
// The largest change in linear of moving a decoded colour channel by one sRGB code: what a device
// that rounds BC colours differently may show beyond decode_value_block.
float code_step(float linear);

// 16 depths (kMissDepth or in [0, 1]) into one BC4 block, and back as llvmpipe decodes it:
// kMissDepth where a miss was stored, else in [0, 1].
void encode_depth_block(const float (&depth)[kBlockTexels], std::byte* out);
void decode_depth_block(const std::byte* in, float (&depth)[kBlockTexels]);
// A BC4 texel as the texture unit returns it (UNORM: code / 255) to a depth; the GLSL lookup's
// lf_decode_depth mirrors it.
float depth_from_unorm(float unorm);

// The linear value of an 8-bit sRGB code (the sRGB transfer function), and the nearest code of a
// linear value in [0, 1].
float srgb_to_linear(std::uint8_t code);
std::uint8_t linear_to_srgb(float linear);

}  // namespace lightfield
