// Replacing a product's files all together or not at all: every file is first written under a
// temporary name in its final folder, and only when all of them are complete are they renamed
// over the old ones (rename within one file system is atomic per file). The single-file writers
// (bake/io: writeExr, writePng, writeFileAtomically) write each staged temporary.
#pragma once

#include <filesystem>
#include <vector>

namespace svbrdf {

class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();  // removes the temporary files of an uncommitted set

  // The temporary path to write `final_path` to: `<stem>.set<pid>-<n><extension>` in the same
  // folder, keeping the extension for writers that pick a format by it. Creates the folder.
  std::filesystem::path stage(const std::filesystem::path& final_path);

  // Renames every staged file over its final path. Throws std::runtime_error when a staged file
  // was never written or a rename fails.
  void commit();

 private:
  struct Entry {
    std::filesystem::path temporary, final_path;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace svbrdf
