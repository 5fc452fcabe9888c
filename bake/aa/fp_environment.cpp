// Compiled with bake_aa's own flags: if the compiler contracts here, it contracts everywhere in
// this library.
#include "aa/fp_environment.hpp"

namespace aa {

bool contraction_detected() noexcept {
  // a = 1 + 2^-30: a * a = 1 + 2^-29 + 2^-60 exactly, which rounds to 1 + 2^-29; a fused
  // a * a - (1 + 2^-29) keeps the 2^-60.
  volatile double va = 1.0 + 0x1p-30, vc = -(1.0 + 0x1p-29);
  const double a = va, c = vc;
  return a * a + c != 0.0;
}

}  // namespace aa
