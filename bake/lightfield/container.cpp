#include "lightfield/container.hpp"

#include "lightfield/block_compression.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include <Imath/half.h>
#include <glm/geometric.hpp>
#include <unistd.h>
#include <zlib.h>

namespace lightfield {

static_assert(std::endian::native == std::endian::little, "the container is written in host byte order");

namespace {

using nlohmann::json;

constexpr char kMagic[8] = {'S', 'B', 'L', 'F', 'I', 'E', 'L', 'D'};
constexpr std::size_t kPreambleBytes = 16;
constexpr std::size_t kBlobAlignment = 64;
constexpr std::uint64_t kMaxHeaderBytes = 64ull << 20;
constexpr int kMaxResolution = 1 << 16;
constexpr std::uint64_t kMaxSamplesPerSlab = 1ull << 36;

std::uint64_t align_up(std::uint64_t x, std::uint64_t a) { return (x + a - 1) / a * a; }

std::string error_format_of(ValueFormat f) { return is_block_compressed(f) ? "rg32f_block4" : "rg32f"; }
std::string depth_format_of(ValueFormat f) { return is_block_compressed(f) ? "bc4" : "r16f"; }

std::uint32_t crc32_of(std::span<const std::byte> data) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* p = reinterpret_cast<const Bytef*>(data.data());
  std::size_t left = data.size();
  while (left > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
    crc = crc32(crc, p, chunk);
    p += chunk;
    left -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

json to_json(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

json to_json(const ErrorStats& s) {
  return json{{"samples", s.samples},
              {"covered", s.covered},
              {"acquisition_bound", {{"max", s.acquisition_max}, {"mean", s.acquisition_mean}}},
              {"interpolation_estimate", {{"max", s.interpolation_max}, {"mean", s.interpolation_mean}}},
              {"total_max", s.total_max}};
}

// ---- Reading the header: every accessor names the key it looked for in its message. ----

[[noreturn]] void fail(const std::string& what) { throw FormatError(what); }

const json& member(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) fail(where + " is not a JSON object");
  const auto it = object.find(key);
  if (it == object.end()) fail(where + ": missing key \"" + key + "\"");
  return *it;
}

std::string path_of(const std::string& where, const char* key) {
  return where.empty() ? std::string(key) : where + "." + key;
}

std::uint64_t get_u64(const json& object, const char* key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    fail(path_of(where, key) + " must be a non-negative integer");
  return v.get<std::uint64_t>();
}

double get_number(const json& object, const char* key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_number()) fail(path_of(where, key) + " must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(path_of(where, key) + " must be finite");
  return x;
}

std::string get_string(const json& object, const char* key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_string()) fail(path_of(where, key) + " must be a string");
  return v.get<std::string>();
}

glm::dvec3 get_vec3(const json& object, const char* key, const std::string& where) {
  const json& v = member(object, key, where);
  if (!v.is_array() || v.size() != 3) fail(path_of(where, key) + " must be an array of 3 numbers");
  glm::dvec3 r;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      fail(path_of(where, key) + " must be an array of 3 finite numbers");
    r[i] = v[i].get<double>();
  }
  return r;
}

std::array<int, 2> get_resolution(const json& object, const char* key) {
  const json& v = member(object, key, "header");
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
    fail(std::string(key) + " must be an array of 2 integers");
  std::array<int, 2> r{};
  for (int i = 0; i < 2; ++i) {
    const auto x = v[i].get<std::int64_t>();
    if (x < 2 || x > kMaxResolution)
      fail(std::string(key) + " [" + std::to_string(v[0].get<std::int64_t>()) + ", " +
           std::to_string(v[1].get<std::int64_t>()) + "] out of range (each must lie in 2.." +
           std::to_string(kMaxResolution) + ")");
    r[i] = static_cast<int>(x);
  }
  return r;
}

ErrorStats get_stats(const json& object, const std::string& where) {
  const json& s = member(object, "stats", where);
  const std::string w = path_of(where, "stats");
  ErrorStats r;
  r.samples = get_u64(s, "samples", w);
  r.covered = get_u64(s, "covered", w);
  const json& a = member(s, "acquisition_bound", w);
  r.acquisition_max = get_number(a, "max", w + ".acquisition_bound");
  r.acquisition_mean = get_number(a, "mean", w + ".acquisition_bound");
  const json& i = member(s, "interpolation_estimate", w);
  r.interpolation_max = get_number(i, "max", w + ".interpolation_estimate");
  r.interpolation_mean = get_number(i, "mean", w + ".interpolation_estimate");
  r.total_max = get_number(s, "total_max", w);
  return r;
}

ByteRange get_range(const json& object, const char* key, const std::string& where) {
  const json& r = member(object, key, where);
  const std::string w = path_of(where, key);
  return ByteRange{get_u64(r, "offset", w), get_u64(r, "size", w)};
}

PlaneRect get_plane(const json& object, const char* key, const char* edge_a, const char* edge_b,
                    const std::string& where) {
  const json& p = member(object, key, where);
  const std::string w = path_of(where, key);
  return PlaneRect{get_vec3(p, "origin", w), get_vec3(p, edge_a, w), get_vec3(p, edge_b, w)};
}

// Both planes perpendicular to the slab's axis, edges orthogonal and not degenerate, the camera plane
// on the slab's side of the image plane.
void check_slab_geometry(const Slab& slab, const std::string& where) {
  constexpr double kTolerance = 1e-9;
  for (const auto* plane : {&slab.camera, &slab.image}) {
    const char* name = plane == &slab.camera ? "camera_plane" : "image_plane";
    const double la = glm::length(plane->edge_a), lb = glm::length(plane->edge_b);
    if (!(la > 0.0) || !(lb > 0.0)) fail(where + "." + name + " has a zero-length edge");
    if (std::abs(glm::dot(plane->edge_a, plane->edge_b)) > kTolerance * la * lb)
      fail(where + "." + name + " edges are not orthogonal");
    const glm::dvec3 n = plane->normal();
    if (std::abs(std::abs(n[slab.id.axis]) - 1.0) > kTolerance)
      fail(where + "." + name + " is not perpendicular to the slab's axis");
  }
  const double side = (slab.camera.origin - slab.image.origin)[slab.id.axis] * slab.id.sign;
  if (!(side > 0.0)) fail(where + ": the camera plane does not lie on the slab's side of the image plane");
}

LightFieldHeader parse_header(const json& h) {
  if (!h.is_object()) fail("header is not a JSON object");
  const std::string format = get_string(h, "format", "header");
  if (format != kFormatName) fail("format is \"" + format + "\", expected \"" + kFormatName + "\"");
  const json& version = member(h, "version", "header");
  if (!version.is_number_integer()) fail("version must be an integer");
  if (version.get<std::int64_t>() != kFormatVersion)
    fail("unsupported version " + std::to_string(version.get<std::int64_t>()) + " (this build reads version " +
         std::to_string(kFormatVersion) + ")");

  LightFieldHeader header;
  const json& bounds = member(h, "bounds", "header");
  header.bounds.min = get_vec3(bounds, "min", "bounds");
  header.bounds.max = get_vec3(bounds, "max", "bounds");
  if (!header.bounds.valid()) fail("bounds: min exceeds max");
  header.camera_distance = get_number(h, "camera_distance", "");
  if (!(header.camera_distance > 0.0)) fail("camera_distance must be positive");
  const auto cam = get_resolution(h, "camera_resolution");
  const auto img = get_resolution(h, "image_resolution");
  header.grid = SlabGrid{cam[0], cam[1], img[0], img[1]};
  if (header.grid.samples() > kMaxSamplesPerSlab) fail("resolutions give too many samples per slab");
  if (get_string(h, "sample_grid", "header") != "nodes") fail("sample_grid must be \"nodes\"");
  if (get_string(h, "layer_order", "header") != "t_major") fail("layer_order must be \"t_major\"");
  const std::string value_format = get_string(h, "value_format", "header");
  const auto vf = parse_value_format(value_format);
  if (!vf) fail("unknown value_format \"" + value_format + "\" (expected rgba16f, rgba32f, bc1_srgb or bc3_srgb)");
  header.value_format = *vf;
  const bool blocks = is_block_compressed(header.value_format);
  if (blocks && (header.grid.nu % 4 != 0 || header.grid.nv % 4 != 0))
    fail("image_resolution must be a multiple of 4 for " + value_format);
  const std::string error_format = get_string(h, "error_format", "header");
  if (error_format != error_format_of(header.value_format))
    fail("unknown error_format \"" + error_format + "\" (expected " + error_format_of(header.value_format) + " with " +
         value_format + ")");
  const std::string depth_format = get_string(h, "depth_format", "header");
  if (depth_format != depth_format_of(header.value_format))
    fail("unknown depth_format \"" + depth_format + "\" (expected " + depth_format_of(header.value_format) + " with " +
         value_format + ")");

  const json& blob = member(h, "blob", "header");
  header.blob_size = get_u64(blob, "size", "blob");
  const std::uint64_t crc = get_u64(blob, "crc32", "blob");
  if (crc > 0xffffffffull) fail("blob.crc32 is not a 32-bit value");
  header.blob_crc32 = static_cast<std::uint32_t>(crc);
  header.stats = get_stats(h, "");
  if (const auto it = h.find("source"); it != h.end()) header.source = *it;

  const json& slabs = member(h, "slabs", "header");
  if (!slabs.is_array() || slabs.empty() || slabs.size() > 6) fail("slabs must be an array of 1 to 6 slabs");
  const std::uint64_t layers = header.grid.layers();
  const std::uint64_t value_bytes = layers * value_layer_bytes(header.value_format, header.grid);
  const std::uint64_t error_bytes = layers * error_layer_bytes(header.value_format, header.grid);
  const std::uint64_t depth_bytes = layers * depth_layer_bytes(header.value_format, header.grid);
  const std::uint64_t value_unit =
      blocks ? value_block_bytes(header.value_format) : value_texel_bytes(header.value_format);
  const std::uint64_t depth_unit = blocks ? kDepthBlockBytes : kDepthTexelBytes;
  std::vector<std::pair<ByteRange, std::string>> ranges;
  for (std::size_t i = 0; i < slabs.size(); ++i) {
    const std::string where = "slabs[" + std::to_string(i) + "]";
    const json& s = slabs[i];
    SlabHeader slab;
    const std::uint64_t axis = get_u64(s, "axis", where);
    if (axis > 2) fail(where + ".axis must be 0, 1 or 2");
    const json& sign = member(s, "sign", where);
    if (!sign.is_number_integer() || (sign.get<std::int64_t>() != 1 && sign.get<std::int64_t>() != -1))
      fail(where + ".sign must be 1 or -1");
    slab.geometry.id = SlabId{int(axis), int(sign.get<std::int64_t>())};
    const std::string name = get_string(s, "name", where);
    if (name != slab_name(slab.geometry.id))
      fail(where + ".name \"" + name + "\" does not match its axis and sign (" + slab_name(slab.geometry.id) + ")");
    for (const SlabHeader& other : header.slabs)
      if (other.geometry.id == slab.geometry.id) fail(where + ": slab " + name + " appears twice");
    slab.geometry.camera = get_plane(s, "camera_plane", "edge_s", "edge_t", where);
    slab.geometry.image = get_plane(s, "image_plane", "edge_u", "edge_v", where);
    check_slab_geometry(slab.geometry, where);
    slab.value = get_range(s, "value", where);
    slab.error = get_range(s, "error", where);
    slab.depth = get_range(s, "depth", where);
    if (slab.value.size != value_bytes)
      fail(where + ".value.size is " + std::to_string(slab.value.size) + ", the resolutions need " +
           std::to_string(value_bytes));
    if (slab.error.size != error_bytes)
      fail(where + ".error.size is " + std::to_string(slab.error.size) + ", the resolutions need " +
           std::to_string(error_bytes));
    if (slab.depth.size != depth_bytes)
      fail(where + ".depth.size is " + std::to_string(slab.depth.size) + ", the resolutions need " +
           std::to_string(depth_bytes));
    if (slab.value.offset % value_unit != 0) fail(where + ".value.offset is not a multiple of the texel size");
    if (slab.error.offset % kErrorTexelBytes != 0) fail(where + ".error.offset is not a multiple of the texel size");
    if (slab.depth.offset % depth_unit != 0) fail(where + ".depth.offset is not a multiple of the texel size");
    for (const auto& [range, label] : {std::pair{slab.value, where + ".value"}, std::pair{slab.error, where + ".error"},
                                       std::pair{slab.depth, where + ".depth"}}) {
      if (range.offset > header.blob_size || range.size > header.blob_size - range.offset)
        fail(label + " [" + std::to_string(range.offset) + ", +" + std::to_string(range.size) +
             ") lies outside the blob of " + std::to_string(header.blob_size) + " bytes");
      ranges.emplace_back(range, label);
    }
    slab.stats = get_stats(s, where);
    header.slabs.push_back(slab);
  }
  std::sort(ranges.begin(), ranges.end(), [](const auto& a, const auto& b) { return a.first.offset < b.first.offset; });
  for (std::size_t i = 1; i < ranges.size(); ++i)
    if (ranges[i - 1].first.offset + ranges[i - 1].first.size > ranges[i].first.offset)
      fail(ranges[i - 1].second + " overlaps " + ranges[i].second);
  return header;
}

}  // namespace

std::string to_string(ValueFormat format) {
  switch (format) {
    case ValueFormat::Rgba16f:
      return "rgba16f";
    case ValueFormat::Rgba32f:
      return "rgba32f";
    case ValueFormat::Bc1Srgb:
      return "bc1_srgb";
    case ValueFormat::Bc3Srgb:
      return "bc3_srgb";
  }
  return "?";
}

std::optional<ValueFormat> parse_value_format(const std::string& name) {
  for (const ValueFormat f : {ValueFormat::Rgba16f, ValueFormat::Rgba32f, ValueFormat::Bc1Srgb, ValueFormat::Bc3Srgb})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

bool is_block_compressed(ValueFormat format) {
  return format == ValueFormat::Bc1Srgb || format == ValueFormat::Bc3Srgb;
}

std::size_t value_texel_bytes(ValueFormat format) { return format == ValueFormat::Rgba16f ? 8 : 16; }

std::size_t value_layer_bytes(ValueFormat format, const SlabGrid& g) {
  if (is_block_compressed(format)) return g.layer_texels() / kBlockTexels * value_block_bytes(format);
  return g.layer_texels() * value_texel_bytes(format);
}
std::size_t error_layer_bytes(ValueFormat format, const SlabGrid& g) {
  return (is_block_compressed(format) ? g.layer_texels() / kBlockTexels : g.layer_texels()) * kErrorTexelBytes;
}
std::size_t depth_layer_bytes(ValueFormat format, const SlabGrid& g) {
  if (is_block_compressed(format)) return g.layer_texels() / kBlockTexels * kDepthBlockBytes;
  return g.layer_texels() * kDepthTexelBytes;
}
std::size_t gpu_bits_per_sample(ValueFormat format) {
  const std::size_t depth_bits =
      is_block_compressed(format) ? 8 * kDepthBlockBytes / kBlockTexels : 8 * kDepthTexelBytes;
  const std::size_t value_bits =
      is_block_compressed(format) ? 8 * value_block_bytes(format) / kBlockTexels : 8 * value_texel_bytes(format);
  return value_bits + depth_bits;
}

float quantize_value(float x, ValueFormat format) {
  if (format == ValueFormat::Rgba32f) return x;
  return imath_half_to_float(imath_float_to_half(x));
}

float round_up_to_float(double x) {
  float f = static_cast<float>(x);
  if (double(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

float depth_of(const Box3& bounds, int axis, const glm::dvec3& point) {
  const double extent = bounds.max[axis] - bounds.min[axis];
  const double d = extent > 0.0 ? (point[axis] - bounds.min[axis]) / extent : 0.0;
  return imath_half_to_float(imath_float_to_half(float(std::clamp(d, 0.0, 1.0))));
}

namespace {

bool valid_depth(float d) {
  return d == kMissDepth || (d >= 0.0f && d <= 1.0f && imath_half_to_float(imath_float_to_half(d)) == d);
}

}  // namespace

int LightField::find_slab(SlabId id) const {
  for (std::size_t i = 0; i < slabs.size(); ++i)
    if (slabs[i].geometry.id == id) return static_cast<int>(i);
  return -1;
}

ErrorStats error_stats(const SlabSamples& slab) {
  ErrorStats s;
  s.samples = slab.error.size() / 2;
  double acq_sum = 0, interp_sum = 0;
  for (std::size_t i = 0; i < s.samples; ++i) {
    const double a = slab.acquisition(i), g = slab.interpolation(i);
    s.acquisition_max = std::max(s.acquisition_max, a);
    s.interpolation_max = std::max(s.interpolation_max, g);
    s.total_max = std::max(s.total_max, a + g);
    acq_sum += a;
    interp_sum += g;
    if (4 * i + 3 < slab.value.size() && slab.value[4 * i + 3] > 0.0f) ++s.covered;
  }
  if (s.samples > 0) {
    s.acquisition_mean = acq_sum / double(s.samples);
    s.interpolation_mean = interp_sum / double(s.samples);
  }
  return s;
}

ErrorStats error_stats(const LightField& field) {
  ErrorStats total;
  double acq_sum = 0, interp_sum = 0;
  for (const SlabSamples& slab : field.slabs) {
    const ErrorStats s = error_stats(slab);
    total.samples += s.samples;
    total.covered += s.covered;
    total.acquisition_max = std::max(total.acquisition_max, s.acquisition_max);
    total.interpolation_max = std::max(total.interpolation_max, s.interpolation_max);
    total.total_max = std::max(total.total_max, s.total_max);
    acq_sum += s.acquisition_mean * double(s.samples);
    interp_sum += s.interpolation_mean * double(s.samples);
  }
  if (total.samples > 0) {
    total.acquisition_mean = acq_sum / double(total.samples);
    total.interpolation_mean = interp_sum / double(total.samples);
  }
  return total;
}

std::vector<std::byte> encode_lightfield(const LightField& field) {
  const SlabGrid& g = field.grid;
  if (g.ns < 2 || g.nt < 2 || g.nu < 2 || g.nv < 2 || g.ns > kMaxResolution || g.nt > kMaxResolution ||
      g.nu > kMaxResolution || g.nv > kMaxResolution)
    throw std::invalid_argument("light field: every resolution must lie in 2.." + std::to_string(kMaxResolution));
  if (field.slabs.empty() || field.slabs.size() > 6) throw std::invalid_argument("light field: needs 1 to 6 slabs");
  if (!field.bounds.valid() || !(field.camera_distance > 0.0) || !std::isfinite(field.camera_distance))
    throw std::invalid_argument("light field: invalid bounds or camera distance");
  const std::size_t n = g.samples();
  const bool blocks = is_block_compressed(field.value_format);
  if (blocks && (g.nu % kBlockSide != 0 || g.nv % kBlockSide != 0))
    throw std::invalid_argument("light field: " + to_string(field.value_format) +
                                " needs image resolutions that are multiples of 4");
  const std::size_t value_bytes = g.layers() * value_layer_bytes(field.value_format, g);
  const std::size_t error_bytes = g.layers() * error_layer_bytes(field.value_format, g);
  const std::size_t depth_bytes = g.layers() * depth_layer_bytes(field.value_format, g);
  for (const SlabSamples& slab : field.slabs) {
    const std::string name = "light field slab " + slab_name(slab.geometry.id);
    if (slab.value.size() != 4 * n || slab.error.size() != 2 * n || slab.depth.size() != n)
      throw std::invalid_argument(name + ": sample arrays do not match the resolutions");
    if (blocks) {
      if (slab.value_blocks.size() != value_bytes || slab.depth_blocks.size() != depth_bytes)
        throw std::invalid_argument(name +
                                    ": the blocks do not match the resolutions "
                                    "(compress_lightfield first)");
    } else {
      for (float d : slab.depth)
        if (!valid_depth(d))
          throw std::invalid_argument(name + ": a depth is neither -1 nor a half in [0, 1] (depth_of first)");
      for (float x : slab.value)
        if (!std::isfinite(x) || quantize_value(x, field.value_format) != x)
          throw std::invalid_argument(name + ": a value is not finite or not representable in " +
                                      to_string(field.value_format) + " (quantize_value first)");
    }
    for (float e : slab.error)
      if (!std::isfinite(e) || e < 0.0f)
        throw std::invalid_argument(name + ": an error bound is negative or not finite");
    if (field.find_slab(slab.geometry.id) != &slab - field.slabs.data())
      throw std::invalid_argument(name + " appears twice");
    try {
      check_slab_geometry(slab.geometry, name);
    } catch (const FormatError& e) {
      throw std::invalid_argument(e.what());
    }
  }

  // The blob: every value region, then every error region, then every depth region, back to back.
  const std::size_t slab_count = field.slabs.size();
  std::vector<std::byte> blob(slab_count * (value_bytes + error_bytes + depth_bytes));
  json slabs = json::array();
  for (std::size_t si = 0; si < slab_count; ++si) {
    const SlabSamples& slab = field.slabs[si];
    const std::size_t value_offset = si * value_bytes;
    const std::size_t error_offset = slab_count * value_bytes + si * error_bytes;
    const std::size_t depth_offset = slab_count * (value_bytes + error_bytes) + si * depth_bytes;
    std::byte* out = blob.data() + value_offset;
    if (blocks) {
      std::memcpy(out, slab.value_blocks.data(), value_bytes);
      std::memcpy(blob.data() + depth_offset, slab.depth_blocks.data(), depth_bytes);
      // One (R, G) pair per block: the largest of its samples.
      std::vector<float> block_error(error_bytes / sizeof(float), 0.0f);
      for (std::size_t b = 0; b < blocks_per_slab(g); ++b) {
        std::size_t index[kBlockTexels];
        block_samples(g, b, index);
        for (const std::size_t i : index) {
          block_error[2 * b] = std::max(block_error[2 * b], slab.error[2 * i]);
          block_error[2 * b + 1] = std::max(block_error[2 * b + 1], slab.error[2 * i + 1]);
        }
      }
      std::memcpy(blob.data() + error_offset, block_error.data(), error_bytes);
    } else {
      if (field.value_format == ValueFormat::Rgba16f) {
        for (std::size_t i = 0; i < slab.value.size(); ++i) {
          const std::uint16_t h = imath_float_to_half(slab.value[i]);
          std::memcpy(out + 2 * i, &h, 2);
        }
      } else {
        std::memcpy(out, slab.value.data(), value_bytes);
      }
      std::memcpy(blob.data() + error_offset, slab.error.data(), error_bytes);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint16_t h = imath_float_to_half(slab.depth[i]);
        std::memcpy(blob.data() + depth_offset + 2 * i, &h, 2);
      }
    }
    const Slab& geo = slab.geometry;
    slabs.push_back(json{{"name", slab_name(geo.id)},
                         {"axis", geo.id.axis},
                         {"sign", geo.id.sign},
                         {"camera_plane",
                          {{"origin", to_json(geo.camera.origin)},
                           {"edge_s", to_json(geo.camera.edge_a)},
                           {"edge_t", to_json(geo.camera.edge_b)}}},
                         {"image_plane",
                          {{"origin", to_json(geo.image.origin)},
                           {"edge_u", to_json(geo.image.edge_a)},
                           {"edge_v", to_json(geo.image.edge_b)}}},
                         {"value", {{"offset", value_offset}, {"size", value_bytes}}},
                         {"error", {{"offset", error_offset}, {"size", error_bytes}}},
                         {"depth", {{"offset", depth_offset}, {"size", depth_bytes}}},
                         {"stats", to_json(error_stats(slab))}});
  }

  const json header{{"format", kFormatName},
                    {"version", kFormatVersion},
                    {"bounds", {{"min", to_json(field.bounds.min)}, {"max", to_json(field.bounds.max)}}},
                    {"camera_distance", field.camera_distance},
                    {"camera_resolution", {g.ns, g.nt}},
                    {"image_resolution", {g.nu, g.nv}},
                    {"sample_grid", "nodes"},
                    {"layer_order", "t_major"},
                    {"value_format", to_string(field.value_format)},
                    {"error_format", error_format_of(field.value_format)},
                    {"depth_format", depth_format_of(field.value_format)},
                    {"slabs", slabs},
                    {"blob", {{"size", blob.size()}, {"crc32", crc32_of(blob)}}},
                    {"stats", to_json(error_stats(field))},
                    {"source", field.source}};
  const std::string text = header.dump(1);
  const std::uint64_t text_bytes = text.size();
  const std::uint64_t blob_start = align_up(kPreambleBytes + text_bytes, kBlobAlignment);

  std::vector<std::byte> file(blob_start + blob.size(), std::byte{0});
  std::memcpy(file.data(), kMagic, 8);
  std::memcpy(file.data() + 8, &text_bytes, 8);
  std::memcpy(file.data() + kPreambleBytes, text.data(), text.size());
  std::memcpy(file.data() + blob_start, blob.data(), blob.size());
  return file;
}

LightFieldFile parse_lightfield(std::span<const std::byte> file, const std::string& name) {
  try {
    if (file.size() < kPreambleBytes)
      fail("truncated: " + std::to_string(file.size()) + " bytes, shorter than the " + std::to_string(kPreambleBytes) +
           "-byte preamble");
    if (std::memcmp(file.data(), kMagic, 8) != 0) fail("not a shadebake light field (bad magic)");
    std::uint64_t text_bytes = 0;
    std::memcpy(&text_bytes, file.data() + 8, 8);
    if (text_bytes == 0 || text_bytes > kMaxHeaderBytes)
      fail("implausible header length " + std::to_string(text_bytes));
    if (text_bytes > file.size() - kPreambleBytes)
      fail("truncated: the header needs " + std::to_string(text_bytes) + " bytes, the file has " +
           std::to_string(file.size() - kPreambleBytes) + " after the preamble");
    const auto* text = reinterpret_cast<const char*>(file.data() + kPreambleBytes);
    const json h = json::parse(text, text + text_bytes, nullptr, /*allow_exceptions=*/false);
    if (h.is_discarded()) fail("header is not valid JSON");

    LightFieldFile result;
    result.header = parse_header(h);
    const std::uint64_t blob_start = align_up(kPreambleBytes + text_bytes, kBlobAlignment);
    const std::uint64_t available = file.size() >= blob_start ? file.size() - blob_start : 0;
    if (available < result.header.blob_size)
      fail("truncated: the blob needs " + std::to_string(result.header.blob_size) + " bytes, the file has " +
           std::to_string(available));
    if (available > result.header.blob_size)
      fail(std::to_string(available - result.header.blob_size) + " unexpected bytes after the blob");
    for (std::uint64_t i = kPreambleBytes + text_bytes; i < blob_start; ++i)
      if (file[i] != std::byte{0}) fail("non-zero padding between header and blob");
    const auto blob = file.subspan(blob_start);
    if (crc32_of(blob) != result.header.blob_crc32) fail("blob checksum mismatch (the data is corrupted)");
    result.blob.assign(blob.begin(), blob.end());
    return result;
  } catch (const FormatError& e) {
    throw FormatError(name + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(name + ": malformed header (" + e.what() + ")");
  }
}

namespace {

// decode_lightfield's part for block-compressed slabs: the blocks kept, decoded into the samples,
// each block's error pair repeated at its samples.
void decode_blocks(const LightFieldFile& file, const SlabHeader& sh, ValueFormat format, const SlabGrid& g,
                   const std::string& where, SlabSamples& slab) {
  const auto values = file.bytes(sh.value), depths = file.bytes(sh.depth), errors = file.bytes(sh.error);
  slab.value_blocks.assign(values.begin(), values.end());
  slab.depth_blocks.assign(depths.begin(), depths.end());
  std::vector<float> block_error(errors.size() / sizeof(float));
  std::memcpy(block_error.data(), errors.data(), errors.size());
  for (std::size_t b = 0; b < block_error.size(); ++b)
    if (!std::isfinite(block_error[b]) || block_error[b] < 0.0f)
      throw FormatError(where + ": block " + std::to_string(b / 2) + " has a negative or non-finite error bound");
  const std::size_t vb = value_block_bytes(format);
  for (std::size_t b = 0; b < values.size() / vb; ++b) {
    float rgba[kBlockTexels][4], depth[kBlockTexels];
    decode_value_block(values.data() + b * vb, format, rgba);
    decode_depth_block(depths.data() + b * kDepthBlockBytes, depth);
    std::size_t index[kBlockTexels];
    block_samples(g, b, index);
    for (int t = 0; t < kBlockTexels; ++t) {
      const std::size_t i = index[t];
      for (int c = 0; c < 4; ++c) slab.value[4 * i + c] = rgba[t][c];
      slab.depth[i] = depth[t];
      slab.error[2 * i] = block_error[2 * b];
      slab.error[2 * i + 1] = block_error[2 * b + 1];
    }
  }
}

}  // namespace

LightField decode_lightfield(const LightFieldFile& file, const std::string& name) {
  const LightFieldHeader& h = file.header;
  LightField field;
  field.bounds = h.bounds;
  field.camera_distance = h.camera_distance;
  field.grid = h.grid;
  field.value_format = h.value_format;
  field.source = h.source;
  const std::size_t n = h.grid.samples();
  for (const SlabHeader& sh : h.slabs) {
    const std::string where = name + ": slab " + slab_name(sh.geometry.id);
    SlabSamples slab;
    slab.geometry = sh.geometry;
    slab.value.resize(4 * n);
    slab.error.resize(2 * n);
    slab.depth.resize(n);
    const auto values = file.bytes(sh.value);
    if (is_block_compressed(h.value_format)) {
      decode_blocks(file, sh, h.value_format, h.grid, where, slab);
      field.slabs.push_back(std::move(slab));
      continue;
    }
    if (h.value_format == ValueFormat::Rgba16f) {
      for (std::size_t i = 0; i < 4 * n; ++i) {
        std::uint16_t bits;
        std::memcpy(&bits, values.data() + 2 * i, 2);
        slab.value[i] = imath_half_to_float(bits);
      }
    } else {
      std::memcpy(slab.value.data(), values.data(), values.size());
    }
    const auto errors = file.bytes(sh.error);
    std::memcpy(slab.error.data(), errors.data(), errors.size());
    for (std::size_t i = 0; i < 4 * n; ++i)
      if (!std::isfinite(slab.value[i]))
        throw FormatError(where + ": sample " + std::to_string(i / 4) + " has a non-finite value");
    for (std::size_t i = 0; i < 2 * n; ++i)
      if (!std::isfinite(slab.error[i]) || slab.error[i] < 0.0f)
        throw FormatError(where + ": sample " + std::to_string(i / 2) + " has a negative or non-finite error bound");
    const auto depths = file.bytes(sh.depth);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint16_t bits;
      std::memcpy(&bits, depths.data() + 2 * i, 2);
      slab.depth[i] = imath_half_to_float(bits);
      if (!valid_depth(slab.depth[i]))
        throw FormatError(where + ": sample " + std::to_string(i) + " has a depth that is neither -1 nor in [0, 1]");
    }
    field.slabs.push_back(std::move(slab));
  }
  return field;
}

void save_lightfield(const std::filesystem::path& path, const LightField& field) {
  const std::vector<std::byte> bytes = encode_lightfield(field);
  // Same folder as the target so that the rename stays on one file system (and is atomic).
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw std::runtime_error(temp.string() + ": cannot create (" + std::strerror(errno) + ")");
  const bool written =
      std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::filesystem::remove(temp);
    throw std::runtime_error(temp.string() + ": write failed (" + std::strerror(write_errno) + ")");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp);
    throw std::runtime_error(path.string() + ": cannot replace (" + ec.message() + ")");
  }
}

LightFieldFile read_lightfield_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path.string() + ": cannot open");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw FormatError(path.string() + ": cannot read its size (" + ec.message() + ")");
  std::vector<std::byte> bytes(size);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw FormatError(path.string() + ": read failed");
  return parse_lightfield(bytes, path.string());
}

LightField load_lightfield(const std::filesystem::path& path) {
  return decode_lightfield(read_lightfield_file(path), path.string());
}

}  // namespace lightfield
