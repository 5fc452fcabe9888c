#pragma once
// The light-field container: slabs of radiance samples with their error bounds, in one file.
//
// Format "shadebake-lightfield", version 2 (little endian throughout):
//
//   bytes [0, 8)            magic "SBLFIELD"
//   bytes [8, 16)           n, the length of the JSON header in bytes (unsigned 64-bit)
//   bytes [16, 16 + n)      the JSON header, UTF-8
//   zero bytes              up to blob_start = 16 + n rounded up to a multiple of 64
//   bytes [blob_start, end) the binary blob; the file ends exactly at blob_start + blob.size
//
// The JSON header:
//   "format": "shadebake-lightfield", "version": 2
//   "bounds": {"min": [x, y, z], "max": [x, y, z]}   world-space box the slabs were built around
//   "camera_distance": D                             image plane to camera plane (world units)
//   "camera_resolution": [Ns, Nt]   samples along s and t on every slab's camera plane (each >= 2)
//   "image_resolution": [Nu, Nv]    samples along u and v on every slab's image plane (each >= 2)
//   "sample_grid": "nodes"          sample i of N lies at parameter i / (N - 1): the first and the
//                                   last sample lie on the window's edges, so quadrilinear
//                                   interpolation covers the whole window
//   "layer_order": "t_major"        layer of camera sample (i, j) = j * Ns + i
//   "value_format": "rgba16f" or "rgba32f"   linear, premultiplied RGBA (A = opacity; 0 = transparent,
//                                   what a ray that misses the model sees); or block-compressed
//                                   (block_compression.hpp): "bc1_srgb" or "bc3_srgb"
//   "error_format": "rg32f"         per sample R = acquisition bound, G = interpolation estimate;
//                   "rg32f_block4"  with block-compressed values: the largest R and G of each 4x4 block
//   "depth_format": "r16f"          per sample where its ray first meets the mesh: the hit's
//                                   coordinate along the slab's axis as a fraction of the box
//                                   (0 at bounds.min, 1 at bounds.max), or -1 where it misses;
//                   "bc4"           with block-compressed values (block_compression.hpp)
//   The three go together: (rgba16f or rgba32f, rg32f, r16f) or (bc1_srgb or bc3_srgb, rg32f_block4, bc4).
//   "slabs": [ one object per slab, at most one per (axis, sign):
//     {"name": "+x", "axis": 0, "sign": 1,
//      "camera_plane": {"origin": [..], "edge_s": [..], "edge_t": [..]},
//      "image_plane":  {"origin": [..], "edge_u": [..], "edge_v": [..]},
//      "value": {"offset": o, "size": n},   byte range in the blob (offset from blob_start)
//      "error": {"offset": o, "size": n},
//      "depth": {"offset": o, "size": n},
//      "stats": error statistics of this slab (below)} ]
//   "blob": {"size": n, "crc32": c}   c = zlib CRC-32 of the blob
//   "stats": error statistics of all slabs together
//   "source": {...}                   free-form description of what was sampled (optional)
// A plane is point(a, b) = origin + a * edge_a + b * edge_b, a, b in [0, 1] (slab_geometry.hpp);
// both planes are perpendicular to the slab's axis, the camera plane on the `sign` side.
// Error statistics: {"samples": N, "covered": samples with A > 0,
//   "acquisition_bound": {"max": x, "mean": x}, "interpolation_estimate": {"max": x, "mean": x},
//   "total_max": max over samples of R + G}.
//
// Region layout. A slab's value region holds Ns * Nt layers (layer_order), each layer Nv rows of Nu
// texels (row l = sample v_l, column k = sample u_k), each texel 4 components (R, G, B, A as IEEE
// half or float). It uploads unchanged as a 2-D array texture (VK_FORMAT_R16G16B16A16_SFLOAT or
// R32G32B32A32_SFLOAT, Nu x Nv, Ns * Nt layers); the quadrilinear lookup is four bilinear taps on the
// layers of the four camera samples around (s, t), blended (quadrilinear.hpp). The error region has
// the same layout with two float components per texel (R32G32_SFLOAT), the depth region with one half
// (R16_SFLOAT). Block-compressed light fields (Nu and Nv multiples of 4) store each layer as Nv / 4
// rows of Nu / 4 blocks instead: values as BC1 or BC3 blocks, depths as BC4 blocks (both upload
// unchanged), errors as one (R, G) float pair per block, the largest of its 16 samples. The writer stores all value regions back to back in slab order, then all error
// regions, then all depth regions, so the values (and the depths) of every slab also upload as one
// array texture with slab_index * Ns * Nt + layer layers. The depths let a lookup that knows where
// its ray meets the surface use only the samples that see that surface (quadrilinear.hpp).
//
// Meaning of the numbers. For the ray of a sample (from its camera-plane point towards its image-plane
// point), |true radiance - stored value| <= R per channel: the acquisition bound reported by the
// radiance source plus the rounding to value_format. G estimates the interpolation error of the
// quadrilinear lookup in the 4-D cells around the sample (the largest deviation, over those cells,
// of the lookup at the cell centre from the source there). An error estimate for an arbitrary ray is
// the largest R + G over the 16 samples its lookup uses. R is a guarantee when the source's bound is;
// G is an estimate, not a guarantee. A depth is rounded to half precision (2^-11 of the box at most).
//
// Validation on load: magic, version, every required key and its type, resolutions, formats, slab
// geometry (non-degenerate, orthogonal edges, planes parallel and perpendicular to the axis), byte
// ranges (exact sizes, aligned, inside the blob, not overlapping), the file's length (truncation,
// trailing bytes), the CRC, finite, non-negative samples and depths in [0, 1] or -1. Any failure throws FormatError with a
// one-line reason.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lightfield/slab_geometry.hpp"

namespace lightfield {

inline constexpr const char* kFormatName = "shadebake-lightfield";
inline constexpr int kFormatVersion = 2;

enum class ValueFormat { Rgba16f, Rgba32f, Bc1Srgb, Bc3Srgb };
std::string to_string(ValueFormat format);
std::optional<ValueFormat> parse_value_format(const std::string& name);
bool is_block_compressed(ValueFormat format);
std::size_t value_texel_bytes(ValueFormat format);  // rgba16f and rgba32f only
inline constexpr std::size_t kErrorTexelBytes = 8;  // rg32f
inline constexpr std::size_t kDepthTexelBytes = 2;  // r16f
inline constexpr float kMissDepth = -1.0f;          // the depth of a ray that misses the mesh

struct SlabGrid;
// Bytes of one camera layer's region of each kind, as stored (and, values and depths, uploaded).
std::size_t value_layer_bytes(ValueFormat format, const SlabGrid& grid);
std::size_t error_layer_bytes(ValueFormat format, const SlabGrid& grid);
std::size_t depth_layer_bytes(ValueFormat format, const SlabGrid& grid);
// Bits per sample that the viewer holds on the GPU (values and depths): 80 or 144 uncompressed,
// 8 (BC1 + BC4) or 12 (BC3 + BC4) compressed.
std::size_t gpu_bits_per_sample(ValueFormat format);

// The nearest number representable in `format` (round to nearest even), as stored in the file.
float quantize_value(float x, ValueFormat format);
// The smallest float >= x (error bounds are rounded up when they are stored as float).
float round_up_to_float(double x);
// The depth of a hit at `point` on a slab of axis `axis`, as stored: the point's coordinate along
// the axis as a fraction of `bounds` (clamped to [0, 1]), rounded to half.
float depth_of(const Box3& bounds, int axis, const glm::dvec3& point);

// Samples per slab: Ns x Nt on the camera plane, Nu x Nv on the image plane.
struct SlabGrid {
  int ns = 2, nt = 2, nu = 2, nv = 2;
  std::size_t layers() const { return std::size_t(ns) * std::size_t(nt); }
  std::size_t layer_texels() const { return std::size_t(nu) * std::size_t(nv); }
  std::size_t samples() const { return layers() * layer_texels(); }
  // Index of sample (s_i, t_j, u_k, v_l) in a region.
  std::size_t index(int i, int j, int k, int l) const {
    return ((std::size_t(j) * ns + i) * nv + l) * std::size_t(nu) + k;
  }
  bool operator==(const SlabGrid&) const = default;
};

struct ErrorStats {
  std::uint64_t samples = 0;
  std::uint64_t covered = 0;  // samples with alpha > 0
  double acquisition_max = 0, acquisition_mean = 0;
  double interpolation_max = 0, interpolation_mean = 0;
  double total_max = 0;
};

struct SlabSamples {
  Slab geometry;
  std::vector<float> value;  // 4 per sample: RGBA, linear, premultiplied
  std::vector<float> error;  // 2 per sample: acquisition bound, interpolation estimate
  std::vector<float> depth;  // 1 per sample: depth_of its ray's first hit, or kMissDepth
  // Block-compressed light fields only: the blocks as stored (value and depth regions); `value`
  // and `depth` are then their decoding, and `error` holds each block's largest R and G at each
  // of its samples (compress_lightfield makes them so; the file keeps one pair per block).
  std::vector<std::byte> value_blocks, depth_blocks;

  float acquisition(std::size_t sample) const { return error[2 * sample]; }
  float interpolation(std::size_t sample) const { return error[2 * sample + 1]; }
};

// A light field in memory, values decoded to float (they are representable in value_format).
struct LightField {
  Box3 bounds;
  double camera_distance = 0;
  SlabGrid grid;
  ValueFormat value_format = ValueFormat::Rgba16f;
  std::vector<SlabSamples> slabs;
  nlohmann::json source = nlohmann::json::object();

  // Position of the slab with this id in `slabs`, or -1.
  int find_slab(SlabId id) const;
};

ErrorStats error_stats(const SlabSamples& slab);
ErrorStats error_stats(const LightField& field);

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ByteRange {
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
};

struct SlabHeader {
  Slab geometry;
  ByteRange value, error, depth;
  ErrorStats stats;
};

// The validated JSON header.
struct LightFieldHeader {
  Box3 bounds;
  double camera_distance = 0;
  SlabGrid grid;
  ValueFormat value_format = ValueFormat::Rgba16f;
  std::vector<SlabHeader> slabs;
  ErrorStats stats;
  std::uint64_t blob_size = 0;
  std::uint32_t blob_crc32 = 0;
  nlohmann::json source = nlohmann::json::object();
};

// A validated file: the header and the raw blob (what the viewer uploads without conversion).
struct LightFieldFile {
  LightFieldHeader header;
  std::vector<std::byte> blob;

  std::span<const std::byte> bytes(const ByteRange& range) const {
    return std::span<const std::byte>(blob).subspan(range.offset, range.size);
  }
};

// The bytes of a file holding `field`. Throws std::invalid_argument when the field is inconsistent
// (sizes, grid below 2, values not representable in value_format, negative or non-finite errors).
std::vector<std::byte> encode_lightfield(const LightField& field);
// Parses and validates file bytes; `name` prefixes error messages. Throws FormatError.
LightFieldFile parse_lightfield(std::span<const std::byte> file, const std::string& name);
// The samples of a validated file as floats. Throws FormatError on non-finite values or errors.
LightField decode_lightfield(const LightFieldFile& file, const std::string& name);

// Writes atomically: a temporary file beside `path`, then rename; an existing file at `path` stays
// untouched when anything fails. Throws std::invalid_argument (bad field) or std::runtime_error (io).
void save_lightfield(const std::filesystem::path& path, const LightField& field);
// Reads and validates. Throws FormatError ("<path>: <reason>").
LightFieldFile read_lightfield_file(const std::filesystem::path& path);
LightField load_lightfield(const std::filesystem::path& path);

}  // namespace lightfield
