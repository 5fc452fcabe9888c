#pragma once
// Temporary outputs (staged folders, files awaiting their rename) are registered while they exist,
// so that SIGINT, SIGTERM and SIGHUP remove them before the process dies, and are named with the
// process id, so that a later run can recognise and remove the ones a killed process left behind.
#include <filesystem>

namespace io {

// Catches SIGINT/SIGTERM/SIGHUP: a cleanup thread then removes every registered temporary and
// the process dies by the same signal (the exit status a shell expects). Call it early in main.
void install_interrupt_cleanup();

// A temporary that the interrupt cleanup removes (a file, or a folder and all it holds).
void register_temporary(const std::filesystem::path& path);
void unregister_temporary(const std::filesystem::path& path);

// Runs `swap` with the interrupt cleanup held off: a signal that arrives meanwhile is handled
// after it, so the cleanup sees the state before the swap or after it, never half of it.
template <class F>
void without_interruption(F&& swap);

// The marker in every temporary's name: `<...>.tmp-<pid>-<n><...>` (files) and
// `.<name>.staging-<pid>-<n>` (folders).
constexpr const char* kTemporaryFileMarker = ".tmp-";
constexpr const char* kStagingFolderMarker = ".staging-";

// Removes the temporaries under `folder` (searched `depth` levels deep) whose process no longer
// runs. Returns how many it removed; prints each to stderr.
int remove_stale_temporaries(const std::filesystem::path& folder, int depth = 3);

namespace detail {
void lock_interrupt_cleanup();
void unlock_interrupt_cleanup();
}  // namespace detail

template <class F>
void without_interruption(F&& swap) {
  detail::lock_interrupt_cleanup();
  try {
    swap();
  } catch (...) {
    detail::unlock_interrupt_cleanup();
    throw;
  }
  detail::unlock_interrupt_cleanup();
}

}  // namespace io
