#pragma once
// Internal to bake/aa: the pieces every Affine operation is built from. Not for users.
#include "aa/affine.hpp"

namespace aa::detail {

// Room for the terms of an intermediate result before condensation (two full forms and a new
// symbol).
inline constexpr int kScratchTerms = 2 * kMaxSymbols + 2;

struct TermBuffer {
  std::uint64_t ids[kScratchTerms];
  double coefs[kScratchTerms];
};

struct AffineOps {
  // The context of a binary operation; throws std::invalid_argument for two different ones.
  static AffineContext* context_of(const Affine& x, const Affine& y);

  // Where the terms of z are written: z's own storage when `needed` terms fit, else `scratch`.
  static std::uint64_t* ids_target(Affine& z, TermBuffer& scratch, int needed) noexcept {
    return needed <= kMaxSymbols ? z.ids_ : scratch.ids;
  }
  static double* coefs_target(Affine& z, TermBuffer& scratch, int needed) noexcept {
    return needed <= kMaxSymbols ? z.coefs_ : scratch.coefs;
  }

  // Completes z from n terms in (ids, coefs) (z's own storage or a scratch buffer): condenses the
  // smallest non-input terms into err if there are more than K (or than the capacity), sets
  // err = err_sum.value(), and turns z into the entire form (Overflow) if anything is not finite.
  static void finish(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum) {
    const int budget = z.ctx_ != nullptr ? z.ctx_->max_symbols() : kMaxSymbols;
    if (n <= budget && ids == z.ids_) {  // the common case: in place, within the budget
      z.n_ = static_cast<std::uint16_t>(n);
      z.err_ = err_sum.value();
      if (!(std::fabs(z.err_) <= kMaxDouble) || !(std::fabs(z.centre_) <= kMaxDouble)) set_entire(z, z.flags_ | Flag::Overflow);
      return;
    }
    finish_slow(z, ids, coefs, n, err_sum);
  }
  static void finish_slow(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum);

  // alpha * x + mid(band) + rad(band) * e_new, where e_new is a new symbol with x's groups (and
  // extra_mask) when x has a context, else part of err. This is how every univariate non-affine
  // operation ends: f(t) lies in alpha * t + band for all t in the range of x.
  // f_range: an interval containing f over the range of x (the result's bound).
  static Affine apply_linear(const Affine& x, double alpha, const Interval& band, const Interval& f_range,
                             Flags flags, GroupMask extra_mask = 0);

  // x * c with c a double, OR-ing extra flags.
  static Affine scale(const Affine& x, double c, Flags extra);

  // x / c with c a double.
  static Affine divide(const Affine& x, double c);
  // sx * x + c with sx = +-1 and c a double: the terms are copied, the centre's rounding error is
  // exact (TwoSum).
  static Affine add_constant(const Affine& x, bool negate, double c);

  // The narrow-range form of a univariate f around m: for every t in the range of x,
  //   f(t) in fm + d1 (t - m) + [min(0, c_lo), max(0, c_hi)] (t - m)^2 / 2 + [-fm_err, fm_err]
  //        + [-d1_err, d1_err] |t - m|,
  // with |t - m| <= hmax: Taylor at m with the Lagrange remainder, f'' in [c_lo, c_hi] over the
  // range, f(m) and f'(m) known to within fm_err and d1_err. The result is d1 x + the band's
  // midpoint + its radius on a new symbol; every rounding is bounded in plain floating point and
  // folded into err. f_range becomes the bound.
  struct Taylor {
    double m, hmax, fm, fm_err, d1, d1_err, c_lo, c_hi;
    Interval f_range;
  };
  static Affine apply_taylor(const Affine& x, const Taylor& t, Flags flags);
  static Affine add(const Affine& x, const Affine& y, bool subtract);
  static Affine multiply(const Affine& x, const Affine& y);
  static Affine join(const Affine& a, const Affine& b, GroupMask extra_mask);
  static Affine make_entire(Flags f) noexcept;
  static void set_entire(Affine& z, Flags f) noexcept {
    z.centre_ = 0.0;
    z.err_ = kInf;
    z.blo_ = -kInf;
    z.bhi_ = kInf;
    z.ctx_ = nullptr;
    z.n_ = 0;
    z.err_mask_ = 0;
    z.flags_ = f;
  }

  // Intersects z's bound with r (both contain the true values of z).
  static Affine& restrict(Affine& z, const Interval& r) noexcept {
    if (z.is_entire()) return z;
    const double lo = std::max(z.blo_, r.lo()), hi = std::min(z.bhi_, r.hi());
    if (lo <= hi) {
      z.blo_ = lo;
      z.bhi_ = hi;
    }
    return z;
  }
  static void set_bound(Affine& z, const Interval& r) noexcept {
    z.blo_ = r.lo();
    z.bhi_ = r.hi();
  }

  // Raw access for the elementary functions.
  static Affine& set_flags(Affine& z, Flags f) noexcept {
    z.flags_ |= f;
    return z;
  }
};

}  // namespace aa::detail
