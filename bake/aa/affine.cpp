// Affine forms: construction, the context, linear operations, multiplication, join and the
// condensation of symbols beyond the budget K.
#include <algorithm>
#include <cstring>

#include "aa/affine.hpp"
#include "aa/affine_ops.hpp"

namespace aa {

using detail::AffineOps;
using detail::TermBuffer;

// ---- context -----------------------------------------------------------------------------------
AffineContext::AffineContext(int max_symbols) : max_symbols_(max_symbols) {
  if (max_symbols < 1 || max_symbols > kMaxSymbols)
    throw std::invalid_argument("aa::AffineContext: symbol budget must be in 1..32");
}

void AffineContext::set_max_symbols(int k) {
  if (k < 1 || k > kMaxSymbols || k < inputs_)
    throw std::invalid_argument("aa::AffineContext: symbol budget must be in 1..32 and hold the inputs");
  max_symbols_ = k;
}

Affine AffineContext::input(double centre, double radius, Group g) {
  if (inputs_ >= max_symbols_)
    throw std::length_error("aa::AffineContext: more input symbols than the symbol budget K");
  if (!std::isfinite(centre) || !std::isfinite(radius) || radius < 0.0)
    return Affine::entire(Flag::NonFiniteInput);
  ++inputs_;
  Affine x;
  x.ctx_ = this;
  x.centre_ = centre;
  x.blo_ = sub_down(centre, radius);
  x.bhi_ = add_up(centre, radius);
  const SymbolId id = SymbolId::make(next_serial_++, true, mask_of(g));
  if (radius > 0.0) {
    x.ids_[0] = id.bits();
    x.coefs_[0] = radius;
    x.n_ = 1;
  }
  return x;
}

Affine AffineContext::input(const Interval& range, Group g) {
  if (!range.is_bounded()) {
    Affine e = Affine::entire(range.flags() | Flag::NonFiniteInput);
    return e;
  }
  const double c = range.mid();
  const double r = std::max(sub_up(range.hi(), c), sub_up(c, range.lo()));
  Affine x = input(c, r, g);
  x.add_flags(range.flags());
  return x;
}

// ---- form basics -------------------------------------------------------------------------------
Affine::Affine(double v) noexcept : centre_(v), blo_(v), bhi_(v) {
  if (!std::isfinite(v)) *this = entire(Flag::NonFiniteInput);
}

void Affine::copy_from(const Affine& o) noexcept {
  centre_ = o.centre_;
  err_ = o.err_;
  blo_ = o.blo_;
  bhi_ = o.bhi_;
  ctx_ = o.ctx_;
  n_ = o.n_;
  err_mask_ = o.err_mask_;
  flags_ = o.flags_;
  for (int i = 0; i < n_; ++i) {
    ids_[i] = o.ids_[i];
    coefs_[i] = o.coefs_[i];
  }
}

Affine Affine::entire(Flags flags) noexcept { return AffineOps::make_entire(flags); }

Affine Affine::from_interval(const Interval& iv) noexcept {
  if (!iv.is_bounded()) return entire(iv.flags() | Flag::Overflow);
  Affine x;
  x.centre_ = iv.mid();
  x.err_ = iv.rad();
  x.flags_ = iv.flags();
  x.blo_ = iv.lo();
  x.bhi_ = iv.hi();
  return x;
}

double Affine::coefficient(SymbolId s) const noexcept {
  const std::uint64_t key = s.bits();
  const std::uint64_t* end = ids_ + n_;
  const std::uint64_t* it = std::lower_bound(ids_, end, key);
  return (it != end && *it == key) ? coefs_[it - ids_] : 0.0;
}

GroupMask Affine::mask() const noexcept {
  GroupMask m = err_mask_;
  for (int i = 0; i < n_; ++i) m |= mask_of_bits(ids_[i]);
  return m;
}

double Affine::radius() const noexcept {
  if (is_entire()) return kInf;
  UpperSum r;
  r.add_exact(err_);
  double s = 0.0;
  for (int i = 0; i < n_; ++i) s += std::fabs(coefs_[i]);
  // s is a sum of exact values rounded n-1 times: within the UpperSum contract for n <= 32.
  if (n_ > 1) r.add(s, n_);  // a rounded sum of exact values (no underflow in sums)
  else r.add_exact(s);
  return r.value();
}

Interval Affine::range() const noexcept {
  if (is_entire()) return Interval::entire(flags_);
  const double r = radius();
  double lo = centre_, hi = centre_;
  if (r != 0.0) {
    lo = sub_down(centre_, r);
    hi = add_up(centre_, r);
  }
  // Both contain the true values, so they overlap; guard anyway.
  const double blo = std::max(lo, blo_), bhi = std::min(hi, bhi_);
  if (blo <= bhi) return Interval::raw(blo, bhi, flags_);
  return Interval::raw(lo, hi, flags_);
}

// ---- shared machinery --------------------------------------------------------------------------
namespace detail {

Affine AffineOps::make_entire(Flags f) noexcept {
  Affine z;
  set_entire(z, f);
  return z;
}

AffineContext* AffineOps::context_of(const Affine& x, const Affine& y) {
  if (x.ctx_ == nullptr) return y.ctx_;
  if (y.ctx_ != nullptr && y.ctx_ != x.ctx_)
    throw std::invalid_argument("aa::Affine: forms of two different AffineContexts combined");
  return x.ctx_;
}

void AffineOps::finish_slow(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum) {
  const int budget = z.ctx_ != nullptr ? z.ctx_->max_symbols() : kMaxSymbols;
  if (n > budget) {
    // Condense the r smallest non-input terms (inputs never are; a context holds at most K of
    // them, so there are at least r others). Sorted order is kept by compacting in place.
    const int r = n - budget;
    bool drop[kScratchTerms] = {};
    if (r == 1) {
      int best = -1;
      double best_mag = kInf;
      for (int i = 0; i < n; ++i) {
        if (is_input_bits(ids[i])) continue;
        const double m = std::fabs(coefs[i]);
        if (m < best_mag || best < 0) {
          best_mag = m;
          best = i;
        }
      }
      if (best >= 0) drop[best] = true;
    } else {
      int idx[kScratchTerms];
      int m = 0;
      for (int i = 0; i < n; ++i)
        if (!is_input_bits(ids[i])) idx[m++] = i;
      const int take = std::min(r, m);
      if (take > 0)
        std::nth_element(idx, idx + take - 1, idx + m, [&](int a, int b) {
        return std::fabs(coefs[a]) < std::fabs(coefs[b]);
      });
      for (int k = 0; k < take; ++k) drop[idx[k]] = true;
    }
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (drop[i]) {
        err_sum.add_exact(std::fabs(coefs[i]));
        z.err_mask_ |= mask_of_bits(ids[i]);
      } else {
        z.ids_[k] = ids[i];
        z.coefs_[k] = coefs[i];
        ++k;
      }
    }
    n = k;
  } else if (ids != z.ids_) {
    std::memcpy(z.ids_, ids, sizeof(std::uint64_t) * n);
    std::memcpy(z.coefs_, coefs, sizeof(double) * n);
  }
  z.n_ = static_cast<std::uint16_t>(n);
  z.err_ = err_sum.value();
  if (!std::isfinite(z.err_) || !std::isfinite(z.centre_)) set_entire(z, z.flags_ | Flag::Overflow);
}

// x +- y: coefficients add exactly where only one form holds a symbol; each shared sum rounds
// with error <= u |sum|, the centre's rounding error is exact (TwoSum).
Affine AffineOps::add(const Affine& x, const Affine& y, bool subtract) {
  Affine z;
  if (x.is_entire() || y.is_entire()) { set_entire(z, x.flags_ | y.flags_); return z; }
  z.ctx_ = context_of(x, y);
  z.flags_ = x.flags_ | y.flags_;
  z.err_mask_ = x.err_mask_ | y.err_mask_;
  const double sy = subtract ? -1.0 : 1.0;
  const double yc = sy * y.centre_;
  z.centre_ = x.centre_ + yc;
  const Interval b = subtract ? x.bound() - y.bound() : x.bound() + y.bound();
  z.blo_ = b.lo();
  z.bhi_ = b.hi();
  UpperSum err;
  err.add_exact(x.err_);
  err.add_exact(y.err_);
  err.add_exact(std::fabs(two_sum_error(x.centre_, yc, z.centre_)));

  TermBuffer scratch;
  const int needed = x.n_ + y.n_;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  int i = 0, j = 0, k = 0;
  double s = 0.0;
  GroupMask rounded_mask = 0;
  while (i < x.n_ && j < y.n_) {
    const std::uint64_t a = x.ids_[i], b = y.ids_[j];
    if (a == b) {
      const double c = x.coefs_[i] + sy * y.coefs_[j];
      s += std::fabs(c);
      rounded_mask |= mask_of_bits(a);
      if (c != 0.0) {
        oi[k] = a;
        oc[k++] = c;
      }
      ++i;
      ++j;
    } else if (a < b) {
      oi[k] = a;
      oc[k++] = x.coefs_[i++];
    } else {
      oi[k] = b;
      oc[k++] = sy * y.coefs_[j++];
    }
  }
  while (i < x.n_) {
    oi[k] = x.ids_[i];
    oc[k++] = x.coefs_[i++];
  }
  while (j < y.n_) {
    oi[k] = y.ids_[j];
    oc[k++] = sy * y.coefs_[j++];
  }
  if (s != 0.0) {
    err.add(kUnitRoundoff * s, needed + 1);  // s: a rounded sum of exact values; u * s may underflow
    err.add_underflow(1);
    z.err_mask_ |= rounded_mask;
  }
  finish(z, oi, oc, k, err);
  return z;
}

Affine AffineOps::add_constant(const Affine& x, bool negate, double c) {
  Affine z;
  if (!std::isfinite(c)) { set_entire(z, x.flags_ | Flag::NonFiniteInput); return z; }
  if (x.is_entire()) { set_entire(z, x.flags_); return z; }
  z.ctx_ = x.ctx_;
  z.flags_ = x.flags_;
  z.err_mask_ = x.err_mask_;
  const int n = x.n_;
  z.n_ = x.n_;
  if (negate) {
    for (int i = 0; i < n; ++i) {
      z.ids_[i] = x.ids_[i];
      z.coefs_[i] = -x.coefs_[i];
    }
  } else {
    for (int i = 0; i < n; ++i) {
      z.ids_[i] = x.ids_[i];
      z.coefs_[i] = x.coefs_[i];
    }
  }
  const double x0 = negate ? -x.centre_ : x.centre_;
  z.centre_ = x0 + c;
  const double e = std::fabs(two_sum_error(x0, c, z.centre_));
  if (e != 0.0) {
    UpperSum err;
    err.add_exact(x.err_);
    err.add_exact(e);
    z.err_ = err.value();
  } else {
    z.err_ = x.err_;
  }
  if (negate) {
    z.blo_ = add_down(-x.bhi_, c);
    z.bhi_ = add_up(-x.blo_, c);
  } else {
    z.blo_ = add_down(x.blo_, c);
    z.bhi_ = add_up(x.bhi_, c);
  }
  if (!(std::fabs(z.err_) <= kMaxDouble) || !(std::fabs(z.centre_) <= kMaxDouble)) set_entire(z, z.flags_ | Flag::Overflow);
  return z;
}

// x * c: each coefficient rounds with error <= u |x_i c| + eta.
Affine AffineOps::scale(const Affine& x, double c, Flags extra) {
  Affine z;
  if (!std::isfinite(c)) { set_entire(z, x.flags_ | extra | Flag::NonFiniteInput); return z; }
  if (x.is_entire()) { set_entire(z, x.flags_ | extra); return z; }
  z.ctx_ = x.ctx_;
  z.flags_ = x.flags_ | extra;
  z.err_mask_ = x.err_mask_;
  z.centre_ = x.centre_ * c;
  if (c >= 0.0) {
    z.blo_ = mul_down(x.blo_, c);
    z.bhi_ = mul_up(x.bhi_, c);
  } else {
    z.blo_ = mul_down(x.bhi_, c);
    z.bhi_ = mul_up(x.blo_, c);
  }
  UpperSum err;
  const double ac = std::fabs(c);
  if (x.err_ != 0.0) err.add(x.err_ * ac, 1);
  if (c == 0.0) {  // exact zero (the bound is [0, 0] too)
    z.centre_ = 0.0;
    z.err_mask_ = 0;
    return z;
  }
  double s = std::fabs(z.centre_);
  GroupMask mask = 0;
  const int n = x.n_;
  for (int i = 0; i < n; ++i) {
    const double v = x.coefs_[i] * c;
    s += std::fabs(v);
    mask |= mask_of_bits(x.ids_[i]);
    z.ids_[i] = x.ids_[i];
    z.coefs_[i] = v;
  }
  if (c != 1.0 && c != -1.0) {  // +-1 scale exactly
    err.add(kUnitRoundoff * s, n + 3);
    err.add_underflow(n + 2);  // each product (and x.err * |c|) may underflow
    z.err_mask_ |= mask;
  }
  finish(z, z.ids_, z.coefs_, n, err);
  return z;
}

Affine AffineOps::divide(const Affine& x, double c) {
  Affine z;
  if (c == 0.0) { set_entire(z, x.flags_ | Flag::DivisionByZero); return z; }
  if (!std::isfinite(c)) { set_entire(z, x.flags_ | Flag::NonFiniteInput); return z; }
  if (x.is_entire()) { set_entire(z, x.flags_); return z; }
  z.ctx_ = x.ctx_;
  z.flags_ = x.flags_;
  z.err_mask_ = x.err_mask_;
  z.centre_ = x.centre_ / c;
  set_bound(z, x.bound() / Interval(c));
  UpperSum err;
  const double ac = std::fabs(c);
  if (x.err_ != 0.0) err.add(x.err_ / ac, 1);
  double s = std::fabs(z.centre_);
  for (int i = 0; i < x.n_; ++i) {
    const double v = x.coefs_[i] / c;
    s += std::fabs(v);
    z.ids_[i] = x.ids_[i];
    z.coefs_[i] = v;
  }
  err.add(kUnitRoundoff * s, x.n_ + 3);
  err.add_underflow(x.n_ + 3);  // each quotient, err / |c|, u * s
  z.err_mask_ |= x.mask();
  finish(z, z.ids_, z.coefs_, x.n_, err);
  return z;
}

// x * y (Affine x Affine). With x = x0 + X + ex, y = y0 + Y + ey (X, Y the named parts,
// ex, ey the anonymous error terms):
//   x y = x0 y0 + x0 Y + y0 X + x0 ey + y0 ex + (X + ex)(Y + ey).
// The quadratic part Q = (X + ex)(Y + ey) contains sum_i x_i y_i e_i^2 over shared symbols, and
// e_i^2 lies in [0, 1], so Q lies in D/2 +- (Rx Ry - M/2) with D = sum_i x_i y_i,
// M = sum_i |x_i y_i|, Rx = sum |x_i| + ex, Ry likewise (the classic bound Rx Ry improved by the
// diagonal). D/2 moves into the centre; Rx Ry - M/2 (rounded up) becomes a new symbol with the
// groups of both operands; x0 ey + y0 ex and every rounding error go to err.
Affine AffineOps::multiply(const Affine& x, const Affine& y) {
  Affine z;
  if (x.is_entire() || y.is_entire()) { set_entire(z, x.flags_ | y.flags_); return z; }
  z.ctx_ = context_of(x, y);
  z.flags_ = x.flags_ | y.flags_;
  z.err_mask_ = x.err_mask_ | y.err_mask_;
  const double x0 = x.centre_, y0 = y.centre_;

  TermBuffer scratch;
  const int needed = x.n_ + y.n_ + 1;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  int i = 0, j = 0, k = 0, shared = 0;
  double rx = 0.0, ry = 0.0, s = 0.0, d = 0.0, m = 0.0;
  GroupMask mask = 0;
  while (i < x.n_ || j < y.n_) {
    const std::uint64_t a = i < x.n_ ? x.ids_[i] : ~std::uint64_t{0};
    const std::uint64_t b = j < y.n_ ? y.ids_[j] : ~std::uint64_t{0};
    double c;
    std::uint64_t id;
    if (a == b) {
      const double xi = x.coefs_[i++], yi = y.coefs_[j++];
      rx += std::fabs(xi);
      ry += std::fabs(yi);
      c = x0 * yi + y0 * xi;
      const double p = xi * yi;
      d += p;
      m += std::fabs(p);
      ++shared;
      id = a;
    } else if (a < b) {
      const double xi = x.coefs_[i++];
      rx += std::fabs(xi);
      c = y0 * xi;
      id = a;
    } else {
      const double yi = y.coefs_[j++];
      ry += std::fabs(yi);
      c = x0 * yi;
      id = b;
    }
    mask |= mask_of_bits(id);
    s += std::fabs(c);
    if (c != 0.0) {
      oi[k] = id;
      oc[k++] = c;
    }
  }
  const double p0 = x0 * y0;
  z.centre_ = p0 + 0.5 * d;
  set_bound(z, x.bound() * y.bound());

  UpperSum err;
  // anonymous cross terms
  if (y.err_ != 0.0) err.add(std::fabs(x0) * y.err_, 1);
  if (x.err_ != 0.0) err.add(std::fabs(y0) * x.err_, 1);
  // coefficient roundings: each of x0 y_i, y0 x_i (u |.| + eta) and their sum (u |c|)
  const int chain = x.n_ + y.n_ + 8;
  err.add(kUnitRoundoff * ((std::fabs(x0) * ry + std::fabs(y0) * rx) + s), chain);
  err.add_underflow(2 * (x.n_ + y.n_) + 2);  // every coefficient product, and the two above
  // centre: x0 y0 (u |p0| + eta), D (n u M + n eta), D/2 (eta), the final sum (u |centre|)
  err.add(kUnitRoundoff * (std::fabs(p0) + std::fabs(z.centre_) + (shared + 1) * m), chain);
  err.add_underflow(shared + 3);  // x0 y0, each x_i y_i, D/2, and the product u * (...)
  z.err_mask_ |= mask;

  // quadratic part: Rx Ry - M/2, rounded up
  UpperSum rxs, rys;
  rxs.add(rx, x.n_);
  rxs.add_exact(x.err_);
  rys.add(ry, y.n_);
  rys.add_exact(y.err_);
  const double t = next_up(rxs.value() * rys.value());
  const double half_m_low = next_down(0.5 * lower_bound_of_rounded(m, shared + 1, shared));
  double q = next_up(t - std::max(half_m_low, 0.0));
  if (q < 0.0) q = 0.0;
  if (q != 0.0) {
    const GroupMask qmask = mask | x.err_mask_ | y.err_mask_;
    if (z.ctx_ != nullptr) {
      oi[k] = z.ctx_->new_symbol(qmask).bits();
      oc[k++] = q;
    } else {
      err.add_exact(q);
      z.err_mask_ |= qmask;
    }
  }
  finish(z, oi, oc, k, err);
  return z;
}

// The join (see affine.hpp): z = (a + b)/2 coefficientwise; the new symbol's radius bounds
// |a - z| and |b - z| over all noise values, including both error terms. z itself needs no
// rounding analysis: whatever was rounded, the radius is computed from the rounded z.
Affine AffineOps::join(const Affine& a, const Affine& b, GroupMask extra_mask) {
  Affine z;
  if (a.is_entire() || b.is_entire()) { set_entire(z, a.flags_ | b.flags_); return z; }
  z.ctx_ = context_of(a, b);
  z.flags_ = a.flags_ | b.flags_;
  z.centre_ = 0.5 * a.centre_ + 0.5 * b.centre_;
  set_bound(z, hull(a.bound(), b.bound()));
  UpperSum ra, rb;
  ra.add_exact(a.err_);
  rb.add_exact(b.err_);
  ra.add(std::fabs(a.centre_ - z.centre_), 1);
  rb.add(std::fabs(b.centre_ - z.centre_), 1);
  TermBuffer scratch;
  const int needed = a.n_ + b.n_ + 1;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  int i = 0, j = 0, k = 0;
  double sa = 0.0, sb = 0.0;
  while (i < a.n_ || j < b.n_) {
    const std::uint64_t ia = i < a.n_ ? a.ids_[i] : ~std::uint64_t{0};
    const std::uint64_t ib = j < b.n_ ? b.ids_[j] : ~std::uint64_t{0};
    double ca = 0.0, cb = 0.0;
    std::uint64_t id;
    if (ia == ib) {
      ca = a.coefs_[i++];
      cb = b.coefs_[j++];
      id = ia;
    } else if (ia < ib) {
      ca = a.coefs_[i++];
      id = ia;
    } else {
      cb = b.coefs_[j++];
      id = ib;
    }
    const double c = 0.5 * ca + 0.5 * cb;
    sa += std::fabs(ca - c);
    sb += std::fabs(cb - c);
    if (c != 0.0) {
      oi[k] = id;
      oc[k++] = c;
    }
  }
  ra.add(sa, a.n_ + b.n_ + 1);
  rb.add(sb, a.n_ + b.n_ + 1);
  const double r = std::max(ra.value(), rb.value());
  UpperSum err;
  z.err_mask_ = a.err_mask_ | b.err_mask_;
  if (r != 0.0) {
    const GroupMask jmask = a.mask() | b.mask() | extra_mask;
    if (z.ctx_ != nullptr) {
      oi[k] = z.ctx_->new_symbol(jmask).bits();
      oc[k++] = r;
    } else {
      err.add_exact(r);
      z.err_mask_ |= jmask;
    }
  }
  finish(z, oi, oc, k, err);
  return z;
}

// alpha * x + beta + delta * e_new with beta = mid(band), delta = rad(band).
Affine AffineOps::apply_linear(const Affine& x, double alpha, const Interval& band, const Interval& f_range,
                               Flags flags, GroupMask extra_mask) {
  Affine z;
  const Flags f = x.flags_ | flags | band.flags();
  if (x.is_entire()) { set_entire(z, f); return z; }
  if (!std::isfinite(alpha) || !band.is_bounded()) { set_entire(z, f | Flag::Overflow); return z; }
  z.ctx_ = x.ctx_;
  z.flags_ = f;
  const double beta = band.mid();
  const double delta = band.rad();
  set_bound(z, f_range);
  UpperSum err;
  GroupMask mask = x.err_mask_ | extra_mask;
  TermBuffer scratch;
  const int needed = x.n_ + 1;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  int k = 0;
  if (alpha == 0.0) {
    z.centre_ = beta;
    for (int i = 0; i < x.n_; ++i) mask |= mask_of_bits(x.ids_[i]);
  } else {
    double s = 0.0;
    for (int i = 0; i < x.n_; ++i) {
      const double v = alpha * x.coefs_[i];
      mask |= mask_of_bits(x.ids_[i]);
      s += std::fabs(v);
      oi[k] = x.ids_[i];
      oc[k++] = v;
    }
    const double p = alpha * x.centre_;
    z.centre_ = p + beta;
    if (x.err_ != 0.0) err.add(std::fabs(alpha) * x.err_, 1);
    err.add(kUnitRoundoff * (s + std::fabs(p) + std::fabs(z.centre_)), x.n_ + 4);
    err.add_underflow(x.n_ + 3);  // each product alpha * x_i, alpha * x0, alpha * err, u * (...)
    z.err_mask_ |= mask;
  }
  if (delta != 0.0) {
    if (z.ctx_ != nullptr) {
      oi[k] = z.ctx_->new_symbol(mask).bits();
      oc[k++] = delta;
    } else {
      err.add_exact(delta);
      z.err_mask_ |= mask;
    }
  }
  finish(z, oi, oc, k, err);
  return z;
}

// The Taylor form (see affine_ops.hpp). With alpha = d1 and X the true argument:
//   f(X) = alpha X + (fm - alpha m) + E,
//   E = (f(m) - fm) + (f'(m) - alpha)(X - m) + R,  R in [qlo, qhi] H,  H = hmax^2 / 2,
// so E lies within shift +- (fm_err + d1_err hmax + (qhi - qlo) H / 2 + |shift - (qlo + qhi) H / 2|)
// for the computed shift ~ (qlo + qhi) H / 2.
Affine AffineOps::apply_taylor(const Affine& x, const Taylor& t, Flags flags) {
  Affine z;
  const Flags f = x.flags_ | flags;
  if (x.is_entire()) { set_entire(z, f); return z; }
  const double alpha = t.d1;
  const double qlo = std::min(0.0, t.c_lo), qhi = std::max(0.0, t.c_hi);
  // H >= hmax^2 / 2: one rounding, then a margin of 2^-48 relative and 2^-900 absolute, then an
  // exact halving (the sum is a normal number).
  const double h2 = t.hmax * t.hmax;
  const double big_h = 0.5 * (h2 + (h2 * 0x1p-48 + 0x1p-900));
  const double shift = (0.5 * (qlo + qhi)) * big_h;
  UpperSum delta;  // the new symbol's radius
  delta.add_exact(t.fm_err);
  delta.add(t.d1_err * t.hmax, 1);
  // (Callers keep c_lo, c_hi zero or normal, so no intermediate underflows before the
  // multiplication by H, which may be large.)
  delta.add((0.5 * (qhi - qlo)) * big_h, 3);
  delta.add(kUnitRoundoff * (2.0 * (std::fabs(qlo) + std::fabs(qhi)) * big_h), 4);  // rounding of shift
  delta.add_underflow(6);
  z.ctx_ = x.ctx_;
  z.flags_ = f;
  z.blo_ = t.f_range.lo();
  z.bhi_ = t.f_range.hi();
  const int n = x.n_;
  const bool full = n + 1 > kMaxSymbols;
  TermBuffer scratch;
  std::uint64_t* oi = full ? scratch.ids : z.ids_;
  double* oc = full ? scratch.coefs : z.coefs_;
  double s = 0.0;
  GroupMask mask = x.err_mask_;
  for (int i = 0; i < n; ++i) {
    const double v = alpha * x.coefs_[i];
    s += std::fabs(v);
    mask |= mask_of_bits(x.ids_[i]);
    oi[i] = x.ids_[i];
    oc[i] = v;
  }
  // centre = alpha x0 + ((fm - alpha m) + shift)
  const double p = alpha * x.centre_;
  const double q = alpha * t.m;
  const double g = t.fm - q;
  const double beta = g + shift;
  z.centre_ = p + beta;
  UpperSum err;
  if (x.err_ != 0.0) err.add(std::fabs(alpha) * x.err_, 1);
  err.add(kUnitRoundoff * (s + std::fabs(p) + std::fabs(q) + std::fabs(g) + std::fabs(beta) + std::fabs(z.centre_)),
          n + 8);
  err.add_underflow(n + 6);
  z.err_mask_ = mask;
  const double d = delta.value();
  int k = n;
  if (d != 0.0) {
    if (z.ctx_ != nullptr) {
      oi[k] = z.ctx_->new_symbol(mask).bits();
      oc[k++] = d;
    } else {
      err.add_exact(d);
    }
  }
  if (!(std::fabs(alpha) <= kMaxDouble) || !(d <= kMaxDouble)) { set_entire(z, f | Flag::Overflow); return z; }
  finish(z, oi, oc, k, err);
  return z;
}

}  // namespace detail

// ---- public linear operations ------------------------------------------------------------------
Affine operator+(const Affine& x) { return x; }
Affine operator-(const Affine& x) { return AffineOps::scale(x, -1.0, {}); }
Affine operator+(const Affine& x, const Affine& y) { return AffineOps::add(x, y, false); }
Affine operator-(const Affine& x, const Affine& y) { return AffineOps::add(x, y, true); }
Affine operator+(const Affine& x, double c) { return AffineOps::add_constant(x, false, c); }
Affine operator+(double c, const Affine& x) { return AffineOps::add_constant(x, false, c); }
Affine operator-(const Affine& x, double c) { return AffineOps::add_constant(x, false, -c); }
Affine operator-(double c, const Affine& x) { return AffineOps::add_constant(x, true, c); }
Affine operator*(const Affine& x, double c) { return AffineOps::scale(x, c, {}); }
Affine operator*(double c, const Affine& x) { return AffineOps::scale(x, c, {}); }
Affine operator*(const Affine& x, const Affine& y) {
  if (x.is_exact_constant() && !y.is_entire()) return AffineOps::scale(y, x.centre(), x.flags());
  if (y.is_exact_constant() && !x.is_entire()) return AffineOps::scale(x, y.centre(), y.flags());
  return AffineOps::multiply(x, y);
}
Affine join(const Affine& a, const Affine& b, GroupMask extra_mask) { return AffineOps::join(a, b, extra_mask); }

}  // namespace aa
