#pragma once
// The number types every templated shading function is instantiated for in the library (tests
// add an MPFR float by including the *_impl headers). X(type) is called once per type.
#include "aa/aa.hpp"
#define SHADEBAKE_FOR_EACH_NUMBER_TYPE(X) X(double) X(aa::Interval) X(aa::Affine)
