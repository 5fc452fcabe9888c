// Writes small valid light-field containers (rgba16f, rgba32f and block-compressed) as fuzzing seeds:
//   make_lightfield_seed DIR
// The container carries a CRC of its blob, so mutations mostly exercise the header; valid seeds
// let the fuzzer start from a file that gets past the magic and the JSON.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lightfield/compress_lightfield.hpp"
#include "lightfield/container.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_lightfield_seed DIR\n");
    return 2;
  }
  using namespace lightfield;
  for (const ValueFormat format : {ValueFormat::Rgba16f, ValueFormat::Rgba32f, ValueFormat::Bc1Srgb}) {
    const bool blocks = is_block_compressed(format);
    LightField f;
    f.bounds = Box3{{-1, -1, -1}, {1, 1, 1}};
    f.camera_distance = 4.0;
    f.grid = blocks ? SlabGrid{2, 2, 4, 4} : SlabGrid{2, 2, 2, 2};
    f.value_format = blocks ? ValueFormat::Rgba32f : format;
    SlabSamples s;
    s.geometry = default_slabs(f.bounds, f.camera_distance)[0];
    for (std::size_t i = 0; i < f.grid.samples(); ++i) {
      for (int c = 0; c < 4; ++c) s.value.push_back(quantize_value(0.25f * static_cast<float>(c), f.value_format));
      s.error.push_back(0.01f);
      s.error.push_back(0.02f);
      s.depth.push_back(i % 3 == 0 ? kMissDepth : 0.5f);
    }
    f.slabs.push_back(std::move(s));
    if (blocks) compress_lightfield(f);  // alpha 0.75 here: BC3
    const std::vector<std::byte> bytes = encode_lightfield(f);
    std::ofstream(std::filesystem::path(argv[1]) / ("seed_" + to_string(f.value_format) + ".lightfield"),
                  std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  return 0;
}
