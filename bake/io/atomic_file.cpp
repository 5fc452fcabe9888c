#include "io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "io/temporaries.hpp"
#include "io/write_faults.hpp"

namespace io {

namespace {
std::atomic<unsigned> counter{0};
}

AtomicFile::AtomicFile(std::filesystem::path destination) : destination_(std::move(destination)) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "." + std::string.
  std::string name(1, '.');
  name += destination_.stem().string();
  name += ".tmp-";
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  name += destination_.extension().string();
  temporary_ = destination_.parent_path() / name;
  register_temporary(temporary_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
  unregister_temporary(temporary_);
}

void AtomicFile::commit() {
  check_injected_write_fault(destination_);
  std::error_code ec;
  std::filesystem::rename(temporary_, destination_, ec);
  if (ec) throw std::runtime_error("cannot write " + destination_.string() + ": " + ec.message());
  committed_ = true;
}

std::filesystem::path AtomicFileSet::stage(const std::filesystem::path& destination) {
  const std::filesystem::path folder = destination.parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw std::runtime_error("cannot create folder " + folder.string() + ": " + ec.message());
  }
  files_.push_back(std::make_unique<AtomicFile>(destination));
  return files_.back()->temporary();
}

void AtomicFileSet::commit() {
  for (const auto& f : files_) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f->temporary(), ec))
      throw std::runtime_error("cannot write " + f->destination().string() + ": its staged file was never written");
  }
  for (const auto& f : files_) f->commit();
}

void write_file_atomically(const std::filesystem::path& destination, std::string_view bytes) {
  AtomicFile file(destination);
  {
    std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + destination.string() + ": " + std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + destination.string() + ": write failed");
  }
  file.commit();
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace io
