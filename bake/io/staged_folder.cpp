#include "io/staged_folder.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>  // renameat2 (glibc >= 2.28)
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "io/temporaries.hpp"

namespace io {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> counter{0};

[[noreturn]] void fail(const std::string& what, const fs::path& path, const std::string& why) {
  throw std::runtime_error("cannot " + what + " " + path.string() + ": " + why);
}

// Carries `from` (a file, a link or a folder) over to `to` without copying bytes where it can.
void carry_over(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  const fs::file_status s = fs::symlink_status(from, ec);
  if (ec) fail("read", from, ec.message());
  if (fs::is_symlink(s)) {
    fs::copy_symlink(from, to, ec);
  } else if (fs::is_directory(s)) {
    fs::create_directory(to, ec);
    if (ec) fail("create", to, ec.message());
    for (fs::directory_iterator it(from, ec), end; !ec && it != end; it.increment(ec))
      carry_over(it->path(), to / it->path().filename());
  } else {
    fs::create_hard_link(from, to, ec);
    if (ec) fs::copy_file(from, to, ec);  // another file system, or links not supported
  }
  if (ec) fail("carry over", from, ec.message());
}

void sync_path(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_DIRECTORY : 0) | O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("open", p, std::strerror(errno));
  const bool ok = ::fsync(fd) == 0;
  const int e = errno;
  ::close(fd);
  if (!ok) fail("flush", p, std::strerror(e));
}

void sync_tree(const fs::path& folder) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_symlink()) continue;
    sync_path(it->path(), it->is_directory());
  }
  if (ec) fail("read", folder, ec.message());
  sync_path(folder, true);
}

// Waits for the exclusive lock of `target` (`.<name>.lock` beside it) and returns its descriptor.
int lock_target(const fs::path& target) {
  std::string name(1, '.');  // built piecewise: GCC 12 warns (-Wrestrict) about "." + string + ".lock"
  name += target.filename().string();
  name += ".lock";
  const fs::path file = target.parent_path() / name;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) fail("create", file, std::strerror(errno));
  while (::flock(fd, LOCK_EX) != 0)
    if (errno != EINTR) {
      const int e = errno;
      ::close(fd);
      fail("lock", file, std::strerror(e));
    }
  return fd;
}

// The staging folders of `target` that killed processes left (called with the target's lock held).
void remove_left_staging_folders(const fs::path& target) {
  std::string prefix(1, '.');
  prefix += target.filename().string();
  prefix += kStagingFolderMarker;
  std::error_code ec;
  std::vector<fs::path> left;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().filename().string().rfind(prefix, 0) == 0) left.push_back(it->path());
  for (const fs::path& p : left) {
    std::error_code failed;
    fs::remove_all(p, failed);
    if (!failed) std::fprintf(stderr, "bake: removed %s, left behind by a bake that did not finish\n", p.c_str());
  }
}

}  // namespace

StagedFolder::StagedFolder(fs::path target, std::vector<std::string> replaced) : target_(std::move(target)) {
  const fs::path parent = target_.parent_path();
  lock_ = lock_target(target_);
  remove_left_staging_folders(target_);
  std::string name(1, '.');
  name += target_.filename().string();
  name += kStagingFolderMarker;
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(counter.fetch_add(1));
  staging_ = parent / name;
  register_temporary(staging_);
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    unregister_temporary(staging_);
    ::close(lock_);
    fail("create", staging_, ec ? ec.message() : "it exists");
  }
  try {
    const bool existing = fs::is_directory(fs::status(target_, ec));  // a missing target is no error
    ec.clear();
    if (existing)
      for (fs::directory_iterator it(target_, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string entry = it->path().filename().string();
        if (std::find(replaced.begin(), replaced.end(), entry) != replaced.end()) continue;
        carry_over(it->path(), staging_ / entry);
      }
    if (ec) fail("read", target_, ec.message());
  } catch (...) {
    fs::remove_all(staging_, ec);
    unregister_temporary(staging_);
    ::close(lock_);
    throw;
  }
}

StagedFolder::~StagedFolder() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    unregister_temporary(staging_);
  }
  ::close(lock_);  // releases the lock
}

void StagedFolder::commit() {
  if (committed_) throw std::logic_error("StagedFolder: already committed");
  sync_tree(staging_);
  bool exchanged = false;
  without_interruption([&] {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(target_, ec))) {
      if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
        if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail("replace", target_, std::strerror(errno));
        // A file system without the exchange: two renames, each atomic. In between the target is
        // missing (never half-written); the old set waits under a temporary's name.
        fs::path old = staging_;
        old += "-old";
        register_temporary(old);
        if (::rename(target_.c_str(), old.c_str()) != 0) fail("replace", target_, std::strerror(errno));
        if (::rename(staging_.c_str(), target_.c_str()) != 0) {
          const int e = errno;
          ::rename(old.c_str(), target_.c_str());
          fail("replace", target_, std::strerror(e));
        }
        unregister_temporary(staging_);
        staging_ = old;
      }
      exchanged = true;  // the staging name now holds the old set
    } else if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      fail("create", target_, std::strerror(errno));
    }
    committed_ = true;
    if (!exchanged) unregister_temporary(staging_);
  });
  sync_path(target_.parent_path().empty() ? fs::path(".") : target_.parent_path(), true);
  if (exchanged) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    unregister_temporary(staging_);
  }
}

}  // namespace io
