#pragma once
// The MPFR point type used by the shading tests. aa/point.hpp supplies its point helpers
// (sqr, fract, clamp, step, ..., lower, upper) as templates; expression templates are off so
// generic code deduces a number type.
#include <boost/multiprecision/mpfr.hpp>

#include "aa/aa.hpp"

namespace shadebake_test {
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<120>,
                                         boost::multiprecision::et_off>;
}
