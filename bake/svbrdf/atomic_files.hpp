// Writing a product's files so that a failure never corrupts what is already there: every file is
// first written under a temporary name in its final folder, and only when all of them are
// complete are they renamed over the old ones (rename within one file system is atomic per file).
//
// Images go through OpenImageIO. (bakeio's image io will own this for the texture product; this
// small writer serves the SVBRDF files until both can share one.)
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace svbrdf {

class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet &) = delete;
  AtomicFileSet &operator=(const AtomicFileSet &) = delete;
  ~AtomicFileSet();  // removes the temporary files of an uncommitted set

  // The temporary path to write `final_path` to (same folder, same extension so that writers that
  // pick a format by extension pick the right one). Creates the folder.
  std::filesystem::path stage(const std::filesystem::path &final_path);

  // Renames every staged file over its final path. Throws std::runtime_error on failure.
  void commit();

 private:
  struct Entry {
    std::filesystem::path temporary, final_path;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

// A float image (row 0 = top) with named channels, e.g. EXR. Throws std::runtime_error with a
// one-line message on failure.
void write_float_image(const std::filesystem::path &path, int width, int height,
                       const std::vector<std::string> &channel_names, std::span<const float> pixels);

// An 8-bit image (PNG), channels interleaved, row 0 = top, alpha (4th channel) straight.
void write_u8_image(const std::filesystem::path &path, int width, int height, int channels,
                    std::span<const std::uint8_t> pixels);

void write_text(const std::filesystem::path &path, const std::string &text);

// Reads a float image; channels in file order as OpenImageIO presents them (R, G, B, A first).
struct FloatImage {
  int width = 0, height = 0;
  std::vector<std::string> channel_names;
  std::vector<float> pixels;
};
FloatImage read_float_image(const std::filesystem::path &path);

}  // namespace svbrdf
