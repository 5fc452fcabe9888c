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
// * Radius: every form keeps an upper bound radius() on sum_i |x_i| + err, maintained by each
//   operation (O(1) for scalings and shifts, one pass over the output terms otherwise), so range()
//   and the rounding-error bounds of later operations never loop over the terms again.
// * Range bound: a form may also carry an interval known to contain its true values (bound():
//   interval arithmetic on the operands' bounds, or the range of the function over the argument's
//   range, e.g. [-1, 1] for sin, [0, inf) for sqr). It is kept only where it is narrower than the
//   affine range (otherwise bound() is the affine range and linear operations skip it). range() is
//   the intersection of the affine range with it, so a result is never looser than interval
//   arithmetic on the same ranges at each step, and the next non-affine operation approximates its
//   function over that tighter range. This is rigorous for the same reason as domain clipping: the
//   approximation only has to hold at the true values, and they lie in the bound.
#include <cstdint>
#include <span>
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

  // Upper bound on sum |x_i| + err (kept up to date by every operation: O(1)).
  double radius() const noexcept { return rad_; }
  // The outward-rounded affine range [centre - radius, centre + radius], intersected with
  // bound(), with the form's flags.
  Interval range() const noexcept;
  // The interval bound carried along (see above); the affine range where the form carries none.
  Interval bound() const noexcept;
  bool has_bound() const noexcept { return has_bound_; }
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
  friend Affine operator-(const Affine& x);
  friend Affine operator+(const Affine& x, double c);
  friend Affine operator+(double c, const Affine& x);
  friend Affine operator-(const Affine& x, double c);
  friend Affine operator-(double c, const Affine& x);
  friend Affine operator*(const Affine& x, double c);
  friend Affine operator*(double c, const Affine& x);
  void copy_from(const Affine& o) noexcept;
  // sx x + c with sx = +-1 (the terms copied, the centre's rounding error exact by TwoSum).
  Affine shifted(bool negate, double c) const noexcept;
  // x c, OR-ing extra flags.
  Affine scaled(double c, Flags extra) const noexcept;
  void set_entire(Flags f) noexcept {
    centre_ = 0.0;
    err_ = kInf;
    rad_ = kInf;
    ctx_ = nullptr;
    n_ = 0;
    err_mask_ = 0;
    flags_ = f;
    has_bound_ = false;
  }
  // Condenses (more than K terms) and checks for overflow: the out-of-line end of scaled().
  void finish_scaled() noexcept;

  double centre_ = 0.0;
  double err_ = 0.0;
  double rad_ = 0.0;              // radius()
  double blo_ = 0.0, bhi_ = 0.0;  // bound() when has_bound_
  AffineContext* ctx_ = nullptr;
  std::uint16_t n_ = 0;
  GroupMask err_mask_ = 0;
  Flags flags_;
  bool has_bound_ = false;
  // Only the first n_ entries are meaningful (and copied).
  std::uint64_t ids_[kMaxSymbols];
  double coefs_[kMaxSymbols];
};

// ---- linear operations (shifts and scalings inline below; the rest in affine.cpp) ---------------
Affine operator+(const Affine& x, const Affine& y);
Affine operator-(const Affine& x, const Affine& y);
Affine operator/(const Affine& x, double c);
inline Affine operator+(const Affine& x) { return x; }
inline Affine operator-(const Affine& x) { return x.scaled(-1.0, {}); }
inline Affine operator+(const Affine& x, double c) { return x.shifted(false, c); }
inline Affine operator+(double c, const Affine& x) { return x.shifted(false, c); }
inline Affine operator-(const Affine& x, double c) { return x.shifted(false, -c); }
inline Affine operator-(double c, const Affine& x) { return x.shifted(true, c); }
inline Affine operator*(const Affine& x, double c) { return x.scaled(c, {}); }
inline Affine operator*(double c, const Affine& x) { return x.scaled(c, {}); }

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
// Added for the RenderMan shaders (affine_elementary.cpp states each method and domain edge):
Affine asin(const Affine& x);  // x clipped to [-1, 1] (DomainClipped)
Affine acos(const Affine& x);  // x clipped to [-1, 1] (DomainClipped)
Affine sinh(const Affine& x);
Affine cosh(const Affine& x);
Affine tanh(const Affine& x);
Affine exp2(const Affine& x);
Affine log2(const Affine& x);  // as log: a range reaching 0 or below gives the whole line
Affine log10(const Affine& x);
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

// ---- block approximations ----------------------------------------------------------------------
// The affine form  c0 + sum_k g[k] (x[k] - m[k]) + delta e_new  for up to kMaxBlockInputs forms
// x[k] of one context: how a block approximation of a smooth function f of several values ends
// (a Taylor or mean-value form around the point m, whose remainder and whose errors in c0 and g
// the caller has bounded by delta, so that f(x) lies in the form at every true x). e_new is a new
// symbol with the groups of all x[k] (part of err for constant inputs); the rounding of the
// centre and of the coefficients goes to err; bound() is `bound` (an interval containing f over
// the true values). Non-finite input or delta gives the entire form (Overflow).
// x with its bound() intersected with r, which must contain every true value of x (a range known
// by other means, e.g. interval arithmetic on the same inputs): range() and the next non-affine
// operation then use the tighter of the two, while the form keeps its correlations.
Affine intersect_bound(const Affine& x, const Interval& r);
inline constexpr int kMaxBlockInputs = 4;
Affine linear_form(double c0, std::span<const double> g, std::span<const Affine* const> x, std::span<const double> m,
                   double delta, const Interval& bound, Flags flags = {});

// sum_k w[k] x[k] y[k] (w[k] = +1 or -1, at most kMaxBlockInputs products) as one operation: the
// linear part and the anonymous and rounding errors are those of the products and sums done one
// by one, and all the quadratic terms share one new symbol (those of separate products are fresh
// symbols used nowhere else, so nothing correlates with them). A pair whose two operands are the
// same form is a square: its quadratic part X^2 lies in [0, R^2] (R the radius), as for sqr.
// Used for dot and cross products.
Affine sum_of_products(std::span<const Affine* const> x, std::span<const Affine* const> y, std::span<const double> w);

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

inline void Affine::copy_from(const Affine& o) noexcept {
  centre_ = o.centre_;
  err_ = o.err_;
  rad_ = o.rad_;
  blo_ = o.blo_;
  bhi_ = o.bhi_;
  ctx_ = o.ctx_;
  n_ = o.n_;
  err_mask_ = o.err_mask_;
  flags_ = o.flags_;
  has_bound_ = o.has_bound_;
  for (int i = 0; i < n_; ++i) {
    ids_[i] = o.ids_[i];
    coefs_[i] = o.coefs_[i];
  }
}

inline Interval Affine::range() const noexcept {
  if (is_entire()) return Interval::entire(flags_);
  double lo = centre_, hi = centre_;
  if (rad_ != 0.0) {
    // TwoSum tells whether each end was rounded inwards: exact ends stay exact (an input's
    // [0, 1] stays [0, 1]), rounded ones step out (branch-free selects; an overflowed end is
    // infinite, where the NaN error selects no step).
    lo = centre_ - rad_;
    hi = centre_ + rad_;
    const double elo = two_sum_error(centre_, -rad_, lo), ehi = two_sum_error(centre_, rad_, hi);
    lo = elo < 0.0 ? below_rounded(lo) : lo;
    hi = ehi > 0.0 ? above_rounded(hi) : hi;
  }
  if (has_bound_) {
    // Both contain the true values, so they overlap; guard anyway.
    const double blo = lo > blo_ ? lo : blo_, bhi = hi < bhi_ ? hi : bhi_;
    if (blo <= bhi) return Interval::raw(blo, bhi, flags_);
  }
  return Interval::raw(lo, hi, flags_);
}

inline Interval Affine::bound() const noexcept {
  if (has_bound_) return Interval::raw(blo_, bhi_, flags_);
  return range();
}

// sx x + c: the terms are copied (negated exactly), the centre's rounding error is exact (TwoSum)
// and joins err, rounded up; the radius grows by the same amount.
inline Affine Affine::shifted(bool negate, double c) const noexcept {
  Affine z;
  if (!(std::fabs(c) <= kMaxDouble)) {
    z.set_entire(flags_ | Flag::NonFiniteInput);
    return z;
  }
  if (is_entire()) {
    z.set_entire(flags_);
    return z;
  }
  const double sx = negate ? -1.0 : 1.0;
  const int n = n_;
  z.ctx_ = ctx_;
  z.flags_ = flags_;
  z.err_mask_ = err_mask_;
  z.n_ = static_cast<std::uint16_t>(n);
  const std::uint64_t* __restrict xi = ids_;
  const double* __restrict xc = coefs_;
  std::uint64_t* __restrict zi = z.ids_;
  double* __restrict zc = z.coefs_;
  for (int i = 0; i < n; ++i) {
    zi[i] = xi[i];
    zc[i] = sx * xc[i];
  }
  const double x0 = sx * centre_;
  z.centre_ = x0 + c;
  const double e = std::fabs(two_sum_error(x0, c, z.centre_));
  if (e == 0.0) {
    z.err_ = err_;
    z.rad_ = rad_;
  } else {
    // rad_ - err_ (rounded up) still bounds the terms; the new err is added to it.
    z.err_ = add_up(err_, e);
    z.rad_ = add_up(sub_up(rad_, err_), z.err_);
  }
  if (has_bound_) {
    z.has_bound_ = true;
    z.blo_ = add_down(negate ? -bhi_ : blo_, c);
    z.bhi_ = add_up(negate ? -blo_ : bhi_, c);
  }
  if (!(std::fabs(z.centre_) <= kMaxDouble) || !(z.rad_ <= kMaxDouble)) [[unlikely]]
    z.set_entire(flags_ | Flag::Overflow);
  return z;
}

// x c: each coefficient x_i c rounds with error <= u |fl(x_i c)| + eta; their sum is at most
// u (1 + u) |c| radius(x) + n eta, so the error bound needs no pass over the terms, and neither
// does the new radius: sum |fl(x_i c)| <= (1 + u) |c| sum |x_i| + n eta. c = +-2^k (k >= 0) is exact.
inline Affine Affine::scaled(double c, Flags extra) const noexcept {
  Affine z;
  if (!(std::fabs(c) <= kMaxDouble)) {
    z.set_entire(flags_ | extra | Flag::NonFiniteInput);
    return z;
  }
  if (is_entire()) {
    z.set_entire(flags_ | extra);
    return z;
  }
  const int n = n_;
  z.ctx_ = ctx_;
  z.flags_ = flags_ | extra;
  if (c == 0.0) return z;  // the exact zero (the bound is [0, 0] too)
  z.n_ = static_cast<std::uint16_t>(n);
  z.centre_ = centre_ * c;
  const std::uint64_t* __restrict xi = ids_;
  const double* __restrict xc = coefs_;
  std::uint64_t* __restrict zi = z.ids_;
  double* __restrict zc = z.coefs_;
  std::uint64_t id_bits = 0;
  for (int i = 0; i < n; ++i) {
    zi[i] = xi[i];
    zc[i] = xc[i] * c;
    id_bits |= xi[i];
  }
  const double ac = std::fabs(c);
  // A power of two >= 1 scales every coefficient, err and the radius exactly (no underflow; an
  // overflow shows in the checks below), so exact range ends stay exact.
  const bool exact = ac >= 1.0 && (std::bit_cast<std::uint64_t>(ac) & 0x000fffffffffffffu) == 0;
  if (exact) {
    z.err_ = err_ * ac;
    z.rad_ = rad_ * ac;
    z.err_mask_ = err_mask_;
  } else {
    // |c| err (1 rounding), u |fl(x0 c)| + u (1 + u) |c| radius (4 roundings); etas: each product,
    // the centre, |c| err, u (...)
    z.err_ = up_err(ac * err_ + kUnitRoundoff * (std::fabs(z.centre_) + ac * rad_), 2 * n + 4);
    // sum |fl(x_i c)| <= (1 + u) |c| (radius - err) + n eta (the difference, the product, (1 + u)
    // and the sum with the new err, exact: 4 roundings)
    z.rad_ = up_err(ac * (rad_ - err_) + z.err_, n + 1);
    z.err_mask_ = err_mask_ | mask_of_bits(id_bits);  // the roundings of the terms
  }
  if (has_bound_) {
    z.has_bound_ = true;
    if (c >= 0.0) {
      z.blo_ = mul_down(blo_, c);
      z.bhi_ = mul_up(bhi_, c);
    } else {
      z.blo_ = mul_down(bhi_, c);
      z.bhi_ = mul_up(blo_, c);
    }
  }
  if (ctx_ != nullptr && n > ctx_->max_symbols()) [[unlikely]]
    z.finish_scaled();
  if (!(std::fabs(z.centre_) <= kMaxDouble) || !(z.rad_ <= kMaxDouble)) [[unlikely]]
    z.set_entire(z.flags_ | Flag::Overflow);
  return z;
}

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
