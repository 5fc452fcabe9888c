#pragma once
// The MPFR point type used by the shading tests, with the aa point helpers it needs found by ADL.
#include <boost/multiprecision/mpfr.hpp>

namespace shadebake_test {
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<120>,
                                         boost::multiprecision::et_off>;
}
namespace boost::multiprecision {
using shadebake_test_mp = shadebake_test::Mp;
inline shadebake_test_mp sqr(const shadebake_test_mp& x) { return x * x; }
inline shadebake_test_mp fract(const shadebake_test_mp& x) { return x - floor(x); }
inline shadebake_test_mp clamp(const shadebake_test_mp& x, const shadebake_test_mp& a, const shadebake_test_mp& b) {
  return x < a ? a : (x > b ? b : x);
}
inline double lower(const shadebake_test_mp& x) { return x.convert_to<double>(); }
inline double upper(const shadebake_test_mp& x) { return x.convert_to<double>(); }
}  // namespace boost::multiprecision
