// aa_itl_runner FILE.itl...: runs ITF1788 test files against aa::Interval and prints what ran, what
// was tightest and what was skipped (boolean results, the set relations, are counted, not run). Exit
// status 1 on a containment failure or parse error.
#include <cstdio>
#include <exception>

#include "itl.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE.itl...\n", argv[0]);
    return 2;
  }
  aa_itl::Summary total;
  try {
    for (int i = 1; i < argc; ++i) {
      const aa_itl::Summary s = aa_itl::run_file(argv[i]);
      aa_itl::print(argv[i], s);
      total.merge(s);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aa_itl_runner: %s\n", e.what());
    return 2;
  }
  if (argc > 2) aa_itl::print("all files", total);
  return (total.failures == 0 && total.parse_errors.empty()) ? 0 : 1;
}
