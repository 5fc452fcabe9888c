#pragma once
// Every output is written to a temporary file beside its destination and renamed over it only
// once complete, so a failed or interrupted bake never leaves a corrupt or half-written file and
// an existing output stays untouched until its replacement is ready.
#include <filesystem>
#include <string_view>

namespace bake::io {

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

// Writes bytes to a file atomically (throws std::runtime_error on failure).
void writeFileAtomically(const std::filesystem::path& destination, std::string_view bytes);

std::string readFile(const std::filesystem::path& path);

}  // namespace bake::io
