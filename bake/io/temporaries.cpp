#include "io/temporaries.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

namespace io {

namespace fs = std::filesystem;

namespace {

// Never destroyed: the cleanup thread may still use them while the process exits.
std::recursive_mutex& registry_mutex() {
  static auto* m = new std::recursive_mutex;
  return *m;
}
std::set<std::string>& registry() {
  static auto* r = new std::set<std::string>;
  return *r;
}

int wake_pipe[2] = {-1, -1};

// The handler only passes the signal on (write is async-signal-safe); the cleanup thread does the
// rest. Any thread may receive it: libraries start threads before main.
extern "C" void pass_signal_on(int sig) {
  const unsigned char byte = static_cast<unsigned char>(sig);
  [[maybe_unused]] const ssize_t n = ::write(wake_pipe[1], &byte, 1);
}

[[noreturn]] void clean_up_and_die(int sig) {
  registry_mutex().lock();  // held to the end: no temporary is registered or swapped in after this
  std::size_t removed = 0;
  for (const std::string& p : registry()) {
    // A writer that is not registered (glTF copy, light-field container) may still be adding a
    // file inside a staging folder: try again until the folder is gone.
    bool gone = false;
    for (int attempt = 0; attempt < 100 && !gone; ++attempt) {
      std::error_code ignored;
      fs::remove_all(p, ignored);
      gone = !fs::exists(fs::symlink_status(p, ignored));
      if (!gone) ::usleep(10000);
    }
    removed += gone;
  }
  std::fprintf(stderr, "bake: interrupted (%s); removed %zu temporary output%s\n", ::strsignal(sig), removed,
               removed == 1 ? "" : "s");
  std::fflush(stderr);
  ::signal(sig, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, sig);
  pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  ::raise(sig);  // the default action now: the process ends by this signal
  std::_Exit(128 + sig);
}

// The pid in a temporary's name (`...<marker><pid>-...`), or 0 when the name has none.
pid_t pid_in_name(const std::string& name) {
  for (const char* marker : {kTemporaryFileMarker, kStagingFolderMarker}) {
    const std::size_t at = name.find(marker);
    if (at == std::string::npos) continue;
    const std::size_t begin = at + std::strlen(marker);
    std::size_t end = begin;
    while (end < name.size() && name[end] >= '0' && name[end] <= '9') ++end;
    if (end == begin || end - begin > 9 || end >= name.size() || name[end] != '-') continue;
    return static_cast<pid_t>(std::stol(name.substr(begin, end - begin)));
  }
  return 0;
}

bool process_gone(pid_t pid) { return pid != ::getpid() && ::kill(pid, 0) == -1 && errno == ESRCH; }

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (::pipe2(wake_pipe, O_CLOEXEC) != 0) throw std::runtime_error("cannot create a pipe for the signal handler");
    std::thread([] {
      unsigned char byte = 0;
      while (::read(wake_pipe[0], &byte, 1) != 1) {
      }
      clean_up_and_die(byte);
    }).detach();
    struct sigaction action {};
    action.sa_handler = pass_signal_on;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
  });
}

void register_temporary(const fs::path& path) {
  std::lock_guard lock(registry_mutex());
  registry().insert(path.string());
}

void unregister_temporary(const fs::path& path) {
  std::lock_guard lock(registry_mutex());
  registry().erase(path.string());
}

int remove_stale_temporaries(const fs::path& folder, int depth) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    const pid_t pid = pid_in_name(p.filename().string());
    if (pid > 0) {
      if (process_gone(pid)) {
        std::error_code ignored;
        fs::remove_all(p, ignored);
        if (!ignored) {
          ++removed;
          std::fprintf(stderr, "bake: removed %s, left behind by process %d\n", p.c_str(), static_cast<int>(pid));
        }
      }
      continue;  // a live process's temporary is its own business
    }
    std::error_code type;
    if (depth > 1 && it->is_directory(type) && !it->is_symlink(type)) removed += remove_stale_temporaries(p, depth - 1);
  }
  return removed;
}

namespace detail {
void lock_interrupt_cleanup() { registry_mutex().lock(); }
void unlock_interrupt_cleanup() { registry_mutex().unlock(); }
}  // namespace detail

}  // namespace io
