#include "lightfield/compress_lightfield.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "lightfield/block_compression.hpp"

namespace lightfield {

namespace {

bool binary_alpha(const LightField& field) {
  for (const SlabSamples& slab : field.slabs)
    for (std::size_t i = 3; i < slab.value.size(); i += 4)
      if (slab.value[i] != 0.0f && slab.value[i] != 1.0f) return false;
  return true;
}

}  // namespace

CompressionStats compress_lightfield(LightField& field) {
  const auto start = std::chrono::steady_clock::now();
  const SlabGrid& g = field.grid;
  if (is_block_compressed(field.value_format)) throw std::invalid_argument("light field: already compressed");
  if (g.nu % kBlockSide != 0 || g.nv % kBlockSide != 0)
    throw std::invalid_argument("light field: block compression needs image resolutions that are multiples of 4 (" +
                                std::to_string(g.nu) + "x" + std::to_string(g.nv) + ")");
  CompressionStats stats;
  stats.format = binary_alpha(field) ? ValueFormat::Bc1Srgb : ValueFormat::Bc3Srgb;
  stats.bytes_before = field.slabs.size() * g.samples() * gpu_bits_per_sample(ValueFormat::Rgba16f) / 8;
  const std::size_t vb = value_block_bytes(stats.format);
  const std::size_t bx = std::size_t(g.nu / kBlockSide), by = std::size_t(g.nv / kBlockSide);
  const std::size_t rows = g.layers() * by;  // block rows of a slab
  std::mutex merge;
  double max_change = 0, sum_change = 0;
  std::uint64_t covered_channels = 0;
  for (SlabSamples& slab : field.slabs) {
    slab.value_blocks.assign(rows * bx * vb, std::byte{0});
    slab.depth_blocks.assign(rows * bx * kDepthBlockBytes, std::byte{0});
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows), [&](const tbb::blocked_range<std::size_t>& range) {
      double local_max = 0, local_sum = 0;
      std::uint64_t local_count = 0;
      for (std::size_t r = range.begin(); r != range.end(); ++r) {
        for (std::size_t col = 0; col < bx; ++col) {
          const std::size_t b = r * bx + col;
          std::size_t index[kBlockTexels];
          block_samples(g, b, index);
          float rgba[kBlockTexels][4], depth[kBlockTexels];
          for (int t = 0; t < kBlockTexels; ++t) {
            for (int c = 0; c < 4; ++c) rgba[t][c] = slab.value[4 * index[t] + c];
            depth[t] = slab.depth[index[t]];
          }
          std::byte* vblock = slab.value_blocks.data() + b * vb;
          std::byte* dblock = slab.depth_blocks.data() + b * kDepthBlockBytes;
          encode_value_block(rgba, stats.format, vblock);
          encode_depth_block(depth, dblock);
          float decoded[kBlockTexels][4], decoded_depth[kBlockTexels];
          decode_value_block(vblock, stats.format, decoded);
          decode_depth_block(dblock, decoded_depth);
          float block_r = 0, block_g = 0;
          for (int t = 0; t < kBlockTexels; ++t) {
            double change = 0;
            for (int c = 0; c < 4; ++c) {
              const double d = std::abs(double(decoded[t][c]) - double(rgba[t][c]));
              // R also covers a device that decodes the colour a code away (code_step).
              change = std::max(change, d + (c < 3 ? double(code_step(decoded[t][c])) : 0.0));
              if (rgba[t][3] > 0.0f) {
                local_max = std::max(local_max, d);
                local_sum += d;
                ++local_count;
              }
              slab.value[4 * index[t] + c] = decoded[t][c];
            }
            slab.depth[index[t]] = decoded_depth[t];
            block_r = std::max(block_r, round_up_to_float(double(slab.error[2 * index[t]]) + change));
            block_g = std::max(block_g, slab.error[2 * index[t] + 1]);
          }
          for (int t = 0; t < kBlockTexels; ++t) {
            slab.error[2 * index[t]] = block_r;
            slab.error[2 * index[t] + 1] = block_g;
          }
        }
      }
      const std::lock_guard<std::mutex> lock(merge);
      max_change = std::max(max_change, local_max);
      sum_change += local_sum;
      covered_channels += local_count;
    });
    stats.blocks += rows * bx;
  }
  field.value_format = stats.format;
  stats.max_value_change = max_change;
  stats.mean_value_change = covered_channels > 0 ? sum_change / double(covered_channels) : 0.0;
  stats.bytes_after = field.slabs.size() * g.samples() * gpu_bits_per_sample(stats.format) / 8;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace lightfield
