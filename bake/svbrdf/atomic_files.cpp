#include "svbrdf/atomic_files.hpp"

#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

namespace svbrdf {

namespace fs = std::filesystem;

AtomicFileSet::~AtomicFileSet() {
  if (committed_) return;
  for (const Entry& e : entries_) {
    std::error_code ignored;
    if (fs::is_regular_file(e.temporary, ignored)) fs::remove(e.temporary, ignored);
  }
}

fs::path AtomicFileSet::stage(const fs::path& final_path) {
  if (committed_) throw std::logic_error("AtomicFileSet: already committed");
  fs::path folder = final_path.parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw std::runtime_error("cannot create folder " + folder.string() + ": " + ec.message());
  }
  fs::path temporary = final_path;
  temporary.replace_filename(final_path.stem().string() + ".set" + std::to_string(::getpid()) + "-" +
                             std::to_string(entries_.size()) + final_path.extension().string());
  entries_.push_back({temporary, final_path});
  return temporary;
}

void AtomicFileSet::commit() {
  for (const Entry& e : entries_) {
    std::error_code ec;
    if (!fs::is_regular_file(e.temporary, ec))
      throw std::runtime_error("staged file " + e.temporary.string() + " was never written");
  }
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::rename(e.temporary, e.final_path, ec);
    if (ec)
      throw std::runtime_error("cannot rename " + e.temporary.string() + " to " + e.final_path.string() + ": " +
                               ec.message());
  }
  committed_ = true;
}

}  // namespace svbrdf
