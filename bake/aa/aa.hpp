#pragma once
// Number types for rigorous range evaluation of shaders: include this one header.
//   aa::Interval            interval arithmetic (interval.hpp)
//   aa::Affine, AffineContext  affine arithmetic with provenance (affine.hpp, provenance.hpp)
//   point-type functions    double / MPFR versions of the shading functions (point.hpp)
// Every number type has the same free functions (+ - * /, recip, sqr, sqrt, pow, exp, log, sin,
// cos, tan, atan, atan2, asin, acos, sinh, cosh, tanh, exp2, log2, log10, abs, min, max, floor,
// ceil, fract, mod, step, smoothstep, clamp, mix, select, lower, upper, to_interval); comparisons
// give bool for points and Bool3 for ranges.
#include "aa/affine.hpp"
#include "aa/bool3.hpp"
#include "aa/flags.hpp"
#include "aa/group.hpp"
#include "aa/interval.hpp"
#include "aa/point.hpp"
#include "aa/provenance.hpp"
#include "aa/rounding.hpp"
