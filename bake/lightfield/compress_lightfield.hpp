#pragma once
// Block compression of a whole light field (block_compression.hpp): what `bake lightfield --format
// bc` does after resampling. Values, depths and the error bounds change together, so that the
// container's promise still holds: each sample's R grows by how far compression moved its value.
#include <cstdint>

#include "lightfield/container.hpp"

namespace lightfield {

struct CompressionStats {
  ValueFormat format = ValueFormat::Bc1Srgb;
  std::uint64_t blocks = 0;        // value blocks
  double max_value_change = 0;     // largest |decoded - value| over covered samples and channels
  double mean_value_change = 0;    // over covered samples and channels
  std::uint64_t bytes_before = 0;  // values and depths on the GPU as rgba16f + r16f (uncompressed)
  std::uint64_t bytes_after = 0;   // the same, compressed
  double seconds = 0;
};

// Compresses `field` in place: BC1 when every sample is opaque or transparent (alpha 0 or 1), else
// BC3; depths as BC4. Afterwards value and depth hold the blocks' decoding, each sample's R is
// raised by its largest channel change plus one sRGB code step (a device may round BC colours to the
// neighbouring code; rounded up) and then, like G, replaced by the largest over
// its 4x4 block (what the file keeps). Needs an uncompressed field whose image resolutions are
// multiples of 4 (std::invalid_argument otherwise). Runs on TBB's threads.
CompressionStats compress_lightfield(LightField& field);

}  // namespace lightfield
