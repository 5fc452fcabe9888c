// aa_itl_runner [--loose OP|all] FILE.itl...: runs ITF1788 test files against aa::Interval and prints
// what ran, what was tightest and what was skipped (boolean results, the set relations, are
// counted, not run); --loose lists the contained but not tightest cases of OP. Exit status 1 on a
// containment failure or parse error.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "itl.hpp"

int main(int argc, char** argv) {
  std::string loose;
  std::vector<const char*> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--loose") == 0 && i + 1 < argc)
      loose = argv[++i];
    else
      files.push_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [--loose OP|all] FILE.itl...\n", argv[0]);
    return 2;
  }
  aa_itl::Summary total;
  try {
    for (const char* file : files) {
      const aa_itl::Summary s = aa_itl::run_file(file, loose);
      aa_itl::print(file, s);
      total.merge(s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aa_itl_runner: %s\n", e.what());
    return 2;
  }
  if (files.size() > 1) {
    total.loose_lines.clear();  // listed per file above
    aa_itl::print("all files", total);
  }
  return (total.failures == 0 && total.parse_errors.empty()) ? 0 : 1;
}
