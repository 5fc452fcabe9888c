#pragma once
// Internal to bake/aa: the pieces every Affine operation is built from. Not for users.
#include "aa/affine.hpp"

namespace aa::detail {

// Room for the terms of any intermediate result before condensation. The widest producer is
// sum_of_products over kMaxBlockInputs pairs of full forms: 2 kMaxBlockInputs lists of at most
// kMaxSymbols terms each, all with different symbols, plus its new symbol; linear_form merges at
// most kMaxBlockInputs forms plus one symbol, multiply and join two forms plus one. Every producer
// states the count it may write (`needed`) and ids_target() checks it against this capacity, so
// no operand mix and no budget can write past the buffer.
inline constexpr int kScratchTerms = 2 * kMaxBlockInputs * kMaxSymbols + 2;
// Condensation keys carry a term's index in their low bits (see finish_slow).
inline constexpr int kKeyIndexBits = 9;
static_assert(kScratchTerms <= (1 << kKeyIndexBits), "condensation keys must index every scratch term");

struct TermBuffer {
  std::uint64_t ids[kScratchTerms];
  double coefs[kScratchTerms];
};

// How far a form's explicit bound must cut into its affine range (as a fraction of the affine
// width, on either side) to be kept: a bound that does not narrow the range at all is dropped, so
// that later scalings and shifts need not carry it. Dropping a bound never affects rigour, only
// tightness; any fraction above 0 measurably loses exact range ends (a box ending on a noise
// lattice plane then reaches into the next cell: 1.7x the noise cells for marble in Table 1).
inline constexpr double kBoundKeepFraction = 0.0;

// Upper bound on sum |c_i| + err for n terms: four partial sums (n - 1 roundings in all, in any
// order), then the UpperSum margin.
inline double radius_of(const double* c, int n, double err) noexcept {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += std::fabs(c[i]);
    s1 += std::fabs(c[i + 1]);
    s2 += std::fabs(c[i + 2]);
    s3 += std::fabs(c[i + 3]);
  }
  for (; i < n; ++i) s0 += std::fabs(c[i]);
  const double s = (s0 + s1) + (s2 + s3);
  UpperSum r;
  r.add_exact(err);
  if (n > 1)
    r.add(s, n);  // a rounded sum of exact values (no underflow in sums)
  else
    r.add_exact(s);
  return r.value();
}

struct AffineOps {
  // The context of a binary operation; throws std::invalid_argument for two different ones.
  static AffineContext* context_of(const Affine& x, const Affine& y);

  // Where the terms of z are written: z's own storage when `needed` terms fit, else `scratch`.
  // `needed` never exceeds kScratchTerms (see there); the check documents and enforces it.
  static std::uint64_t* ids_target(Affine& z, TermBuffer& scratch, int needed) noexcept {
    check_needed(needed);
    return needed <= kMaxSymbols ? z.ids_ : scratch.ids;
  }
  static double* coefs_target(Affine& z, TermBuffer& scratch, int needed) noexcept {
    return needed <= kMaxSymbols ? z.coefs_ : scratch.coefs;
  }
  static void check_needed(int needed) noexcept {
    if (needed > kScratchTerms) __builtin_trap();  // unreachable by the counts above
  }

  // Completes z from n terms in (ids, coefs) (z's own storage or a scratch buffer): condenses the
  // smallest non-input terms into err if there are more than K (or than the capacity), sets
  // err = err_sum.value() and the radius, drops an explicit bound that does not narrow the affine
  // range, and turns z into the entire form (Overflow) if anything is not finite.
  static void finish(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum) {
    const int budget = z.ctx_ != nullptr ? z.ctx_->max_symbols() : kMaxSymbols;
    if (n <= budget && ids == z.ids_) {  // the common case: in place, within the budget
      z.n_ = static_cast<std::uint16_t>(n);
      z.err_ = err_sum.value();
      z.rad_ = radius_of(z.coefs_, n, z.err_);
      finish_checks(z);
      return;
    }
    finish_slow(z, ids, coefs, n, err_sum);
  }
  // finish() for terms whose sum of magnitudes the caller has bounded (terms_rad >= sum |coefs|,
  // exactly): no pass over the terms unless they must be condensed.
  static void finish_with_radius(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum,
                                 double terms_rad) {
    const int budget = z.ctx_ != nullptr ? z.ctx_->max_symbols() : kMaxSymbols;
    if (n <= budget && ids == z.ids_) {
      z.n_ = static_cast<std::uint16_t>(n);
      z.err_ = err_sum.value();
      z.rad_ = above_rounded(z.err_ + terms_rad);
      finish_checks(z);
      return;
    }
    finish_slow(z, ids, coefs, n, err_sum);
  }
  static void finish_slow(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum);

  // Writes alpha x_i for every term of x to (oi, oc) and returns the OR of the ids. With
  // R = radius(x) - error(x) >= sum |x_i|, the products' magnitudes sum to at most
  // (1 + u) |alpha| R + n eta (scaled_terms_radius) and their rounding errors to at most
  // u (1 + u) |alpha| R + n eta.
  static std::uint64_t scale_terms(const Affine& x, double alpha, std::uint64_t* __restrict oi,
                                   double* __restrict oc) noexcept {
    const int n = x.n_;
    const std::uint64_t* __restrict xi = x.ids_;
    const double* __restrict xc = x.coefs_;
    std::uint64_t bits = 0;
    for (int i = 0; i < n; ++i) {
      oi[i] = xi[i];
      oc[i] = alpha * xc[i];
      bits |= xi[i];
    }
    return bits;
  }
  static double terms_radius(const Affine& x) noexcept { return x.rad_ - x.err_; }  // one rounding
  // Upper bound on sum |fl(alpha x_i)| (see scale_terms).
  static double scaled_terms_radius(const Affine& x, double alpha) noexcept {
    return up_err(std::fabs(alpha) * terms_radius(x), x.n_ + 1);
  }
  static void finish_checks(Affine& z) noexcept {
    if (!(std::fabs(z.centre_) <= kMaxDouble) || !(z.rad_ <= kMaxDouble)) {
      z.set_entire(z.flags_ | Flag::Overflow);
      return;
    }
    if (z.has_bound_) drop_loose_bound(z);
  }
  // Keeps the explicit bound only where it narrows [centre - rad, centre + rad] by more than
  // kBoundKeepFraction of the width on a side (plain arithmetic: this only chooses, see there).
  static void drop_loose_bound(Affine& z) noexcept {
    const double cut = z.rad_ * (2.0 * kBoundKeepFraction);
    if (z.blo_ <= (z.centre_ - z.rad_) + cut && z.bhi_ >= (z.centre_ + z.rad_) - cut) z.has_bound_ = false;
  }

  // alpha * x + mid(band) + rad(band) * e_new, where e_new is a new symbol with x's groups (and
  // extra_mask) when x has a context, else part of err. This is how every univariate non-affine
  // operation ends: f(t) lies in alpha * t + band for all t in the range of x.
  // f_range: an interval containing f over the range of x (the result's bound).
  static Affine apply_linear(const Affine& x, double alpha, const Interval& band, const Interval& f_range, Flags flags,
                             GroupMask extra_mask = 0);

  // x / c with c a double.
  static Affine divide(const Affine& x, double c);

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
  static Affine linear_form(double c0, std::span<const double> g, std::span<const Affine* const> x,
                            std::span<const double> m, double delta, const Interval& bound, Flags flags);
  static Affine multiply(const Affine& x, const Affine& y);
  static Affine sum_of_products(std::span<const Affine* const> x, std::span<const Affine* const> y,
                                std::span<const double> w);
  static Affine join(const Affine& a, const Affine& b, GroupMask extra_mask);
  static Affine make_entire(Flags f) noexcept {
    Affine z;
    z.set_entire(f);
    return z;
  }
  static void set_entire(Affine& z, Flags f) noexcept { z.set_entire(f); }
  static Affine scale(const Affine& x, double c, Flags extra) { return x.scaled(c, extra); }

  // Intersects z's bound with r (both contain the true values of z).
  static Affine& restrict(Affine& z, const Interval& r) noexcept {
    if (z.is_entire()) return z;
    const Interval b = z.bound();
    const double lo = std::max(b.lo(), r.lo()), hi = std::min(b.hi(), r.hi());
    if (lo <= hi) {
      z.blo_ = lo;
      z.bhi_ = hi;
      z.has_bound_ = true;
      drop_loose_bound(z);
    }
    return z;
  }
  // Sets the explicit bound (before finish(), which decides whether to keep it).
  static void set_bound(Affine& z, const Interval& r) noexcept {
    z.blo_ = r.lo();
    z.bhi_ = r.hi();
    z.has_bound_ = true;
  }

  // Raw access for the elementary functions.
  static Affine& set_flags(Affine& z, Flags f) noexcept {
    z.flags_ |= f;
    return z;
  }
};

}  // namespace aa::detail
