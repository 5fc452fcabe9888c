#pragma once
// What every baked texture must satisfy, however hostile the input (stress): no NaN in
// any plane, a finite value wherever a texel was baked or dilated, the value inside its own
// bounds, and unbounded (infinite) bounds only where the bake raised a flag.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sample/texture_bake.hpp"

namespace shadebake::stress {

inline ::testing::AssertionResult texels_sound(const sample::TextureBuffers& b, std::uint32_t flags) {
  using sample::TexelState;
  std::int64_t unbounded = 0;
  for (std::int64_t j = 0; j < b.height; ++j)
    for (std::int64_t i = 0; i < b.width; ++i) {
      const std::size_t k = b.index(i, j);
      for (int c = 0; c < 4; ++c) {
        const std::size_t q = 4 * k + static_cast<std::size_t>(c);
        const float v = b.value[q], lo = b.lower[q], hi = b.upper[q], mlo = b.mean_lower[q], mhi = b.mean_upper[q];
        auto where = [&] {
          return " at texel (" + std::to_string(i) + ", " + std::to_string(j) + ") channel " + std::to_string(c);
        };
        if (std::isnan(v) || std::isnan(lo) || std::isnan(hi) || std::isnan(mlo) || std::isnan(mhi))
          return ::testing::AssertionFailure() << "NaN" << where();
        if (b.state[k] == TexelState::Empty) continue;
        if (!std::isfinite(v))
          return ::testing::AssertionFailure()
                 << "non-finite value " << v << " (bounds [" << lo << ", " << hi << "], mean bounds [" << mlo << ", "
                 << mhi << "], flags " << flags << ")" << where();
        if (!(lo <= v && v <= hi))
          return ::testing::AssertionFailure() << "value " << v << " outside [" << lo << ", " << hi << "]" << where();
        if (!(mlo <= v && v <= mhi))
          return ::testing::AssertionFailure()
                 << "value " << v << " outside the mean bound [" << mlo << ", " << mhi << "]" << where();
        if (!std::isfinite(lo) || !std::isfinite(hi)) ++unbounded;
      }
    }
  if (unbounded > 0 && flags == 0)
    return ::testing::AssertionFailure() << unbounded << " unbounded texel channels but no flag raised";
  return ::testing::AssertionSuccess();
}

}  // namespace shadebake::stress
