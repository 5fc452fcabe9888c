#pragma once
// aa::Affine: an affine form  x0 + sum_i x_i e_i + err * e_err  over noise symbols e_i in [-1, 1].
//
// * Terms are (symbol id, coefficient) pairs sorted by id, stored inline (kMaxSymbols of them, no
//   heap allocation ever). The error term err >= 0 stands for one anonymous noise symbol private
//   to this form; it collects rounding errors and condensed symbols.
// * Every form that has symbols points to the AffineContext that issued them (context()); a
//   constant (no symbols) points to none. An operation on two forms uses the context of whichever
//   has one; forms of two different contexts must not meet (std::invalid_argument).
// * After every operation a form holds at most K = context()->max_symbols() terms: the smallest
//   non-input terms are condensed into err (input symbols never are; a context holds at most K).
// * Rounding: coefficients are computed in round-to-nearest, every rounding error is bounded
//   a priori and folded into err, rounded up (UpperSum in rounding.hpp). The rounding mode is
//   never switched.
// * Overflow or a non-finite input gives the "entire" form (centre 0, err = +inf, no terms), whose
//   range is the whole line, plus a flag; every operation on it gives it again.
// * Provenance: the id of a symbol carries its group mask (group.hpp). A derived symbol (the new
//   symbol of a non-affine operation) carries the OR of the masks of the operands' terms and error
//   terms; err carries the OR of the masks of what was folded into it (error_mask()).
// * Range bound: every form also carries an interval known to contain its true values (bound():
//   interval arithmetic on the operands' bounds, or the range of the function over the argument's
//   range, e.g. [-1, 1] for sin, [0, inf) for sqr). range() is the intersection of the affine range
//   with it, so a result is never looser than interval arithmetic on the same ranges at each step,
//   and the next non-affine operation approximates its function over that tighter range. This is
//   rigorous for the same reason as domain clipping: the approximation only has to hold at the
//   true values, and they lie in the bound.
#include <cstdint>
#include <stdexcept>

#include "aa/bool3.hpp"
#include "aa/flags.hpp"
#include "aa/group.hpp"
#include "aa/interval.hpp"

namespace aa {

// Largest symbol budget K, and the inline capacity of an Affine.
inline constexpr int kMaxSymbols = 32;

class Affine;

// Per-evaluation symbol issuer: hands out symbol ids and holds the symbol budget K. No global
// state: each thread uses its own context (a context itself is not thread safe). A context must
// outlive the forms that refer to it. Cheap to construct (three integers).
class AffineContext {
 public:
  explicit AffineContext(int max_symbols = 16);
  AffineContext(const AffineContext&) = delete;
  AffineContext& operator=(const AffineContext&) = delete;

  int max_symbols() const noexcept { return max_symbols_; }
  // Change K (1..kMaxSymbols, >= input_count()); forms already made keep their terms until their
  // next operation.
  void set_max_symbols(int k);

  // A new input symbol e of group g and the form centre + radius * e. radius >= 0; a non-finite
  // centre or radius gives the entire form (NonFiniteInput). At most K inputs per context
  // (std::length_error beyond), so that every form fits its budget.
  Affine input(double centre, double radius, Group g);
  // The form of a new input symbol whose range contains [range.lo, range.hi] (centre rounded to
  // nearest, radius rounded up), carrying range's flags.
  Affine input(const Interval& range, Group g);

  // A new derived symbol with the given group mask (used by the operations).
  SymbolId new_symbol(GroupMask mask) noexcept { return SymbolId::make(next_serial_++, false, mask); }

  int input_count() const noexcept { return inputs_; }
  std::uint64_t symbols_issued() const noexcept { return next_serial_; }

 private:
  std::uint64_t next_serial_ = 0;
  int max_symbols_;
  int inputs_ = 0;
};

namespace detail {
struct AffineOps;
}

class Affine {
 public:
  Affine() noexcept = default;  // the constant 0
  // A constant. NaN or +-inf gives the entire form flagged NonFiniteInput.
  Affine(double v) noexcept;  // NOLINT: implicit on purpose (mixed arithmetic, S(0.5) in shaders)
  Affine(const Affine& o) noexcept { copy_from(o); }
  Affine& operator=(const Affine& o) noexcept {
    if (this != &o) copy_from(o);
    return *this;
  }

  // A constant form whose range contains iv (centre rounded to nearest, the rest in err).
  static Affine from_interval(const Interval& iv) noexcept;
  // The whole line.
  static Affine entire(Flags flags = {}) noexcept;

  double centre() const noexcept { return centre_; }
  // Radius of the anonymous error term (>= 0; +inf for the entire form).
  double error() const noexcept { return err_; }
  GroupMask error_mask() const noexcept { return err_mask_; }
  Flags flags() const noexcept { return flags_; }
  void add_flags(Flags f) noexcept { flags_ |= f; }
  AffineContext* context() const noexcept { return ctx_; }
  bool is_entire() const noexcept { return err_ == kInf; }
  // No symbols and no error: an exact constant.
  bool is_exact_constant() const noexcept { return n_ == 0 && err_ == 0.0; }

  // Terms, sorted by id.
  int size() const noexcept { return n_; }
  SymbolId id(int i) const noexcept { return SymbolId(ids_[i]); }
  double coef(int i) const noexcept { return coefs_[i]; }
  // Coefficient of a symbol (0 if the form does not hold it). For an input symbol this is the
  // exact partial derivative of the linear part, so value(e) = centre + sum coefficient(s) e_s.
  double coefficient(SymbolId s) const noexcept;
  // OR of the masks of all terms and of the error term.
  GroupMask mask() const noexcept;

  // Upper bound on sum |x_i| + err.
  double radius() const noexcept;
  // The outward-rounded affine range [centre - radius, centre + radius], intersected with
  // bound(), with the form's flags.
  Interval range() const noexcept;
  // The interval bound carried along (see above).
  Interval bound() const noexcept { return Interval::raw(blo_, bhi_, flags_); }
  // The form at a noise assignment: the centre plus sum coefficient * value(symbol), as an
  // interval that also includes +-err and the rounding of this sum. value(SymbolId) -> double in
  // [-1, 1]; symbols it does not know should get 0 (and are then covered only if err covers them).
  template <class NoiseFn>
  Interval evaluate(NoiseFn&& value) const;

  Affine& operator+=(const Affine& o);
  Affine& operator-=(const Affine& o);
  Affine& operator*=(const Affine& o);
  Affine& operator/=(const Affine& o);
  Affine& operator+=(double o);
  Affine& operator-=(double o);
  Affine& operator*=(double o);
  Affine& operator/=(double o);

 private:
  friend struct detail::AffineOps;
  friend class AffineContext;
  void copy_from(const Affine& o) noexcept;

  double centre_ = 0.0;
  double err_ = 0.0;
  double blo_ = 0.0, bhi_ = 0.0;  // bound()
  AffineContext* ctx_ = nullptr;
  std::uint16_t n_ = 0;
  GroupMask err_mask_ = 0;
  Flags flags_;
  // Only the first n_ entries are meaningful (and copied).
  std::uint64_t ids_[kMaxSymbols];
  double coefs_[kMaxSymbols];
};

// ---- linear operations (affine.cpp) ------------------------------------------------------------
Affine operator+(const Affine& x);
Affine operator-(const Affine& x);
Affine operator+(const Affine& x, const Affine& y);
Affine operator-(const Affine& x, const Affine& y);
Affine operator+(const Affine& x, double c);
Affine operator+(double c, const Affine& x);
Affine operator-(const Affine& x, double c);
Affine operator-(double c, const Affine& x);
Affine operator*(const Affine& x, double c);
Affine operator*(double c, const Affine& x);
Affine operator/(const Affine& x, double c);

// ---- non-affine operations (affine_elementary.cpp; each states its approximation) -------------
Affine operator*(const Affine& x, const Affine& y);
Affine operator/(const Affine& x, const Affine& y);
Affine operator/(double c, const Affine& x);
Affine recip(const Affine& x);
Affine sqr(const Affine& x);
Affine sqrt(const Affine& x);
Affine pow(const Affine& x, int n);
Affine pow(const Affine& x, double p);
Affine exp(const Affine& x);
Affine log(const Affine& x);
Affine sin(const Affine& x);
Affine cos(const Affine& x);
Affine tan(const Affine& x);
Affine atan(const Affine& x);
Affine atan2(const Affine& y, const Affine& x);
Affine abs(const Affine& x);
Affine min(const Affine& x, const Affine& y);
Affine max(const Affine& x, const Affine& y);
Affine floor(const Affine& x);
Affine ceil(const Affine& x);
Affine fract(const Affine& x);
Affine mod(const Affine& a, const Affine& b);
Affine step(const Affine& edge, const Affine& x);
Affine smoothstep(const Affine& e0, const Affine& e1, const Affine& x);
Affine clamp(const Affine& x, const Affine& lo, const Affine& hi);
Affine mix(const Affine& a, const Affine& b, const Affine& t);

// The join: a form that contains both a and b (for every noise assignment, both values lie in
// its range at that assignment): the midpoint form (a + b)/2 plus a new symbol of radius
// rad((a - b)/2) + max(err_a, err_b) with the masks of both (and of extra_mask).
Affine join(const Affine& a, const Affine& b, GroupMask extra_mask = 0);

// ---- comparisons: over the range of the difference (correlations count) ------------------------
Bool3 operator<(const Affine& x, const Affine& y);
Bool3 operator<=(const Affine& x, const Affine& y);
Bool3 operator>(const Affine& x, const Affine& y);
Bool3 operator>=(const Affine& x, const Affine& y);
Bool3 operator<(const Affine& x, double y);
Bool3 operator<=(const Affine& x, double y);
Bool3 operator>(const Affine& x, double y);
Bool3 operator>=(const Affine& x, double y);
Bool3 operator<(double x, const Affine& y);
Bool3 operator<=(double x, const Affine& y);
Bool3 operator>(double x, const Affine& y);
Bool3 operator>=(double x, const Affine& y);

// a where cond is true, b where false, join(a, b) with the condition's groups (flagged
// Discontinuity) where unknown.
Affine select(Bool3 cond, const Affine& a, const Affine& b);
inline Affine select(bool cond, const Affine& a, const Affine& b) { return cond ? a : b; }

inline double lower(const Affine& x) noexcept { return x.range().lo(); }
inline double upper(const Affine& x) noexcept { return x.range().hi(); }
inline Interval to_interval(const Affine& x) noexcept { return x.range(); }

inline Affine& Affine::operator+=(const Affine& o) { return *this = *this + o; }
inline Affine& Affine::operator-=(const Affine& o) { return *this = *this - o; }
inline Affine& Affine::operator*=(const Affine& o) { return *this = *this * o; }
inline Affine& Affine::operator/=(const Affine& o) { return *this = *this / o; }
inline Affine& Affine::operator+=(double o) { return *this = *this + o; }
inline Affine& Affine::operator-=(double o) { return *this = *this - o; }
inline Affine& Affine::operator*=(double o) { return *this = *this * o; }
inline Affine& Affine::operator/=(double o) { return *this = *this / o; }

template <class NoiseFn>
Interval Affine::evaluate(NoiseFn&& value) const {
  if (is_entire()) return Interval::entire(flags_);
  // Each product and sum is rounded to nearest; bound the rounding by u per operation on the
  // running magnitude and fold it in with err.
  double v = centre_;
  UpperSum slack;
  slack.add_exact(err_);
  for (int i = 0; i < n_; ++i) {
    const double e = value(SymbolId(ids_[i]));
    const double p = coefs_[i] * e;
    v += p;
    slack.add(kUnitRoundoff * (std::fabs(p) + std::fabs(v)), 3);
    slack.add_underflow(2);
  }
  const double s = slack.value();
  return Interval::raw(next_down(v - s), next_up(v + s), flags_);
}

}  // namespace aa
