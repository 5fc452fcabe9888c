// Runs the viewer (or another program) as a child process and collects its exit status and
// output, so tests exercise the real executable, command line and error paths.
#pragma once

#include <string>
#include <vector>

namespace reftest {

struct ProcessResult {
  int exit_code = -1;     // valid when !signaled
  bool signaled = false;  // killed by a signal (a crash)
  int signal = 0;
  std::string out, err;
  double cpu_seconds = 0.0;      // user + system time of the child (and its children)
  std::string describe() const;  // status and output, for failure messages
};

ProcessResult run_process(const std::vector<std::string>& argv);

// The viewer built with this tree (VIEWER_EXECUTABLE), run with `args`.
ProcessResult run_viewer(const std::vector<std::string>& args);

// Lines of text without the trailing newline.
std::vector<std::string> lines(const std::string& text);

}  // namespace reftest
