// Affine forms: construction, the context, linear operations, multiplication, join and the
// condensation of symbols beyond the budget K.
#include <algorithm>
#include <bit>
#include <cstring>

#include "aa/affine.hpp"
#include "aa/affine_ops.hpp"

namespace aa {

using detail::AffineOps;
using detail::TermBuffer;

namespace {
// c != 0 (either sign of zero) as an integer, without the NaN-aware compare.
inline int nonzero(double c) noexcept { return (std::bit_cast<std::uint64_t>(c) << 1) != 0; }
}  // namespace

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
  if (!std::isfinite(centre) || !std::isfinite(radius) || radius < 0.0) return Affine::entire(Flag::NonFiniteInput);
  ++inputs_;
  Affine x;
  x.ctx_ = this;
  x.centre_ = centre;
  x.rad_ = radius;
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
Affine::Affine(double v) noexcept : centre_(v) {
  if (!std::isfinite(v)) set_entire(Flag::NonFiniteInput);
}

Affine Affine::entire(Flags flags) noexcept { return AffineOps::make_entire(flags); }

Affine Affine::from_interval(const Interval& iv) noexcept {
  if (!iv.is_bounded()) return entire(iv.flags() | Flag::Overflow);
  Affine x;
  x.centre_ = iv.mid();
  x.err_ = iv.rad();
  x.rad_ = x.err_;
  x.flags_ = iv.flags();
  x.blo_ = iv.lo();
  x.bhi_ = iv.hi();
  x.has_bound_ = true;
  return x;
}

double Affine::coefficient(SymbolId s) const noexcept {
  const std::uint64_t key = s.bits();
  const std::uint64_t* end = ids_ + n_;
  const std::uint64_t* it = std::lower_bound(ids_, end, key);
  return (it != end && *it == key) ? coefs_[it - ids_] : 0.0;
}

GroupMask Affine::mask() const noexcept {
  std::uint64_t bits = err_mask_;
  for (int i = 0; i < n_; ++i) bits |= ids_[i];
  return mask_of_bits(bits);
}

// The rare end of scaled(): the form held more terms than its context's budget (the budget was
// lowered after it was made).
void Affine::finish_scaled() noexcept {
  UpperSum err;
  err.add_exact(err_);
  AffineOps::finish_slow(*this, ids_, coefs_, n_, err);
}

// ---- shared machinery --------------------------------------------------------------------------
namespace detail {

AffineContext* AffineOps::context_of(const Affine& x, const Affine& y) {
  if (x.ctx_ == nullptr) return y.ctx_;
  if (y.ctx_ != nullptr && y.ctx_ != x.ctx_)
    throw std::invalid_argument("aa::Affine: forms of two different AffineContexts combined");
  return x.ctx_;
}

// Condensation: when an operation leaves more than K terms, the smallest non-input terms are
// dropped into err until kCondenseTarget(K) remain (about 3/4 K: hysteresis, so that a run of
// non-affine operations on a full form condenses once every K/4 operations instead of at each).
// Selection works on keys: the bit pattern of |coefficient| (which orders like the magnitude) with
// the term's index in its low kKeyIndexBits bits (so keys are distinct; the lost mantissa bits only
// matter for near-ties). One victim is a minimum scan; more use nth_element on the keys (linear
// time). Which symbols go only affects tightness, never rigour: each dropped |coefficient| is
// added to err.
int condense_target(int budget) noexcept { return budget - std::max(1, budget / 4); }

namespace {
// The r-th smallest of the m non-input keys (inputs carry ~0, never selected), with `keep` = m - r
// of them to stay: for few victims or few survivors a sorted insertion buffer of min(r, keep) keys
// (nearly every key is rejected by one comparison with the buffer's end), else nth_element.
std::uint64_t drop_threshold(const std::uint64_t* key, int n, int r, int keep) noexcept {
  constexpr std::uint64_t kNever = ~std::uint64_t{0};
  std::uint64_t buf[kScratchTerms + 1];
  if (std::min(r, keep) > 6) {  // many on both sides: introselect (linear on average)
    std::copy(key, key + n, buf);
    std::nth_element(buf, buf + (r - 1), buf + n);
    return buf[r - 1];
  }
  if (r <= keep) {  // the r smallest: ascending buffer; the threshold is its largest
    int len = 0;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t v = key[i];
      if (v == kNever || (len == r && v >= buf[r - 1])) continue;
      int p = len < r ? len++ : r - 1;
      while (p > 0 && buf[p - 1] > v) {
        buf[p] = buf[p - 1];
        --p;
      }
      buf[p] = v;
    }
    return buf[r - 1];
  }
  // The keep largest non-inputs stay: descending buffer; every key below its smallest goes.
  if (keep == 0) return kNever - 1;
  int len = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t v = key[i];
    if (v == kNever || (len == keep && v <= buf[keep - 1])) continue;
    int p = len < keep ? len++ : keep - 1;
    while (p > 0 && buf[p - 1] < v) {
      buf[p] = buf[p - 1];
      --p;
    }
    buf[p] = v;
  }
  return buf[keep - 1] - 1;  // keys are distinct: the largest key that goes is below the kept ones
}
}  // namespace

void AffineOps::finish_slow(Affine& z, const std::uint64_t* ids, const double* coefs, int n, UpperSum& err_sum) {
  check_needed(n);
  const int budget = z.ctx_ != nullptr ? z.ctx_->max_symbols() : kMaxSymbols;
  if (n > budget) {
    constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kKeyIndexBits) - 1, kNever = ~std::uint64_t{0};
    alignas(64) std::uint64_t key[kScratchTerms];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t mag = std::bit_cast<std::uint64_t>(std::fabs(coefs[i]));
      const bool in = is_input_bits(ids[i]);
      key[i] = in ? kNever : ((mag & ~kIndexMask) | static_cast<std::uint64_t>(i));
      m += !in;
    }
    // Inputs never go (a context holds at most K of them, so the budget can always be met).
    const int r = std::min(n - condense_target(budget), m);
    const std::uint64_t threshold = r > 0 ? drop_threshold(key, n, r, m - r) : 0;  // keys <= threshold go
    int k = 0;
    double dropped = 0.0;
    std::uint64_t dropped_bits = 0;
    for (int i = 0; i < n; ++i) {
      if (r > 0 && key[i] <= threshold) {
        dropped += std::fabs(coefs[i]);
        dropped_bits |= ids[i];
      } else {
        z.ids_[k] = ids[i];  // k <= i: in-place compaction is safe
        z.coefs_[k] = coefs[i];
        ++k;
      }
    }
    if (k < n) {
      err_sum.add(dropped, n - k);  // a sum of n - k exact magnitudes, rounded n - k - 1 times
      z.err_mask_ |= mask_of_bits(dropped_bits);
    }
    n = k;
  } else if (ids != z.ids_) {
    std::memcpy(z.ids_, ids, sizeof(std::uint64_t) * n);
    std::memcpy(z.coefs_, coefs, sizeof(double) * n);
  }
  z.n_ = static_cast<std::uint16_t>(n);
  z.err_ = err_sum.value();
  z.rad_ = radius_of(z.coefs_, n, z.err_);
  finish_checks(z);
}

// x +- y: coefficients add exactly where only one form holds a symbol; each shared sum rounds
// with error <= u |sum|, the centre's rounding error is exact (TwoSum). The merge is written with
// selects rather than a three-way branch: the order of two forms' symbols is data, not a pattern
// the branch predictor can learn. An explicit bound is carried only if an operand has one.
Affine AffineOps::add(const Affine& x, const Affine& y, bool subtract) {
  Affine z;
  if (x.is_entire() || y.is_entire()) {
    z.set_entire(x.flags_ | y.flags_);
    return z;
  }
  z.ctx_ = context_of(x, y);
  z.flags_ = x.flags_ | y.flags_;
  z.err_mask_ = x.err_mask_ | y.err_mask_;
  const double sy = subtract ? -1.0 : 1.0;
  const double y0 = sy * y.centre_;
  z.centre_ = x.centre_ + y0;
  // The interval sum of the operands' bounds keeps exact ends exact (the affine radius carries
  // rounding margins): a range that ends on a lattice plane must stay there (noise cells).
  set_bound(z, subtract ? x.bound() - y.bound() : x.bound() + y.bound());

  TermBuffer scratch;
  const int nx = x.n_, ny = y.n_;
  const int needed = nx + ny;
  std::uint64_t* __restrict ti = ids_target(z, scratch, needed);
  double* __restrict tc = coefs_target(z, scratch, needed);
  const std::uint64_t* __restrict xi = x.ids_;
  const std::uint64_t* __restrict yi = y.ids_;
  const double* __restrict xc = x.coefs_;
  const double* __restrict yc = y.coefs_;
  int i = 0, j = 0, k = 0;
  double s = 0.0;  // sum of the magnitudes of the rounded (shared) sums
  std::uint64_t rounded_bits = 0;
  // Shared symbols first (the common case: inputs and older derived symbols), then the merge.
  const int nmin = std::min(nx, ny);
  for (; i < nmin && xi[i] == yi[i]; ++i) {
    const double c = xc[i] + sy * yc[i];
    s += std::fabs(c);
    rounded_bits |= xi[i];
    ti[k] = xi[i];
    tc[k] = c;
    k += nonzero(c);
  }
  j = i;
  while (i < nx && j < ny) {
    const std::uint64_t a = xi[i], b = yi[j];
    if (a < b) {
      ti[k] = a;
      tc[k++] = xc[i++];
    } else if (b < a) {
      ti[k] = b;
      tc[k++] = sy * yc[j++];
    } else {
      const double c = xc[i++] + sy * yc[j++];
      s += std::fabs(c);
      rounded_bits |= a;
      ti[k] = a;
      tc[k] = c;
      k += nonzero(c);
    }
  }
  for (; i < nx; ++i, ++k) {
    ti[k] = xi[i];
    tc[k] = xc[i];
  }
  for (; j < ny; ++j, ++k) {
    ti[k] = yi[j];
    tc[k] = sy * yc[j];
  }
  // err: both error terms, the centre's exact TwoSum error, u |c| per shared sum (s: a rounded sum
  // of rounded sums, so the bound holds for any number of shared terms within the chain of
  // UpperSum; u * s may underflow).
  UpperSum err;
  err.add_exact(x.err_);
  err.add_exact(y.err_);
  err.add_exact(std::fabs(two_sum_error(x.centre_, y0, z.centre_)));
  if (s != 0.0) {
    err.add(kUnitRoundoff * s, needed + 1);
    err.add_underflow(1);
    z.err_mask_ |= mask_of_bits(rounded_bits);
  }
  finish(z, ti, tc, k, err);
  return z;
}

Affine AffineOps::divide(const Affine& x, double c) {
  Affine z;
  if (c == 0.0) {
    set_entire(z, x.flags_ | Flag::DivisionByZero);
    return z;
  }
  if (!std::isfinite(c)) {
    set_entire(z, x.flags_ | Flag::NonFiniteInput);
    return z;
  }
  if (x.is_entire()) {
    set_entire(z, x.flags_);
    return z;
  }
  z.ctx_ = x.ctx_;
  z.flags_ = x.flags_;
  z.err_mask_ = x.err_mask_;
  z.centre_ = x.centre_ / c;
  if (x.has_bound_) set_bound(z, x.bound() / Interval(c));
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
//
// The merge needs no sums of magnitudes: Rx and Ry are bounded by the operands' radii, and so are
// the coefficient roundings (|x0 y_i + y0 x_i| <= |x0| |y_i| + |y0| |x_i|). Two forms over the same
// symbols (x * x, or forms that differ only in their coefficients) take a plain loop.
Affine AffineOps::multiply(const Affine& x, const Affine& y) {
  Affine z;
  if (x.is_entire() || y.is_entire()) {
    z.set_entire(x.flags_ | y.flags_);
    return z;
  }
  z.ctx_ = context_of(x, y);
  z.flags_ = x.flags_ | y.flags_;
  z.err_mask_ = x.err_mask_ | y.err_mask_;
  const double x0 = x.centre_, y0 = y.centre_;

  TermBuffer scratch;
  const int nx = x.n_, ny = y.n_;
  const int needed = nx + ny + 1;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  const std::uint64_t* __restrict xi = x.ids_;
  const std::uint64_t* __restrict yi = y.ids_;
  const double* __restrict xc = x.coefs_;
  const double* __restrict yc = y.coefs_;
  std::uint64_t* __restrict ti = oi;
  double* __restrict tc = oc;
  int i = 0, j = 0, k = 0;
  double d = 0.0, m = 0.0;
  std::uint64_t id_bits = 0;
  // The symbols both hold come first in the common case (inputs and older derived symbols): a
  // plain loop while the ids agree, then the merge of the rest.
  const int nmin = std::min(nx, ny);
  while (i < nmin && xi[i] == yi[i]) {
    const double c = x0 * yc[i] + y0 * xc[i];
    const double p = xc[i] * yc[i];
    d += p;
    m += std::fabs(p);
    id_bits |= xi[i];
    ti[k] = xi[i];
    tc[k] = c;
    k += nonzero(c);
    ++i;
  }
  j = i;
  int shared = i;
  while (i < nx && j < ny) {
    const std::uint64_t a = xi[i], b = yi[j];
    double c;
    std::uint64_t id;
    if (a < b) {
      c = y0 * xc[i++];
      id = a;
    } else if (b < a) {
      c = x0 * yc[j++];
      id = b;
    } else {
      c = x0 * yc[j] + y0 * xc[i];
      const double p = xc[i++] * yc[j++];
      d += p;
      m += std::fabs(p);
      ++shared;
      id = a;
    }
    id_bits |= id;
    ti[k] = id;
    tc[k] = c;
    k += nonzero(c);
  }
  for (; i < nx; ++i) {
    const double c = y0 * xc[i];
    id_bits |= xi[i];
    ti[k] = xi[i];
    tc[k] = c;
    k += nonzero(c);
  }
  for (; j < ny; ++j) {
    const double c = x0 * yc[j];
    id_bits |= yi[j];
    ti[k] = yi[j];
    tc[k] = c;
    k += nonzero(c);
  }
  const GroupMask mask = mask_of_bits(id_bits);
  const double p0 = x0 * y0;
  z.centre_ = p0 + 0.5 * d;

  // err: the anonymous cross terms |x0| ey + |y0| ex; the coefficient roundings, each of x0 y_i,
  // y0 x_i (u |.| + eta) and their sum (u |c|), with sum |c_i| <= (1 + u) (|x0| Ry + |y0| Rx) + etas;
  // the centre: x0 y0 (u |p0| + eta), D ((shared + 1) u M + etas), D/2 (eta), the final sum
  // (u |centre|). At most 32 + 12 roundings on any contribution (m: at most 32 terms).
  const double ax0 = std::fabs(x0), ay0 = std::fabs(y0);
  const double linear = ax0 * y.rad_ + ay0 * x.rad_;
  UpperSum err;
  err.add_exact(up_err((ax0 * y.err_ + ay0 * x.err_) +
                           kUnitRoundoff * (2.0 * linear + std::fabs(p0) + std::fabs(z.centre_) + (shared + 1) * m),
                       2 * (nx + ny) + shared + 10));
  z.err_mask_ |= mask;

  // quadratic part: Rx Ry - M/2, rounded up (the radii bound sum |x_i| + ex and sum |y_i| + ey)
  const double t = above_rounded(x.rad_ * y.rad_);
  // The interval product of the operands' ranges can be narrower than the affine product mostly
  // where the quadratic part is a sizeable share of the width (or an operand carries a bound):
  // skipping it elsewhere saves about 6 % of the shader-like expression's instructions for 1 % of
  // its width on 1/32 boxes (0.02 % on 1/512).
  if (x.has_bound_ || y.has_bound_ || !(8.0 * t <= linear)) set_bound(z, x.bound() * y.bound());
  const double half_m_low = std::max(below_rounded(0.5 * lower_bound_of_rounded(m, shared + 1, shared)), 0.0);
  const double q = t > half_m_low ? above_rounded(t - half_m_low) : 0.0;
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

// sum_of_products (affine.hpp). Per pair k, with x_k = x0 + X + ex, y_k = y0 + Y + ey, as in
// multiply: x_k y_k = x0 y0 + x0 Y + y0 X + x0 ey + y0 ex + Q_k, Q_k = (X + ex)(Y + ey) in
// D_k / 2 +- (Rx Ry - M_k / 2); for a square, Q_k = (X + ex)^2 in [0, R^2], taken as
// s_k +- max(s_k, R^2 - s_k) with s_k ~ R^2 / 2. The linear terms of all pairs are merged in one
// pass; the radii of the Q_k add up on one new symbol; D_k / 2 and s_k go to the centre.
// Rounding: each output coefficient is a sum of at most 2n products, error <= gamma_2n of the
// sum of their magnitudes, i.e. in all (2n + 1) u sum_k (|y0| Rx + |x0| Ry) plus underflow;
// the centre's products, halvings and sums likewise with (2n + 2) u.
Affine AffineOps::sum_of_products(std::span<const Affine* const> x, std::span<const Affine* const> y,
                                  std::span<const double> w) {
  Affine z;
  const int n = static_cast<int>(x.size());
  if (n > kMaxBlockInputs || static_cast<int>(y.size()) != n || static_cast<int>(w.size()) != n)
    throw std::invalid_argument("aa::sum_of_products: x, y and w must have the same size (at most 4)");
  Flags f;
  bool entire = false;
  AffineContext* ctx = nullptr;
  for (int k = 0; k < n; ++k) {
    if (w[k] != 1.0 && w[k] != -1.0) throw std::invalid_argument("aa::sum_of_products: weights must be +1 or -1");
    f |= x[k]->flags_ | y[k]->flags_;
    entire = entire || x[k]->is_entire() || y[k]->is_entire();
    for (const Affine* a : {x[k], y[k]}) {
      if (a->ctx_ != nullptr) {
        if (ctx != nullptr && ctx != a->ctx_)
          throw std::invalid_argument("aa::Affine: forms of two different AffineContexts combined");
        ctx = a->ctx_;
      }
    }
  }
  if (entire) {
    set_entire(z, f);
    return z;
  }
  z.ctx_ = ctx;
  z.flags_ = f;
  UpperSum err;
  Interval bound(0.0);
  double centre = 0.0, cabs = 0.0, coef_abs = 0.0, qsum = 0.0;
  int q_roundings = 0, needed = 1, lists = 0, underflows = 0;
  GroupMask mask = 0;
  // The lists of the merge: each form's terms with its multiplier (w y0 for x's terms, w x0 for
  // y's; a square's one list with 2 w x0, exact).
  const Affine* list[2 * kMaxBlockInputs];
  double mult[2 * kMaxBlockInputs];
  for (int k = 0; k < n; ++k) {
    const Affine& a = *x[k];
    const Affine& b = *y[k];
    const bool square = x[k] == y[k];
    const double x0 = a.centre_, y0 = b.centre_;
    double rx = 0.0, ry = 0.0;
    for (int i = 0; i < a.n_; ++i) rx += std::fabs(a.coefs_[i]);
    for (int i = 0; i < b.n_; ++i) ry += std::fabs(b.coefs_[i]);
    const double p0 = x0 * y0;
    double shift, q;
    if (square) {
      // R^2 with R = rx + err rounded up, then the interval [0, R^2] as shift +- q
      UpperSum rs;
      rs.add(rx, a.n_);
      rs.add_exact(a.err_);
      const double r2 = next_up(rs.value() * rs.value());
      shift = 0.5 * r2;
      q = next_up(std::max(shift, r2 - shift));
      if (a.err_ != 0.0) err.add(2.0 * std::fabs(x0) * a.err_, 1);
      coef_abs += 2.0 * std::fabs(x0) * rx;
      bound = w[k] > 0 ? bound + sqr(a.bound()) : bound - sqr(a.bound());
      list[lists] = &a;
      mult[lists++] = 2.0 * w[k] * x0;
      needed += a.n_;
      underflows += a.n_ + 2;
    } else {
      // D = sum over shared symbols of x_i y_i, M = sum |x_i y_i|
      double d = 0.0, m = 0.0;
      int shared = 0;
      for (int i = 0, j = 0; i < a.n_ && j < b.n_;) {
        if (a.ids_[i] == b.ids_[j]) {
          const double p = a.coefs_[i++] * b.coefs_[j++];
          d += p;
          m += std::fabs(p);
          ++shared;
        } else if (a.ids_[i] < b.ids_[j]) {
          ++i;
        } else {
          ++j;
        }
      }
      shift = 0.5 * d;
      UpperSum rxs, rys;
      rxs.add(rx, a.n_);
      rxs.add_exact(a.err_);
      rys.add(ry, b.n_);
      rys.add_exact(b.err_);
      const double t = next_up(rxs.value() * rys.value());
      const double half_m_low = next_down(0.5 * lower_bound_of_rounded(m, shared + 1, shared));
      q = std::max(next_up(t - std::max(half_m_low, 0.0)), 0.0);
      if (b.err_ != 0.0) err.add(std::fabs(x0) * b.err_, 1);
      if (a.err_ != 0.0) err.add(std::fabs(y0) * a.err_, 1);
      coef_abs += std::fabs(x0) * ry + std::fabs(y0) * rx;
      // D's own rounding (shared + 1 roundings of sums and products)
      cabs += (shared + 1) * m;
      const Interval pb = a.bound() * b.bound();
      bound = w[k] > 0 ? bound + pb : bound - pb;
      list[lists] = &a;
      mult[lists++] = w[k] * y0;
      list[lists] = &b;
      mult[lists++] = w[k] * x0;
      needed += a.n_ + b.n_;
      underflows += 2 * (a.n_ + b.n_) + shared + 3;
    }
    const double term = p0 + shift;
    centre += w[k] * term;
    cabs += std::fabs(p0) + std::fabs(shift) + std::fabs(term) + std::fabs(centre);
    qsum += q;
    q_roundings += 1;
    z.err_mask_ |= a.err_mask_ | b.err_mask_;
    mask |= a.mask() | b.mask();
  }
  z.centre_ = centre;
  set_bound(z, bound);
  err.add(kUnitRoundoff * (2 * n + 1) * coef_abs, needed * 2 * n + 8);
  err.add(kUnitRoundoff * (2 * n + 2) * cabs, needed * 2 * n + 8);
  err.add_underflow(underflows + 2);

  TermBuffer scratch;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  // k-way merge; next[l] is list l's next id (~0 once exhausted, which no symbol id reaches:
  // serial numbers stay far below 2^47)
  constexpr std::uint64_t kDone = ~std::uint64_t{0};
  int head[2 * kMaxBlockInputs] = {};
  std::uint64_t next[2 * kMaxBlockInputs];
  for (int l = 0; l < lists; ++l) next[l] = list[l]->n_ > 0 ? list[l]->ids_[0] : kDone;
  int out = 0;
  std::uint64_t id_bits = 0;
  for (;;) {
    std::uint64_t id = kDone;
    for (int l = 0; l < lists; ++l) id = std::min(id, next[l]);
    if (id == kDone) break;
    double c = 0.0;
    for (int l = 0; l < lists; ++l) {
      if (next[l] != id) continue;
      const Affine& f = *list[l];
      c += mult[l] * f.coefs_[head[l]];
      next[l] = ++head[l] < f.n_ ? f.ids_[head[l]] : kDone;
    }
    id_bits |= id;
    oi[out] = id;
    oc[out] = c;
    out += c != 0.0;
  }
  const GroupMask rounded_mask = mask_of_bits(id_bits);
  z.err_mask_ |= rounded_mask;
  // the quadratic parts: sum of the q_k (each rounded up), rounded up as a sum
  UpperSum qs;
  qs.add(qsum, q_roundings);
  const double qtotal = qs.value();
  if (qtotal != 0.0) {
    if (z.ctx_ != nullptr) {
      oi[out] = z.ctx_->new_symbol(mask).bits();
      oc[out++] = qtotal;
    } else {
      err.add_exact(qtotal);
      z.err_mask_ |= mask;
    }
  }
  finish(z, oi, oc, out, err);
  return z;
}

// The join (see affine.hpp): z = (a + b)/2 coefficientwise; the new symbol's radius bounds
// |a - z| and |b - z| over all noise values, including both error terms. z itself needs no
// rounding analysis: whatever was rounded, the radius is computed from the rounded z.
Affine AffineOps::join(const Affine& a, const Affine& b, GroupMask extra_mask) {
  Affine z;
  if (a.is_entire() || b.is_entire()) {
    set_entire(z, a.flags_ | b.flags_);
    return z;
  }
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

// alpha * x + beta + delta * e_new with beta = mid(band), delta = rad(band). The coefficient
// roundings and the new radius are bounded through radius(x) (scale_terms), without a pass of sums.
Affine AffineOps::apply_linear(const Affine& x, double alpha, const Interval& band, const Interval& f_range,
                               Flags flags, GroupMask extra_mask) {
  Affine z;
  const Flags f = x.flags_ | flags | band.flags();
  if (x.is_entire()) {
    z.set_entire(f);
    return z;
  }
  if (!std::isfinite(alpha) || !band.is_bounded()) {
    z.set_entire(f | Flag::Overflow);
    return z;
  }
  z.ctx_ = x.ctx_;
  z.flags_ = f;
  const double beta = band.mid();
  const double delta = band.rad();
  set_bound(z, f_range);
  UpperSum err;
  TermBuffer scratch;
  const int n = x.n_;
  std::uint64_t* oi = ids_target(z, scratch, n + 1);
  double* oc = coefs_target(z, scratch, n + 1);
  int k = 0;
  double terms_rad = 0.0;
  std::uint64_t bits = 0;
  if (alpha == 0.0) {
    z.centre_ = beta;
    for (int i = 0; i < n; ++i) bits |= x.ids_[i];
  } else {
    bits = scale_terms(x, alpha, oi, oc);
    k = n;
    terms_rad = scaled_terms_radius(x, alpha);
    const double p = alpha * x.centre_;
    z.centre_ = p + beta;
    if (x.err_ != 0.0) err.add(std::fabs(alpha) * x.err_, 1);
    // u sum |fl(alpha x_i)| + u |p| + u |centre| (and the etas below)
    err.add(kUnitRoundoff * (terms_rad + std::fabs(p) + std::fabs(z.centre_)), 4);
    err.add_underflow(n + 3);  // each product alpha * x_i, alpha * x0, alpha * err, u * (...)
  }
  const GroupMask mask = x.err_mask_ | extra_mask | mask_of_bits(bits);
  if (alpha != 0.0) z.err_mask_ |= mask;
  if (delta != 0.0) {
    if (z.ctx_ != nullptr) {
      oi[k] = z.ctx_->new_symbol(mask).bits();
      oc[k++] = delta;
      terms_rad = add_up(terms_rad, delta);
    } else {
      err.add_exact(delta);
      z.err_mask_ |= mask;
    }
  }
  finish_with_radius(z, oi, oc, k, err, terms_rad);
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
  if (x.is_entire()) {
    set_entire(z, f);
    return z;
  }
  const double alpha = t.d1;
  const double qlo = std::min(0.0, t.c_lo), qhi = std::max(0.0, t.c_hi);
  // H >= hmax^2 / 2: one rounding, then a margin of 2^-48 relative and 2^-900 absolute, then an
  // exact halving (the sum is a normal number).
  const double h2 = t.hmax * t.hmax;
  const double big_h = 0.5 * (h2 + (h2 * 0x1p-48 + 0x1p-900));
  const double shift = (0.5 * (qlo + qhi)) * big_h;
  // The new symbol's radius: fm_err + d1_err hmax + (qhi - qlo) H / 2 + the rounding of shift.
  // (Callers keep c_lo, c_hi zero or normal, so no intermediate underflows before the
  // multiplication by H, which may be large.)
  const double d = up_err(t.fm_err + t.d1_err * t.hmax + (0.5 * (qhi - qlo)) * big_h +
                              kUnitRoundoff * (2.0 * (std::fabs(qlo) + std::fabs(qhi)) * big_h),
                          6);
  z.ctx_ = x.ctx_;
  z.flags_ = f;
  set_bound(z, t.f_range);
  const int n = x.n_;
  TermBuffer scratch;
  std::uint64_t* oi = ids_target(z, scratch, n + 1);
  double* oc = coefs_target(z, scratch, n + 1);
  const GroupMask mask = x.err_mask_ | mask_of_bits(scale_terms(x, alpha, oi, oc));
  double terms_rad = scaled_terms_radius(x, alpha);
  // centre = alpha x0 + ((fm - alpha m) + shift)
  const double p = alpha * x.centre_;
  const double q = alpha * t.m;
  const double g = t.fm - q;
  const double beta = g + shift;
  z.centre_ = p + beta;
  UpperSum err;
  err.add_exact(
      up_err(std::fabs(alpha) * x.err_ + kUnitRoundoff * (terms_rad + std::fabs(p) + std::fabs(q) + std::fabs(g) +
                                                          std::fabs(beta) + std::fabs(z.centre_)),
             n + 6));
  z.err_mask_ = mask;
  int k = n;
  if (d != 0.0) {
    if (z.ctx_ != nullptr) {
      oi[k] = z.ctx_->new_symbol(mask).bits();
      oc[k++] = d;
      terms_rad = add_up(terms_rad, d);
    } else {
      err.add_exact(d);
    }
  }
  if (!(std::fabs(alpha) <= kMaxDouble) || !(d <= kMaxDouble)) {
    z.set_entire(f | Flag::Overflow);
    return z;
  }
  finish_with_radius(z, oi, oc, k, err, terms_rad);
  return z;
}

// linear_form (affine.hpp). The terms: a k-way merge of the x[k] (k <= 4), each output
// coefficient sum_k g_k x_k,i rounded with error <= gamma_k sum_k |g_k x_k,i| + k eta (the products
// and the sums, Higham's bound; gamma_k <= (k + 2) u with room for the rounding of the magnitudes
// themselves). The centre c0 + sum_k g_k t_k with t_k = x_k,0 - m_k: t_k's rounding error is exact
// (TwoSum) and enters as |g_k| |e_k|; the products and the sums round with error <= (k + 2) u
// (|c0| + sum_k |g_k t_k|) + k eta likewise. The error terms: |g_k| err_k.
Affine AffineOps::linear_form(double c0, std::span<const double> g, std::span<const Affine* const> x,
                              std::span<const double> m, double delta, const Interval& bound, Flags flags) {
  Affine z;
  const int nk = static_cast<int>(x.size());
  if (nk > kMaxBlockInputs || static_cast<int>(g.size()) != nk || static_cast<int>(m.size()) != nk)
    throw std::invalid_argument("aa::linear_form: g, x and m must have the same size (at most 4)");
  Flags f = flags | bound.flags();
  GroupMask all_mask = 0;
  AffineContext* ctx = nullptr;
  bool finite = std::isfinite(c0) && std::isfinite(delta) && delta >= 0.0;
  for (int k = 0; k < nk; ++k) {
    const Affine& xk = *x[k];
    f |= xk.flags_;
    finite = finite && !xk.is_entire() && std::isfinite(g[k]) && std::isfinite(m[k]);
    if (xk.ctx_ != nullptr) {
      if (ctx != nullptr && ctx != xk.ctx_)
        throw std::invalid_argument("aa::Affine: forms of two different AffineContexts combined");
      ctx = xk.ctx_;
    }
  }
  if (!finite) {
    set_entire(z, f | Flag::Overflow);
    return z;
  }
  z.ctx_ = ctx;
  z.flags_ = f;
  set_bound(z, bound);
  UpperSum err;
  // centre
  double cabs = std::fabs(c0), centre = c0;
  for (int k = 0; k < nk; ++k) {
    const double t = x[k]->centre_ - m[k];
    const double e = two_sum_error(x[k]->centre_, -m[k], t);
    if (e != 0.0) err.add(std::fabs(g[k]) * std::fabs(e), 1);
    const double p = g[k] * t;
    cabs += std::fabs(p);
    centre += p;
    if (x[k]->err_ != 0.0) {
      err.add(std::fabs(g[k]) * x[k]->err_, 1);
      z.err_mask_ |= x[k]->err_mask_;
    }
    all_mask |= x[k]->mask();
  }
  z.centre_ = centre;
  if (nk > 0) {
    err.add(kUnitRoundoff * (nk + 2) * cabs, 2 * nk + 3);
    err.add_underflow(2 * nk + 2);
  }
  // terms
  TermBuffer scratch;
  int needed = 1;
  for (int k = 0; k < nk; ++k) needed += x[k]->n_;
  std::uint64_t* oi = ids_target(z, scratch, needed);
  double* oc = coefs_target(z, scratch, needed);
  // k-way merge (as in sum_of_products)
  constexpr std::uint64_t kDone = ~std::uint64_t{0};
  int head[kMaxBlockInputs] = {};
  std::uint64_t next[kMaxBlockInputs];
  for (int k = 0; k < nk; ++k) next[k] = x[k]->n_ > 0 ? x[k]->ids_[0] : kDone;
  int out = 0;
  double sabs = 0.0;
  std::uint64_t id_bits = 0;
  for (;;) {
    std::uint64_t id = kDone;
    for (int k = 0; k < nk; ++k) id = std::min(id, next[k]);
    if (id == kDone) break;
    double c = 0.0;
    for (int k = 0; k < nk; ++k) {
      if (next[k] != id) continue;
      const Affine& f = *x[k];
      const double p = g[k] * f.coefs_[head[k]];
      sabs += std::fabs(p);
      c += p;
      next[k] = ++head[k] < f.n_ ? f.ids_[head[k]] : kDone;
    }
    id_bits |= id;
    oi[out] = id;
    oc[out] = c;
    out += c != 0.0;
  }
  const GroupMask rounded_mask = mask_of_bits(id_bits);
  if (sabs != 0.0) {
    err.add(kUnitRoundoff * (nk + 2) * sabs, needed * nk + 2);  // sabs: up to needed nk rounded sums
    err.add_underflow(needed * nk + 1);
    z.err_mask_ |= rounded_mask;
  }
  if (delta != 0.0) {
    if (z.ctx_ != nullptr) {
      oi[out] = z.ctx_->new_symbol(all_mask).bits();
      oc[out++] = delta;
    } else {
      err.add_exact(delta);
      z.err_mask_ |= all_mask;
    }
  }
  finish(z, oi, oc, out, err);
  return z;
}

}  // namespace detail

// ---- public linear operations ------------------------------------------------------------------
Affine operator+(const Affine& x, const Affine& y) { return AffineOps::add(x, y, false); }
Affine operator-(const Affine& x, const Affine& y) { return AffineOps::add(x, y, true); }
Affine operator*(const Affine& x, const Affine& y) {
  if (x.is_exact_constant() && !y.is_entire()) return AffineOps::scale(y, x.centre(), x.flags());
  if (y.is_exact_constant() && !x.is_entire()) return AffineOps::scale(x, y.centre(), y.flags());
  return AffineOps::multiply(x, y);
}
Affine join(const Affine& a, const Affine& b, GroupMask extra_mask) { return AffineOps::join(a, b, extra_mask); }
Affine intersect_bound(const Affine& x, const Interval& r) {
  Affine z = x;
  z.add_flags(r.flags());
  return AffineOps::restrict(z, r);
}
Affine linear_form(double c0, std::span<const double> g, std::span<const Affine* const> x, std::span<const double> m,
                   double delta, const Interval& bound, Flags flags) {
  return AffineOps::linear_form(c0, g, x, m, delta, bound, flags);
}
Affine sum_of_products(std::span<const Affine* const> x, std::span<const Affine* const> y, std::span<const double> w) {
  return AffineOps::sum_of_products(x, y, w);
}

}  // namespace aa
