// The light-field container: round trips, the documented byte layout, atomic writes, and rejection
// of wrong versions, inconsistent sizes and offsets, truncated files and garbage with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <Imath/half.h>
#include <zlib.h>

#include "lightfield/container.hpp"
#include "test_folder.hpp"

namespace lightfield {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path temp_dir() { return test_support::test_folder(); }

// A small field with random (quantized) samples on two slabs.
LightField make_field(ValueFormat format, std::uint64_t seed = 1) {
  LightField f;
  f.bounds = Box3{{-1, -1, -1}, {1, 2, 1}};
  f.camera_distance = 4.0;
  f.grid = SlabGrid{3, 2, 5, 4};
  f.value_format = format;
  f.source = json{{"shader", "test"}, {"seed", seed}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  const auto slabs = default_slabs(f.bounds, f.camera_distance);
  for (SlabId id : {SlabId{2, 1}, SlabId{0, -1}}) {
    SlabSamples s;
    s.geometry = slabs[default_slab_index(id)];
    for (std::size_t i = 0; i < f.grid.samples(); ++i) {
      for (int c = 0; c < 4; ++c) s.value.push_back(quantize_value(uni(rng), format));
      s.error.push_back(uni(rng) * 0.01f);
      s.error.push_back(uni(rng) * 0.1f);
      s.depth.push_back(i % 5 == 0 ? kMissDepth
                                   : depth_of(f.bounds, s.geometry.id.axis, glm::dvec3(uni(rng) * 3.0f - 1.0f)));
    }
    f.slabs.push_back(std::move(s));
  }
  return f;
}

std::vector<std::byte> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<char> c((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> b(c.size());
  std::memcpy(b.data(), c.data(), c.size());
  return b;
}

// The file split into its JSON header and blob, and put back together: an independent reading of
// the layout documented in container.hpp, used to make corrupted files.
struct Parts {
  json header;
  std::vector<std::byte> blob;
};

Parts split(const std::vector<std::byte>& file) {
  std::uint64_t n = 0;
  std::memcpy(&n, file.data() + 8, 8);
  Parts p;
  p.header =
      json::parse(reinterpret_cast<const char*>(file.data() + 16), reinterpret_cast<const char*>(file.data() + 16 + n));
  const std::size_t blob_start = (16 + n + 63) / 64 * 64;
  p.blob.assign(file.begin() + static_cast<std::ptrdiff_t>(blob_start), file.end());
  return p;
}

std::uint32_t crc_of(const std::vector<std::byte>& blob) {
  return static_cast<std::uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(blob.data()), uInt(blob.size())));
}

std::vector<std::byte> join(const Parts& p, bool fix_crc = true) {
  json h = p.header;
  if (fix_crc && h.is_object() && h.contains("blob") && h["blob"].is_object()) h["blob"]["crc32"] = crc_of(p.blob);
  const std::string text = h.dump();
  const std::uint64_t n = text.size();
  const std::size_t blob_start = (16 + n + 63) / 64 * 64;
  std::vector<std::byte> file(blob_start + p.blob.size(), std::byte{0});
  std::memcpy(file.data(), "SBLFIELD", 8);
  std::memcpy(file.data() + 8, &n, 8);
  std::memcpy(file.data() + 16, text.data(), n);
  std::memcpy(file.data() + blob_start, p.blob.data(), p.blob.size());
  return file;
}

// Parsing `bytes` fails with a FormatError whose message contains `expected`.
void expect_rejected(const std::vector<std::byte>& bytes, const std::string& expected) {
  try {
    decode_lightfield(parse_lightfield(bytes, "bad.sblf"), "bad.sblf");
    ADD_FAILURE() << "accepted; expected an error containing \"" << expected << "\"";
  } catch (const FormatError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(expected), std::string::npos) << "message: " << what;
    EXPECT_EQ(what.rfind("bad.sblf: ", 0), 0u) << "message: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
  }
}

void expect_equal(const LightField& a, const LightField& b) {
  EXPECT_EQ(a.grid, b.grid);
  EXPECT_EQ(a.value_format, b.value_format);
  EXPECT_EQ(a.bounds.min, b.bounds.min);
  EXPECT_EQ(a.bounds.max, b.bounds.max);
  EXPECT_EQ(a.camera_distance, b.camera_distance);
  EXPECT_EQ(a.source, b.source);
  ASSERT_EQ(a.slabs.size(), b.slabs.size());
  for (std::size_t i = 0; i < a.slabs.size(); ++i) {
    EXPECT_EQ(a.slabs[i].geometry.id, b.slabs[i].geometry.id);
    EXPECT_EQ(a.slabs[i].geometry.camera.origin, b.slabs[i].geometry.camera.origin);
    EXPECT_EQ(a.slabs[i].geometry.camera.edge_a, b.slabs[i].geometry.camera.edge_a);
    EXPECT_EQ(a.slabs[i].geometry.image.edge_b, b.slabs[i].geometry.image.edge_b);
    EXPECT_EQ(a.slabs[i].value, b.slabs[i].value);
    EXPECT_EQ(a.slabs[i].error, b.slabs[i].error);
    EXPECT_EQ(a.slabs[i].depth, b.slabs[i].depth);
  }
}

TEST(LightFieldContainer, RoundTripsBothValueFormats) {
  const fs::path dir = temp_dir();
  for (ValueFormat format : {ValueFormat::Rgba16f, ValueFormat::Rgba32f}) {
    const LightField field = make_field(format);
    const fs::path path = dir / ("field-" + to_string(format) + ".sblf");
    save_lightfield(path, field);
    expect_equal(field, load_lightfield(path));
    const std::size_t texel = format == ValueFormat::Rgba16f ? 8 : 16;
    const LightFieldFile file = read_lightfield_file(path);
    EXPECT_EQ(file.header.slabs[0].value.size, field.grid.samples() * texel);
    EXPECT_EQ(file.header.stats.samples, 2 * field.grid.samples());
    EXPECT_NEAR(file.header.stats.acquisition_max, error_stats(field).acquisition_max, 0.0);
    EXPECT_GT(file.header.stats.interpolation_max, 0.0);
    EXPECT_EQ(file.header.source["shader"], "test");
  }
  // Only the two files: no temporary files left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

// The byte layout the viewer relies on, read back independently: the value regions of all slabs
// back to back (one array texture), sample (i, j, k, l) at layer j * Ns + i, row l, column k.
TEST(LightFieldContainer, BlobLayoutIsAsDocumented) {
  const LightField field = make_field(ValueFormat::Rgba16f);
  const std::vector<std::byte> file = encode_lightfield(field);
  const Parts parts = split(file);
  const json& h = parts.header;
  EXPECT_EQ(h["format"], "shadebake-lightfield");
  EXPECT_EQ(h["version"], 2);
  EXPECT_EQ(h["depth_format"], "r16f");
  EXPECT_EQ(h["camera_resolution"], json::array({3, 2}));
  EXPECT_EQ(h["image_resolution"], json::array({5, 4}));
  EXPECT_EQ(h["value_format"], "rgba16f");
  EXPECT_EQ(h["slabs"][0]["name"], "+z");
  EXPECT_EQ(h["slabs"][1]["name"], "-x");
  const std::size_t n = field.grid.samples();
  EXPECT_EQ(h["slabs"][0]["value"]["offset"], 0u);
  EXPECT_EQ(h["slabs"][1]["value"]["offset"], 8 * n);
  EXPECT_EQ(h["slabs"][0]["error"]["offset"], 16 * n);
  EXPECT_EQ(h["blob"]["size"], parts.blob.size());
  EXPECT_EQ(h["blob"]["crc32"], crc_of(parts.blob));
  const SlabGrid& g = field.grid;
  for (int slab = 0; slab < 2; ++slab)
    for (int j = 0; j < g.nt; ++j)
      for (int i = 0; i < g.ns; ++i)
        for (int l = 0; l < g.nv; ++l)
          for (int k = 0; k < g.nu; ++k) {
            const std::size_t texel = (std::size_t(j * g.ns + i) * g.nv + l) * g.nu + k;
            const std::size_t at = h["slabs"][slab]["value"]["offset"].get<std::size_t>() + 8 * texel;
            for (int c = 0; c < 4; ++c) {
              std::uint16_t bits;
              std::memcpy(&bits, parts.blob.data() + at + 2 * c, 2);
              ASSERT_EQ(imath_half_to_float(bits), field.slabs[slab].value[4 * texel + c]);
            }
            const std::size_t eat = h["slabs"][slab]["error"]["offset"].get<std::size_t>() + 8 * texel;
            float e[2];
            std::memcpy(e, parts.blob.data() + eat, 8);
            ASSERT_EQ(e[0], field.slabs[slab].acquisition(texel));
            ASSERT_EQ(e[1], field.slabs[slab].interpolation(texel));
          }
  // The independent writer gives a file the reader accepts.
  expect_equal(field, decode_lightfield(parse_lightfield(join(parts), "x"), "x"));
}

TEST(LightFieldContainer, WritesAtomically) {
  const fs::path dir = temp_dir();
  const fs::path path = dir / "field.sblf";
  const LightField good = make_field(ValueFormat::Rgba16f, 1);
  save_lightfield(path, good);
  const auto before = read_bytes(path);
  // A field that cannot be written leaves the existing file as it was, and no temporary file.
  LightField bad = make_field(ValueFormat::Rgba16f, 2);
  bad.slabs[1].value[7] = 0.1f;  // not representable as a half
  EXPECT_THROW(save_lightfield(path, bad), std::invalid_argument);
  bad = make_field(ValueFormat::Rgba16f, 2);
  bad.slabs[0].error[3] = -1.0f;
  EXPECT_THROW(save_lightfield(path, bad), std::invalid_argument);
  bad = make_field(ValueFormat::Rgba16f, 2);
  bad.slabs[0].value.pop_back();
  EXPECT_THROW(save_lightfield(path, bad), std::invalid_argument);
  bad = make_field(ValueFormat::Rgba16f, 2);
  bad.slabs[1].geometry = bad.slabs[0].geometry;
  EXPECT_THROW(save_lightfield(path, bad), std::invalid_argument);
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_THROW(save_lightfield(dir / "missing-folder" / "x.sblf", good), std::runtime_error);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  // Replacing works.
  const LightField other = make_field(ValueFormat::Rgba32f, 3);
  save_lightfield(path, other);
  expect_equal(other, load_lightfield(path));
}

TEST(LightFieldContainer, RejectsGarbageAndTruncatedFiles) {
  const std::vector<std::byte> good = encode_lightfield(make_field(ValueFormat::Rgba16f));
  expect_rejected({}, "truncated");
  expect_rejected(std::vector<std::byte>(good.begin(), good.begin() + 10), "truncated");
  std::mt19937_64 rng(4);
  std::vector<std::byte> garbage(4096);
  for (auto& b : garbage) b = std::byte(rng() & 0xff);
  expect_rejected(garbage, "bad magic");
  // Truncated anywhere: in the header, at the blob's start, one byte short.
  std::uint64_t header_bytes;
  std::memcpy(&header_bytes, good.data() + 8, 8);
  for (std::size_t cut : {std::size_t(20), std::size_t(16 + header_bytes / 2), std::size_t(16 + header_bytes),
                          good.size() / 2, good.size() - 1}) {
    SCOPED_TRACE(cut);
    expect_rejected(std::vector<std::byte>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)), "truncated");
  }
  std::vector<std::byte> longer = good;
  longer.push_back(std::byte{0});
  expect_rejected(longer, "unexpected bytes after the blob");
  // A header that is not JSON; an absurd header length.
  std::vector<std::byte> broken = good;
  broken[16] = std::byte{'#'};
  expect_rejected(broken, "not valid JSON");
  std::vector<std::byte> huge = good;
  const std::uint64_t absurd = 1ull << 62;
  std::memcpy(huge.data() + 8, &absurd, 8);
  expect_rejected(huge, "header length");
  // A flipped bit in the blob.
  std::vector<std::byte> flipped = good;
  flipped[good.size() - 100] ^= std::byte{0x10};
  expect_rejected(flipped, "checksum mismatch");
  // Through the file path, the message names the file.
  const fs::path path = temp_dir() / "garbage.sblf";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(garbage.data()), 100);
  }
  try {
    load_lightfield(path);
    ADD_FAILURE() << "accepted garbage";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_lightfield(path.parent_path() / "absent.sblf"), FormatError);
}

// Each header edit must be rejected with a message that names the problem.
TEST(LightFieldContainer, RejectsInconsistentHeaders) {
  const Parts good = split(encode_lightfield(make_field(ValueFormat::Rgba16f)));
  const std::size_t n = make_field(ValueFormat::Rgba16f).grid.samples();
  struct Case {
    const char* expected;
    std::function<void(Parts&)> edit;
  };
  const std::vector<Case> cases = {
      {"unsupported version 1", [](Parts& p) { p.header["version"] = 1; }},
      {"version must be an integer", [](Parts& p) { p.header["version"] = "2"; }},
      {"unknown depth_format", [](Parts& p) { p.header["depth_format"] = "r32f"; }},
      {"slabs[1].depth.size is", [=](Parts& p) { p.header["slabs"][1]["depth"]["size"] = 2 * n + 2; }},
      {"missing key \"depth\"", [](Parts& p) { p.header["slabs"][0].erase("depth"); }},
      {"expected \"shadebake-lightfield\"", [](Parts& p) { p.header["format"] = "shadebake-bake"; }},
      {"missing key \"slabs\"", [](Parts& p) { p.header.erase("slabs"); }},
      {"missing key \"camera_resolution\"", [](Parts& p) { p.header.erase("camera_resolution"); }},
      {"image_resolution [1, 4] out of range", [](Parts& p) { p.header["image_resolution"][0] = 1; }},
      {"camera_resolution must be an array of 2 integers", [](Parts& p) { p.header["camera_resolution"] = {3}; }},
      {"unknown value_format \"rgb8\"", [](Parts& p) { p.header["value_format"] = "rgb8"; }},
      {"unknown error_format", [](Parts& p) { p.header["error_format"] = "r16f"; }},
      {"sample_grid", [](Parts& p) { p.header["sample_grid"] = "cells"; }},
      {"slabs[0].value.size is", [=](Parts& p) { p.header["slabs"][0]["value"]["size"] = 8 * n - 8; }},
      {"slabs[1].error.size is", [=](Parts& p) { p.header["slabs"][1]["error"]["size"] = 8 * n + 8; }},
      // The resolutions changed but not the sizes.
      {"the resolutions need",
       [](Parts& p) {
         p.header["camera_resolution"] = {3, 3};
       }},
      {"lies outside the blob",
       [&](Parts& p) { p.header["slabs"][1]["error"]["offset"] = good.blob.size() - 8 * n + 8; }},
      {"overlaps", [=](Parts& p) { p.header["slabs"][1]["value"]["offset"] = 8 * n - 8; }},
      {"not a multiple of the texel size", [=](Parts& p) { p.header["slabs"][0]["error"]["offset"] = 16 * n + 4; }},
      {"blob of",
       [](Parts& p) {
         p.header["blob"]["size"] = 16;
         p.blob.resize(16);
       }},
      {"64 unexpected bytes after the blob", [](Parts& p) { p.blob.resize(p.blob.size() + 64); }},
      {"truncated: the blob needs", [](Parts& p) { p.blob.resize(p.blob.size() - 8); }},
      {"must be a non-negative integer", [](Parts& p) { p.header["slabs"][0]["value"]["offset"] = -8; }},
      {"appears twice",
       [](Parts& p) {
         p.header["slabs"][1]["axis"] = 2;
         p.header["slabs"][1]["sign"] = 1;
         p.header["slabs"][1]["name"] = "+z";
       }},
      {"does not match its axis and sign", [](Parts& p) { p.header["slabs"][0]["name"] = "+y"; }},
      {"sign must be 1 or -1", [](Parts& p) { p.header["slabs"][0]["sign"] = 0; }},
      {"edges are not orthogonal", [](Parts& p) { p.header["slabs"][0]["image_plane"]["edge_v"][0] = 0.5; }},
      {"zero-length edge",
       [](Parts& p) {
         p.header["slabs"][0]["camera_plane"]["edge_s"] = {0, 0, 0};
       }},
      {"not perpendicular to the slab's axis",
       [](Parts& p) {
         p.header["slabs"][0]["axis"] = 1;
         p.header["slabs"][0]["name"] = "+y";
       }},
      {"camera plane does not lie on the slab's side",
       [](Parts& p) { p.header["slabs"][0]["camera_plane"]["origin"][2] = -10.0; }},
      {"must be an array of 3 finite numbers", [](Parts& p) { p.header["bounds"]["min"][1] = "a"; }},
      {"bounds: min exceeds max", [](Parts& p) { p.header["bounds"]["min"][0] = 5.0; }},
      {"camera_distance must be positive", [](Parts& p) { p.header["camera_distance"] = 0.0; }},
      {"missing key \"total_max\"", [](Parts& p) { p.header["slabs"][1]["stats"].erase("total_max"); }},
      {"slabs must be an array of 1 to 6 slabs", [](Parts& p) { p.header["slabs"] = json::array(); }},
      {"header is not a JSON object",
       [](Parts& p) {
         p.header = json::array({1, 2});
       }},
      // Samples that are not finite or bounds that are negative (with a valid checksum).
      {"non-finite value",
       [](Parts& p) {
         const std::uint16_t nan_bits = 0x7e00;
         std::memcpy(p.blob.data() + 8, &nan_bits, 2);
       }},
      {"negative or non-finite error bound",
       [=](Parts& p) {
         const float negative = -1.0f;
         std::memcpy(p.blob.data() + 16 * n + 8 * 3, &negative, 4);
       }},
      // Depths after the values (8 bytes) and errors (8 bytes) of both slabs: 1.5 is neither -1 nor in [0, 1].
      {"has a depth that is neither",
       [=](Parts& p) {
         const std::uint16_t one_and_a_half = 0x3e00;
         std::memcpy(p.blob.data() + 32 * n + 2 * 5, &one_and_a_half, 2);
       }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.expected);
    Parts p = good;
    c.edit(p);
    expect_rejected(join(p), c.expected);
  }
  // The unedited parts are accepted (the cases fail for their edit, not for the rebuilding).
  EXPECT_NO_THROW(decode_lightfield(parse_lightfield(join(good), "x"), "x"));
  // A stale checksum is caught even when the rest is consistent.
  Parts stale = good;
  stale.blob[5] ^= std::byte{1};
  expect_rejected(join(stale, /*fix_crc=*/false), "checksum mismatch");
}

TEST(LightFieldContainer, QuantizeAndRoundUpHelpers) {
  EXPECT_EQ(quantize_value(0.5f, ValueFormat::Rgba16f), 0.5f);
  EXPECT_NE(quantize_value(0.1f, ValueFormat::Rgba16f), 0.1f);
  EXPECT_NEAR(quantize_value(0.1f, ValueFormat::Rgba16f), 0.1f, 0.1f * 0x1p-11f);
  EXPECT_EQ(quantize_value(0.1f, ValueFormat::Rgba32f), 0.1f);
  const double x = 0.1;
  EXPECT_GE(double(round_up_to_float(x)), x);
  EXPECT_LT(double(round_up_to_float(x)) - x, 1e-8);
  EXPECT_EQ(round_up_to_float(0.5), 0.5f);
}

}  // namespace
}  // namespace lightfield
