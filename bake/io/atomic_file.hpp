#pragma once
// Every output is written to a temporary file beside its destination and renamed over it only
// once complete, so a failed or interrupted bake never leaves a corrupt or half-written file and
// an existing output stays untouched until its replacement is ready.
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

namespace io {

class AtomicFile {
 public:
  // The temporary file is `.<stem>.tmp-<pid>-<n><extension>` in the destination's folder (the
  // extension is kept so that writers that pick a format by extension still work).
  explicit AtomicFile(std::filesystem::path destination);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }
  // Renames the temporary file over the destination (atomic on POSIX within one file system).
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Files replaced together: each is written to the temporary that stage() returns (by any of the
// single-file writers, which write it atomically in turn), and commit() renames them all over
// their destinations only once every one is complete. A set destroyed uncommitted removes its
// temporaries, so a failure halfway leaves every old file as it was.
class AtomicFileSet {
 public:
  // The temporary to write `destination` to (creating its folder).
  std::filesystem::path stage(const std::filesystem::path& destination);
  // Throws std::runtime_error when a staged file was never written (then nothing is renamed) or
  // a rename fails.
  void commit();

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

// Writes bytes to a file atomically (throws std::runtime_error on failure).
void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes);

std::string read_file(const std::filesystem::path& path);

}  // namespace io
