// Block compression of light fields (bake/lightfield/block_compression.hpp, compress_lightfield.hpp):
// BC4 depths keep every miss a miss and every hit a hit, within the palette's step; the values'
// BC1/BC3 blocks decode as stored; compressing a field raises each sample's bound R by at least
// how far its value moved (so the container's promise still holds), and the compressed container
// round-trips and refuses inconsistent formats.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lightfield/block_compression.hpp"
#include "lightfield/compress_lightfield.hpp"
#include "lightfield/container.hpp"

namespace lightfield {
namespace {

using nlohmann::json;

// A field of smooth colours (what a shaded surface of one hue gives: BC1's colours lie on a line)
// with misses, on two slabs.
LightField make_field(bool translucent, std::uint64_t seed = 3) {
  LightField f;
  f.bounds = Box3{{-1, -1, -1}, {1, 2, 1}};
  f.camera_distance = 4.0;
  f.grid = SlabGrid{3, 2, 16, 12};
  f.value_format = ValueFormat::Rgba32f;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  const auto slabs = default_slabs(f.bounds, f.camera_distance);
  for (SlabId id : {SlabId{2, 1}, SlabId{0, -1}}) {
    SlabSamples s;
    s.geometry = slabs[default_slab_index(id)];
    for (int layer = 0; layer < int(f.grid.layers()); ++layer)
      for (int l = 0; l < f.grid.nv; ++l)
        for (int k = 0; k < f.grid.nu; ++k) {
          const bool miss = (k - 8) * (k - 8) + (l - 6) * (l - 6) > 40 + 4 * layer;
          const float a = miss ? 0.0f : translucent ? 0.65f + 0.3f * std::cos(0.05f * float(k + l)) : 1.0f;
          const float base = 0.5f + 0.4f * std::sin(0.1f * float(k) + 0.08f * float(l) + float(layer));
          const float other = 0.1f + 0.3f * base;  // a shaded colour: one hue, its brightness varying
          for (float c : {base, 0.8f * base, other}) s.value.push_back(miss ? 0.0f : a * c);
          s.value.push_back(a);
          s.error.push_back(miss ? 0.0f : 0.001f * uni(rng));
          s.error.push_back(0.01f * uni(rng));
          // Representable as halves, as the uncompressed formats need.
          s.depth.push_back(miss ? kMissDepth : 0.25f + float(k) / 64.0f + float(l) / 128.0f);
        }
    f.slabs.push_back(std::move(s));
  }
  return f;
}

TEST(BlockCompression, DepthMissesStayMissesAndHitsStayWithinTheirPalette) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int trial = 0; trial < 20000; ++trial) {
    float depth[kBlockTexels], decoded[kBlockTexels];
    const float lo = uni(rng), span = trial % 3 == 0 ? 1.0f - lo : 0.05f * (1.0f - lo);
    const int misses = trial % 4 == 0 ? 0 : int(rng() % 17);
    float hit_lo = 2.0f, hit_hi = -1.0f;
    for (int i = 0; i < kBlockTexels; ++i) {
      depth[i] = i < misses ? kMissDepth : (trial % 7 == 0 ? 0.0f : lo + span * uni(rng));
      if (depth[i] != kMissDepth) hit_lo = std::min(hit_lo, depth[i]), hit_hi = std::max(hit_hi, depth[i]);
    }
    std::shuffle(depth, depth + kBlockTexels, rng);
    std::byte block[kDepthBlockBytes];
    encode_depth_block(depth, block);
    decode_depth_block(block, decoded);
    // Half a code from rounding each endpoint, half a palette step (a fifth of the range in the
    // six-value mode) and a code of the decoder's rounding down inside.
    const float allowed = (hit_hi > hit_lo ? (hit_hi - hit_lo) / 10.0f : 0.0f) + 1.5f / 254.0f;
    for (int i = 0; i < kBlockTexels; ++i) {
      ASSERT_EQ(decoded[i] == kMissDepth, depth[i] == kMissDepth) << "trial " << trial << " texel " << i;
      if (depth[i] != kMissDepth) {
        ASSERT_GE(decoded[i], 0.0f);
        ASSERT_LE(std::abs(decoded[i] - depth[i]), allowed) << "trial " << trial << " texel " << i;
      }
    }
  }
}

TEST(BlockCompression, ValueBlocksDecodeAsEncodedWithTransparentTexelsKept) {
  float rgba[kBlockTexels][4], decoded[kBlockTexels][4];
  for (int i = 0; i < kBlockTexels; ++i) {
    const bool clear = i % 5 == 0;
    for (int c = 0; c < 3; ++c) rgba[i][c] = clear ? 0.0f : 0.2f + 0.1f * float(c);
    rgba[i][3] = clear ? 0.0f : 1.0f;
  }
  for (ValueFormat format : {ValueFormat::Bc1Srgb, ValueFormat::Bc3Srgb}) {
    std::byte block[16];
    encode_value_block(rgba, format, block);
    decode_value_block(block, format, decoded);
    for (int i = 0; i < kBlockTexels; ++i) {
      EXPECT_EQ(decoded[i][3], rgba[i][3]) << to_string(format) << " texel " << i;
      // One colour in the block: only the sRGB code's rounding and the 5-6-5 endpoints remain.
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(decoded[i][c], rgba[i][c], 0.02f) << to_string(format);
    }
  }
  for (int code = 0; code < 256; ++code) EXPECT_EQ(linear_to_srgb(srgb_to_linear(std::uint8_t(code))), code);
}

void expect_bounds_cover_the_change(const LightField& before, const LightField& after) {
  const SlabGrid& g = after.grid;
  double largest = 0;
  for (std::size_t k = 0; k < after.slabs.size(); ++k) {
    const SlabSamples &b = before.slabs[k], &a = after.slabs[k];
    for (std::size_t i = 0; i < g.samples(); ++i) {
      double change = 0;
      for (int c = 0; c < 4; ++c) change = std::max(change, std::abs(double(a.value[4 * i + c]) - b.value[4 * i + c]));
      largest = std::max(largest, change);
      ASSERT_GE(double(a.acquisition(i)), double(b.acquisition(i)) + change) << "slab " << k << " sample " << i;
      ASSERT_GE(a.interpolation(i), b.interpolation(i));
      ASSERT_EQ(a.depth[i] == kMissDepth, b.depth[i] == kMissDepth);
    }
  }
  EXPECT_GT(largest, 0.0);  // compression did change values: the check above has something to check
}

TEST(BlockCompression, CompressingRaisesEachBoundByTheChangeAndPicksTheFormatByAlpha) {
  for (bool translucent : {false, true}) {
    const LightField before = make_field(translucent);
    LightField after = before;
    const CompressionStats st = compress_lightfield(after);
    EXPECT_EQ(st.format, translucent ? ValueFormat::Bc3Srgb : ValueFormat::Bc1Srgb);
    EXPECT_EQ(after.value_format, st.format);
    EXPECT_EQ(st.blocks, 2 * before.grid.layers() * (16 / 4) * (12 / 4));
    // rgba16f + r16f = 80 bits a sample against BC1 + BC4 = 8 or BC3 + BC4 = 12.
    EXPECT_EQ(st.bytes_before, 2 * before.grid.samples() * 10);
    EXPECT_EQ(st.bytes_after, 2 * before.grid.samples() * (translucent ? 12 : 8) / 8);
    EXPECT_GT(st.max_value_change, 0.0);
    // Smooth colours compress well; BC3's colour line also passes near the misses' black in blocks
    // at the silhouette (BC1 leaves them out: they are its transparent texels).
    EXPECT_LT(st.mean_value_change, translucent ? 0.02 : 0.01);
    expect_bounds_cover_the_change(before, after);
  }
}

TEST(BlockCompression, CompressedContainerRoundTripsAndRefusesMixedFormats) {
  LightField field = make_field(false);
  compress_lightfield(field);
  const std::vector<std::byte> bytes = encode_lightfield(field);
  const LightFieldFile file = parse_lightfield(bytes, "bc");
  EXPECT_EQ(file.header.value_format, ValueFormat::Bc1Srgb);
  const LightField back = decode_lightfield(file, "bc");
  ASSERT_EQ(back.slabs.size(), field.slabs.size());
  for (std::size_t k = 0; k < field.slabs.size(); ++k) {
    EXPECT_EQ(back.slabs[k].value, field.slabs[k].value);
    EXPECT_EQ(back.slabs[k].depth, field.slabs[k].depth);
    EXPECT_EQ(back.slabs[k].error, field.slabs[k].error);
    EXPECT_EQ(back.slabs[k].value_blocks, field.slabs[k].value_blocks);
  }
  // The value region is BC1's 8 bytes a block; the file is about a twelfth of the rgba16f one.
  EXPECT_EQ(file.header.slabs[0].value.size, field.grid.layers() * (16 / 4) * (12 / 4) * 8);
  LightField plain = make_field(false);
  plain.value_format = ValueFormat::Rgba16f;
  for (SlabSamples& s : plain.slabs)
    for (float& v : s.value) v = quantize_value(v, ValueFormat::Rgba16f);
  EXPECT_LT(double(bytes.size()), 0.25 * double(encode_lightfield(plain).size()));

  // A header that mixes the compressed values with per-sample errors or half depths is refused.
  std::uint64_t n = 0;
  std::memcpy(&n, bytes.data() + 8, 8);
  const json header = json::parse(reinterpret_cast<const char*>(bytes.data() + 16),
                                  reinterpret_cast<const char*>(bytes.data() + 16 + n));
  for (const auto& [key, value, message] :
       {std::tuple{"error_format", "rg32f", "unknown error_format \"rg32f\" (expected rg32f_block4 with bc1_srgb)"},
        std::tuple{"depth_format", "r16f", "unknown depth_format \"r16f\" (expected bc4 with bc1_srgb)"}}) {
    json h = header;
    h[key] = value;
    const std::string text = h.dump(1);
    std::vector<std::byte> bad(16 + text.size());
    std::memcpy(bad.data(), bytes.data(), 8);
    const std::uint64_t len = text.size();
    std::memcpy(bad.data() + 8, &len, 8);
    std::memcpy(bad.data() + 16, text.data(), text.size());
    try {
      parse_lightfield(bad, "bc");
      ADD_FAILURE() << key << " accepted";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  // Image resolutions that are not whole blocks cannot be compressed.
  LightField odd = make_field(false);
  odd.grid.nu = 15;
  EXPECT_THROW(compress_lightfield(odd), std::invalid_argument);
}

}  // namespace
}  // namespace lightfield
