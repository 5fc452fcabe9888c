#pragma once
// The spline of an affine form as one block: a Taylor form around the range's midpoint, f(m) +
// f'(m) (x - m), whose remainder is bounded with f'' over the range (piecewise linear, so its
// bounds are exact; it jumps at the breakpoints, f' does not). Evaluated operation by operation and
// joined across segments, a spline over a range that meets several segments kept nothing of x's
// linear part and was 20-50 times wider than its values (marble on the teapot).
#include <cstddef>

#include "aa/aa.hpp"

namespace shading::detail {

// out = spline(x; knots[0 .. n-1]) when x's range lies in [0, 1] (where the clamp is the identity)
// and everything is bounded; false otherwise (the caller then joins the segments).
bool spline_block(const aa::Affine& x, const double* knots, std::size_t n, aa::Affine& out);

}  // namespace shading::detail
