#pragma once
// Running the real `bake` executable from tests, and looking at what it wrote.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "test_folder.hpp"

namespace bake::testing {

namespace fs = std::filesystem;

inline fs::path bake_executable() { return fs::path(SHADEBAKE_BINARY_DIR) / "bake" / "bake"; }

// A fresh folder `name` of the running test case (test_support::test_folder): never shared with
// another case, which ctest may run at the same time. Throws outside a running test.
inline fs::path scratch(const std::string& name) { return test_support::test_folder(name); }

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunResult {
  int code = -1;   // the exit status; -1 when it did not exit
  int signal = 0;  // the signal that ended it (also when the shell reports it as 128 + n)
  std::string out, err;
};

// Runs a shell command line in `workdir`, its output captured.
inline RunResult run_shell(const std::string& command, const fs::path& workdir) {
  const fs::path out_file = workdir / ".stdout", err_file = workdir / ".stderr";
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "literal" + std::string.
  std::string cmd = "cd '";
  cmd += workdir.string();
  cmd += "' && ";
  cmd += command;
  cmd += " >'";
  cmd += out_file.string();
  cmd += "' 2>'";
  cmd += err_file.string();
  cmd += "'";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  if (r.code > 128 && r.code < 160) r.signal = r.code - 128;
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return r;
}

// Runs `bake <args>` (args are passed through the shell: quote as needed).
inline RunResult run_bake(const std::string& args, const fs::path& workdir) {
  std::string command = "'";
  command += bake_executable().string();
  command += "' ";
  command += args;
  return run_shell(command, workdir);
}

// Every file under a folder with its bytes (to prove a failed run touched nothing).
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

}  // namespace bake::testing
