// x11_window_driver STEP... -- COMMAND ARGS...
//
// Drives a program's window from outside, as a user at the keyboard would: starts COMMAND, waits
// for its top-level window (found by name through the X server), then runs the steps in order and
// waits for COMMAND to exit, whose status it returns. The window tests use it so that the viewer
// itself holds no code that exists only for tests. Steps:
//   --window-name PREFIX  the window to drive is the first whose name starts with PREFIX
//                         (default "shadebake viewer")
//   --key NAME            press and release the key NAME (an X keysym name: F12, Escape, q)
//   --screenshot FILE     remove FILE, press F12 (the viewer's screenshot key), wait until FILE exists
// Exit status: COMMAND's, or 125 when the driver fails (no window, a step timed out, COMMAND exited
// before the steps were done), with a message on stderr.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

constexpr int kDriverFailed = 125;
constexpr auto kPoll = std::chrono::milliseconds(20);
constexpr auto kStepTimeout = std::chrono::seconds(120);  // lavapipe under a loaded ctest -j is slow

struct Step {
  enum class Kind { Key, Screenshot } kind;
  std::string arg;
};

struct Child {
  pid_t pid = -1;
  std::optional<int> status;  // set once it has exited

  bool running() {
    if (status) return false;
    int s = 0;
    if (waitpid(pid, &s, WNOHANG) == pid) status = WIFEXITED(s) ? WEXITSTATUS(s) : 128 + WTERMSIG(s);
    return !status;
  }
};

int fail(Child& child, const std::string& message) {
  std::fprintf(stderr, "x11_window_driver: %s\n", message.c_str());
  if (child.running()) {
    kill(child.pid, SIGTERM);
    int s = 0;
    waitpid(child.pid, &s, 0);
  }
  return kDriverFailed;
}

// Depth-first search of the window tree for a window whose WM_NAME starts with `prefix`.
Window find_window(Display* display, Window root, const std::string& prefix) {
  Window parent_return = 0, root_return = 0, *children = nullptr;
  unsigned int count = 0;
  if (!XQueryTree(display, root, &root_return, &parent_return, &children, &count)) return 0;
  Window found = 0;
  for (unsigned int i = 0; i < count && !found; ++i) {
    char* name = nullptr;
    if (XFetchName(display, children[i], &name) && name) {
      if (std::string(name).rfind(prefix, 0) == 0) found = children[i];
      XFree(name);
    }
    if (!found) found = find_window(display, children[i], prefix);
  }
  if (children) XFree(children);
  return found;
}

bool press(Display* display, Window window, const std::string& key_name) {
  const KeySym sym = XStringToKeysym(key_name.c_str());
  if (sym == NoSymbol) return false;
  XKeyEvent key{};
  key.display = display;
  key.window = window;
  key.root = DefaultRootWindow(display);
  key.subwindow = None;
  key.time = CurrentTime;
  key.same_screen = True;
  key.keycode = XKeysymToKeycode(display, sym);
  if (key.keycode == 0) return false;
  key.type = KeyPress;
  XSendEvent(display, window, True, KeyPressMask, reinterpret_cast<XEvent*>(&key));
  key.type = KeyRelease;
  XSendEvent(display, window, True, KeyReleaseMask, reinterpret_cast<XEvent*>(&key));
  XSync(display, False);
  return true;
}

// Polls `done` until it holds; false when the child exits first or the step times out.
template <class Predicate>
bool wait_until(Child& child, Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + kStepTimeout;
  while (!done()) {
    if (!child.running() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(kPoll);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Step> steps;
  std::string window_name = "shadebake viewer";
  int i = 1;
  for (; i < argc && std::strcmp(argv[i], "--") != 0; ++i) {
    const std::string option = argv[i];
    if (i + 1 >= argc) return std::fprintf(stderr, "x11_window_driver: %s needs a value\n", argv[i]), 2;
    const std::string value = argv[++i];
    if (option == "--window-name")
      window_name = value;
    else if (option == "--key")
      steps.push_back({Step::Kind::Key, value});
    else if (option == "--screenshot")
      steps.push_back({Step::Kind::Screenshot, value});
    else
      return std::fprintf(stderr, "x11_window_driver: unknown option %s\n", option.c_str()), 2;
  }
  if (i + 1 >= argc) return std::fprintf(stderr, "usage: x11_window_driver STEP... -- COMMAND ARGS...\n"), 2;

  Child child;
  if (posix_spawnp(&child.pid, argv[i + 1], nullptr, nullptr, argv + i + 1, environ) != 0)
    return std::fprintf(stderr, "x11_window_driver: cannot start %s\n", argv[i + 1]), kDriverFailed;

  Display* display = XOpenDisplay(nullptr);
  if (!display) return fail(child, "cannot open the X display (run under xvfb-run)");
  Window window = 0;
  if (!wait_until(child, [&] { return (window = find_window(display, DefaultRootWindow(display), window_name)); }))
    return fail(child, "no window named \"" + window_name + "...\" appeared");

  for (const Step& step : steps) {
    if (step.kind == Step::Kind::Key) {
      if (!press(display, window, step.arg)) return fail(child, "cannot press key " + step.arg);
      std::printf("x11_window_driver: pressed %s\n", step.arg.c_str());
    } else {
      std::error_code ec;
      std::filesystem::remove(step.arg, ec);
      if (!press(display, window, "F12")) return fail(child, "cannot press key F12");
      if (!wait_until(child, [&] { return std::filesystem::exists(step.arg); }))
        return fail(child, "pressed F12 but " + step.arg + " did not appear");
      std::printf("x11_window_driver: pressed F12, %s appeared\n", step.arg.c_str());
    }
    std::fflush(stdout);
  }
  XCloseDisplay(display);
  while (child.running()) std::this_thread::sleep_for(kPoll);
  return *child.status;
}
