#pragma once
// The MPFR point type used by the shading tests. aa/point.hpp supplies its point helpers
// (sqr, fract, clamp, step, ..., lower, upper) as templates; expression templates are off so
// generic code deduces a number type.
#include <boost/multiprecision/mpfr.hpp>

#include <cmath>
#include <initializer_list>
#include <utility>

#include "aa/aa.hpp"

namespace shadebake_test {
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<120>, boost::multiprecision::et_off>;

// An affine form where some of its symbols take given values: the value of the centre and those
// terms, and `spread`, the magnitudes of every other term and of the error term. Every value the
// form allows there lies within value +- spread.
struct FormAt {
  Mp value, spread;
  bool contains(const Mp& v) const { return abs(v - value) <= spread; }
};
inline FormAt form_at(const aa::Affine& z, std::initializer_list<std::pair<aa::SymbolId, Mp>> at) {
  FormAt r{Mp(z.centre()), Mp(z.error())};
  for (int t = 0; t < z.size(); ++t) {
    bool set = false;
    for (const auto& [id, e] : at)
      if (z.id(t) == id) {
        r.value += Mp(z.coef(t)) * e;
        set = true;
      }
    if (!set) r.spread += Mp(std::fabs(z.coef(t)));
  }
  return r;
}
}  // namespace shadebake_test
