// Run by the build after bake_aa is linked: exits 1 (and fails the build) if the library's code
// fuses multiplications and additions, which would void its rounding-error bounds.
#include <cstdio>

#include "aa/fp_environment.hpp"

int main() {
  if (aa::contraction_detected()) {
    std::fprintf(stderr,
                 "bake/aa: the compiler contracts a * b + c into fused multiply-adds (-ffp-contract=fast?);\n"
                 "the rigorous bounds assume every operation is rounded once. Build with -ffp-contract=off.\n");
    return 1;
  }
  return 0;
}
