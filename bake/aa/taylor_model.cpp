// Second-order Taylor models (see taylor_model.hpp).
#include "aa/taylor_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <span>

namespace aa::taylor {

namespace {

// Final sums of nonnegative terms: computed by fewer than 1000 roundings in round-to-nearest, so
// a factor 1 + 2^-40 and 2^-1000 absolute bound the exact sum from above.
constexpr double kSumMargin = 1.0 + 0x1p-40;
constexpr double kSumAbs = 0x1p-1000;
// One rounding of a product or sum with result v: at most u |v| + eta (2^-52 = 2u, with room).
inline double one_rounding(double v) { return std::fabs(v) * 0x1p-52 + 0x1p-1070; }

// Coefficients of a Taylor shift: at most 12 roundings along any path, so gamma_12 of the same
// computation on absolute values bounds the error (Higham 3.1), and that computation is itself
// within gamma_12 of its exact value: 12 u (1 + 13 u)^2 < 16 u = 2^-49. 2^-1000 covers underflow.
constexpr double kCoefRel = 0x1p-49;
constexpr double kCoefAbs = 0x1p-1000;

struct VA {  // a value and the same expression on absolute values
  double v, a;
};
inline VA operator+(VA x, VA y) { return {x.v + y.v, x.a + y.a}; }
inline VA operator*(VA x, VA y) { return {x.v * y.v, x.a * y.a}; }

void set_powers(Frame& f, int a) {
  const double h = f.h[a];
  f.hp[a][0] = 1.0;
  f.hp[a][1] = h;
  f.hp[a][2] = h * h;
  f.hp[a][3] = h * h * h;
}

bool linear_parts(const aa::Affine* const x[], int axes, LinearParts& L) {
  int head[kMaxAxes] = {0, 0, 0};
  for (;;) {
    std::uint64_t id = ~std::uint64_t{0};
    for (int a = 0; a < axes; ++a)
      if (head[a] < x[a]->size()) id = std::min(id, x[a]->id(head[a]).bits());
    if (id == ~std::uint64_t{0}) break;
    if (L.n == kQuadraticSymbols) return false;
    for (int a = 0; a < kMaxAxes; ++a) {
      double c = 0.0;
      if (a < axes && head[a] < x[a]->size() && x[a]->id(head[a]).bits() == id) c = x[a]->coef(head[a]++);
      L.v[L.n][a] = c;
      L.R[a] += std::fabs(c);
    }
    ++L.n;
  }
  for (int a = 0; a < axes; ++a) L.e[a] = x[a]->error();
  return true;
}

// Centre and half-width (rounded up) of a box side.
void box_side(const aa::Interval& r, double& c, double& h) {
  const double lo = r.lo(), hi = r.hi();
  c = lo + 0.5 * (hi - lo);
  const double w = std::max(hi - c, c - lo);
  h = w + one_rounding(w);
}

struct Bounds {
  double lo, hi;
};

// An interval containing Q(d) = d^T P d (P symmetric) at every true d of the forms of L:
//   diagonal symbols: (v_s^T P v_s) e_s^2 with e_s^2 in [0, 1];
//   pairs s < t: 2 v_s^T P v_t e_s e_t in +-2 |v_s^T P v_t|;
//   the private error terms: Q(lin + err xi) - Q(lin) within 2 R^T |P| err + err^T |P| err.
// Rounding: every quantity above is a sum of products of v and P entries; with fewer than
// n^2 + 40 roundings on any path the error is below that many u times the same sums on absolute
// values, which are at most A = (R + err)^T |P| (R + err).
Bounds quadratic_bound(const double P[kMaxAxes][kMaxAxes], const LinearParts& L) {
  double lo = 0.0, hi = 0.0;
  double w[kQuadraticSymbols][kMaxAxes];
  for (int s = 0; s < L.n; ++s) {
    for (int b = 0; b < kMaxAxes; ++b) w[s][b] = P[0][b] * L.v[s][0] + P[1][b] * L.v[s][1] + P[2][b] * L.v[s][2];
    const double css = w[s][0] * L.v[s][0] + w[s][1] * L.v[s][1] + w[s][2] * L.v[s][2];
    lo += std::min(css, 0.0);
    hi += std::max(css, 0.0);
  }
  double off = 0.0;
  for (int s = 0; s < L.n; ++s)
    for (int t = s + 1; t < L.n; ++t) off += std::fabs(w[s][0] * L.v[t][0] + w[s][1] * L.v[t][1] + w[s][2] * L.v[t][2]);
  double xi = 0.0, abs_all = 0.0;
  for (int a = 0; a < kMaxAxes; ++a)
    for (int b = 0; b < kMaxAxes; ++b) {
      const double p = std::fabs(P[a][b]);
      xi += p * (2.0 * L.R[a] + L.e[a]) * L.e[b];
      abs_all += p * (L.R[a] + L.e[a]) * (L.R[b] + L.e[b]);
    }
  const double spread = 2.0 * off + xi;
  const double rounding = (double(L.n) * L.n + 40.0) * 0x1p-52 * abs_all * kSumMargin + kSumAbs;
  return {lo - spread - rounding, hi + spread + rounding};  // the two subtractions: within `rounding`
}

// Per-degree magnitudes of a model's polynomial part over the box: deg[k] >= sum over |alpha| = k
// of (|t_alpha| + e_alpha) h^alpha.
void degree_magnitudes(const Model& m, const Frame& f, double deg[3]) {
  deg[0] = std::fabs(m.t0) + m.e0;
  deg[1] = 0.0;
  deg[2] = 0.0;
  for (int a = 0; a < f.axes; ++a) {
    deg[1] += (std::fabs(m.t1[a]) + m.e1[a]) * f.h[a];
    for (int b = a; b < f.axes; ++b) deg[2] += (std::fabs(m.t2[a][b]) + m.e2[a][b]) * f.h[a] * f.h[b];
  }
}

// A coefficient product p q with its error bound from those of p and q and its own rounding.
struct VE {
  double v, e;
};
inline VE mul(double p, double ep, double q, double eq) {
  const double v = p * q;
  return {v, std::fabs(p) * eq + ep * std::fabs(q) + ep * eq + one_rounding(v)};
}
inline VE operator+(VE x, VE y) {
  const double v = x.v + y.v;
  return {v, x.e + y.e + one_rounding(v)};
}

}  // namespace

Frame frame_of(const aa::Affine* const x[], const aa::Interval box[], int axes) {
  Frame f;
  f.axes = axes;
  // (When a form's bound, and so the box, is much tighter than its affine range, the box centre
  // is the better expansion point.)
  bool centred = true;
  for (int a = 0; a < axes && centred; ++a)
    centred = box[a].contains(x[a]->centre()) && x[a]->radius() <= 0.55 * (box[a].hi() - box[a].lo());
  if (centred) centred = linear_parts(x, axes, f.L);
  f.symbolic = centred;
  for (int a = 0; a < axes; ++a) {
    if (centred) {
      // every true value is within the radius (rounded up) of the centre, and inside the box
      const double c = x[a]->centre();
      const double to_box = std::max(c - box[a].lo(), box[a].hi() - c);
      f.c[a] = c;
      f.h[a] = std::min(x[a]->radius(), to_box + one_rounding(to_box));
    } else {
      box_side(box[a], f.c[a], f.h[a]);
    }
  }
  for (int a = 0; a < kMaxAxes; ++a) set_powers(f, a);
  return f;
}

Frame frame_of(const aa::Interval box[], int axes) {
  Frame f;
  f.axes = axes;
  for (int a = 0; a < axes; ++a) box_side(box[a], f.c[a], f.h[a]);
  for (int a = 0; a < kMaxAxes; ++a) set_powers(f, a);
  return f;
}

// Degrees used per axis (unused axes only have degree 0).
inline int degree_limit(const Frame& f, int a) { return a < f.axes ? 4 : 1; }

// The affine approximation of a monomial e^alpha of the scaled offsets e_a = d_a / h_a in
// [-1, 1]: e^alpha = M + sum_a S_a e_a + r with |r| <= R. Per axis, e^0 = 1, e^1 = e,
// e^2 = 1/2 + [-1/2, 1/2], e^3 = (3/4) e + [-1/4, 1/4] (the Chebyshev line of the cube),
// e^4 = 1/2 + [-1/2, 1/2], each of total magnitude 1; a product of such factors keeps M = prod m_a and S_a = s_a prod_(b != a) m_b,
// and the rest is at most 1 - |M| - sum |S_a|. A monomial with only even powers lies in [0, 1]:
// M = R = 1/2 (tighter than the product rule there).
struct MonomialLine {
  double M, S[kMaxAxes], R;
};
constexpr double magnitude(double v) { return v < 0.0 ? -v : v; }
constexpr MonomialLine monomial_line(const int k[kMaxAxes]) {
  // powers up to 4 (products of two models); e^4 in [0, 1] like e^2
  constexpr double m_of[5] = {1.0, 0.0, 0.5, 0.0, 0.5}, s_of[5] = {0.0, 1.0, 0.0, 0.75, 0.0};
  MonomialLine l{};
  bool all_even = true;
  l.M = 1.0;
  for (int a = 0; a < kMaxAxes; ++a) {
    l.M *= m_of[k[a]];
    all_even = all_even && k[a] % 2 == 0;
  }
  if (all_even && (k[0] + k[1] + k[2]) > 0) {
    l.M = 0.5;
    l.R = 0.5;
    return l;
  }
  double used = magnitude(l.M);
  for (int a = 0; a < kMaxAxes; ++a) {
    double v = s_of[k[a]];
    for (int b = 0; b < kMaxAxes; ++b)
      if (b != a) v *= m_of[k[b]];
    l.S[a] = v;
    used += magnitude(v);
  }
  l.R = 1.0 - used;  // exact: M, S_a and their sums are small dyadic fractions
  return l;
}

// monomial_line depends only on the exponents: a table of all 5^3 lines, made at compile time
// (the noise block asks for 54 per model, four models per cell, and this was 11% of an AA bake's
// work; a table made on first use still cost a guard test and a call per look-up).
constexpr std::array<MonomialLine, 125> kMonomialLines = [] {
  std::array<MonomialLine, 125> t{};
  for (int p = 0; p < 5; ++p)
    for (int q = 0; q < 5; ++q)
      for (int r = 0; r < 5; ++r) {
        const int e[kMaxAxes] = {p, q, r};
        t[static_cast<std::size_t>((p * 5 + q) * 5 + r)] = monomial_line(e);
      }
  return t;
}();
inline const MonomialLine& monomial_line_of(const int k[kMaxAxes]) {
  return kMonomialLines[static_cast<std::size_t>((k[0] * 5 + k[1]) * 5 + k[2])];
}

// Adds the term b d^k (|k| >= 3, b known within eb) to m: its monomial line's M into t0, S_a
// into the slope of d_a (as b h^(k - e_a) S_a, no division), R into rest. The additions to t0
// and t1 are rounded (one_rounding into e0, e1, with the products' own rounding). hp = h^k.
double power(const Frame& f, int a, int k) { return k <= 3 ? f.hp[a][k] : f.hp[a][2] * f.hp[a][2]; }
inline double powers_of(const Frame& f, const int k[kMaxAxes]) {
  return power(f, 0, k[0]) * power(f, 1, k[1]) * power(f, 2, k[2]);
}
inline void add_high_term(Model& m, const Frame& f, const int k[kMaxAxes], const MonomialLine& l, double hp, double b,
                          double eb) {
  m.rest += eb * hp;
  if (b == 0.0) return;
  const double bh = b * hp;
  // bh = b h^k with h^k (and the lowered powers) computed by at most 7 roundings:
  // 8 one_rounding(bh) = 16 u |bh| covers their relative error in all three parts.
  m.rest += std::fabs(bh) * l.R + 8.0 * one_rounding(bh);
  if (l.M != 0.0) {
    m.t0 += bh * l.M;
    m.e0 += one_rounding(m.t0);
  }
  for (int a = 0; a < f.axes; ++a) {
    if (l.S[a] == 0.0) continue;
    const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    const double ha = (k[a] > 0 ? power(f, a, k[a] - 1) : 0.0) * power(f, b1, k[b1]) * power(f, b2, k[b2]);
    const double add = b * ha * l.S[a];
    m.t1[a] += add;
    m.e1[a] += one_rounding(add) + one_rounding(m.t1[a]);
  }
}
void add_high_term(Model& m, const Frame& f, const int k[kMaxAxes], double b, double eb) {
  add_high_term(m, f, k, monomial_line_of(k), powers_of(f, k), b, eb);
}

// The monomials of degree >= 3 of a polynomial of degree <= 3 in each used axis (unused axes
// only have degree 0), in the order of the (p, q, r) loops, with their monomial lines: a table per
// axis count, made once. Only four of them (even exponents) add to t0, and each of those with one
// odd exponent adds to that axis's slope only (S_a != 0 needs k_a odd and the others even), so the
// table also lists those two kinds apart: from_coefficients then runs three short loops without
// tests instead of one loop with a test per monomial and axis.
struct HighMonomial {
  int k[kMaxAxes];
  MonomialLine line;
  int axis;  // the slope axis (one odd exponent), or -1
};
struct HighMonomials {
  std::array<HighMonomial, 54> all;
  std::array<int, 54> centre, slope;  // indices into all: M != 0, and S_axis != 0
  int n = 0, n_centre = 0, n_slope = 0;
};
const HighMonomials& high_monomials(int axes) {
  static const auto tables = [] {
    std::array<HighMonomials, kMaxAxes + 1> t{};
    for (int axes = 0; axes <= kMaxAxes; ++axes) {
      HighMonomials& hm = t[static_cast<std::size_t>(axes)];
      const int nq = axes > 1 ? 4 : 1, nr = axes > 2 ? 4 : 1;  // as degree_limit
      for (int p = 0; p < 4; ++p)
        for (int q = 0; q < nq; ++q)
          for (int r = 0; r < nr; ++r) {
            if (p + q + r < 3) continue;
            const int i = hm.n++;
            HighMonomial& h = hm.all[static_cast<std::size_t>(i)];
            h.k[0] = p;
            h.k[1] = q;
            h.k[2] = r;
            h.line = monomial_line(h.k);
            h.axis = -1;
            for (int a = 0; a < axes; ++a)
              if (h.line.S[a] != 0.0) h.axis = a;
            if (h.line.M != 0.0) hm.centre[static_cast<std::size_t>(hm.n_centre++)] = i;
            if (h.axis >= 0) hm.slope[static_cast<std::size_t>(hm.n_slope++)] = i;
          }
    }
    return t;
  }();
  return tables[static_cast<std::size_t>(axes)];
}

Model from_coefficients(const double coef[4][4][4], const double err[4][4][4], const Frame& f) {
  Model m;
  m.t0 = coef[0][0][0];
  m.e0 = err[0][0][0];
  const int unit[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < f.axes; ++a) {
    m.t1[a] = coef[unit[a][0]][unit[a][1]][unit[a][2]];
    m.e1[a] = err[unit[a][0]][unit[a][1]][unit[a][2]];
    for (int b = a; b < f.axes; ++b) {
      const int p = unit[a][0] + unit[b][0], q = unit[a][1] + unit[b][1], r = unit[a][2] + unit[b][2];
      m.t2[a][b] = coef[p][q][r];
      m.e2[a][b] = err[p][q][r];
    }
  }
  // Terms of degree >= 3: b d^alpha = b h^alpha e^alpha with the monomial's line, as add_high_term
  // adds them (the same products and sums, in the same order for t0 and each t1[a]; rest is a sum
  // of nonnegative terms, here in two running sums).
  const HighMonomials& high = high_monomials(f.axes);
  auto hp_of = [&](const int k[kMaxAxes]) { return f.hp[0][k[0]] * f.hp[1][k[1]] * f.hp[2][k[2]]; };
  double rest_err = 0.0, rest_line = 0.0;
  for (int i = 0; i < high.n; ++i) {
    const HighMonomial& h = high.all[static_cast<std::size_t>(i)];
    const double b = coef[h.k[0]][h.k[1]][h.k[2]], hp = hp_of(h.k);
    rest_err += err[h.k[0]][h.k[1]][h.k[2]] * hp;
    const double bh = b * hp;
    // bh = b h^k with h^k (and the lowered powers) computed by at most 7 roundings:
    // 8 one_rounding(bh) = 16 u |bh| covers their relative error in all three parts.
    rest_line += b != 0.0 ? std::fabs(bh) * h.line.R + 8.0 * one_rounding(bh) : 0.0;
  }
  m.rest = rest_err + rest_line;
  for (int c = 0; c < high.n_centre; ++c) {
    const HighMonomial& h = high.all[static_cast<std::size_t>(high.centre[static_cast<std::size_t>(c)])];
    const double b = coef[h.k[0]][h.k[1]][h.k[2]];
    if (b == 0.0) continue;
    m.t0 += b * hp_of(h.k) * h.line.M;
    m.e0 += one_rounding(m.t0);
  }
  for (int c = 0; c < high.n_slope; ++c) {
    const HighMonomial& h = high.all[static_cast<std::size_t>(high.slope[static_cast<std::size_t>(c)])];
    const double b = coef[h.k[0]][h.k[1]][h.k[2]];
    if (b == 0.0) continue;
    const int a = h.axis, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    const double ha = f.hp[a][h.k[a] - 1] * f.hp[b1][h.k[b1]] * f.hp[b2][h.k[b2]];
    const double add = b * ha * h.line.S[a];
    m.t1[a] += add;
    m.e1[a] += one_rounding(add) + one_rounding(m.t1[a]);
  }
  return m;
}

void partial_coefficients(const double coef[4][4][4], const double err[4][4][4], const Frame& f, int a,
                          double dc[4][4][4], double de[4][4][4]) {
  const int nq = degree_limit(f, 1), nr = degree_limit(f, 2);
  for (int p = 0; p < 4; ++p)
    for (int q = 0; q < 4; ++q)
      for (int r = 0; r < 4; ++r) {
        dc[p][q][r] = de[p][q][r] = 0.0;
        if (q >= nq || r >= nr) continue;
        const int pp = p + (a == 0), qq = q + (a == 1), rr = r + (a == 2);
        if (pp > 3 || qq > 3 || rr > 3) continue;
        const double n = a == 0 ? pp : (a == 1 ? qq : rr);
        dc[p][q][r] = n * coef[pp][qq][rr];
        // the scaled error of the coefficient and the rounding of n * coef itself
        de[p][q][r] = n * err[pp][qq][rr] + one_rounding(dc[p][q][r]);
      }
}

Model partial_from_coefficients(const double coef[4][4][4], const double err[4][4][4], const Frame& f, int a) {
  double dc[4][4][4], de[4][4][4];
  partial_coefficients(coef, err, f, a, dc, de);
  return from_coefficients(dc, de, f);
}

Model operator+(const Model& x, const Model& y) {
  Model z;
  z.t0 = x.t0 + y.t0;
  z.e0 = x.e0 + y.e0 + one_rounding(z.t0);
  for (int a = 0; a < kMaxAxes; ++a) {
    z.t1[a] = x.t1[a] + y.t1[a];
    z.e1[a] = x.e1[a] + y.e1[a] + one_rounding(z.t1[a]);
    for (int b = a; b < kMaxAxes; ++b) {
      z.t2[a][b] = x.t2[a][b] + y.t2[a][b];
      z.e2[a][b] = x.e2[a][b] + y.e2[a][b] + one_rounding(z.t2[a][b]);
    }
  }
  z.rest = x.rest + y.rest;
  return z;
}

Model operator*(const Model& x, double k) {
  Model z;
  const double ak = std::fabs(k);
  z.t0 = x.t0 * k;
  z.e0 = x.e0 * ak + one_rounding(z.t0);
  for (int a = 0; a < kMaxAxes; ++a) {
    z.t1[a] = x.t1[a] * k;
    z.e1[a] = x.e1[a] * ak + one_rounding(z.t1[a]);
    for (int b = a; b < kMaxAxes; ++b) {
      z.t2[a][b] = x.t2[a][b] * k;
      z.e2[a][b] = x.e2[a][b] * ak + one_rounding(z.t2[a][b]);
    }
  }
  z.rest = x.rest * ak;
  return z;
}

Model operator-(const Model& x, const Model& y) { return x + y * -1.0; }

Model product(const Model& x, const Model& y, const Frame& f) {
  Model z;
  const VE c0 = mul(x.t0, x.e0, y.t0, y.e0);
  z.t0 = c0.v;
  z.e0 = c0.e;
  for (int a = 0; a < f.axes; ++a) {
    const VE c1 = mul(x.t0, x.e0, y.t1[a], y.e1[a]) + mul(x.t1[a], x.e1[a], y.t0, y.e0);
    z.t1[a] = c1.v;
    z.e1[a] = c1.e;
    for (int b = a; b < f.axes; ++b) {
      VE c2 = mul(x.t0, x.e0, y.t2[a][b], y.e2[a][b]) + mul(x.t2[a][b], x.e2[a][b], y.t0, y.e0);
      if (a == b)
        c2 = c2 + mul(x.t1[a], x.e1[a], y.t1[a], y.e1[a]);
      else
        c2 = c2 + (mul(x.t1[a], x.e1[a], y.t1[b], y.e1[b]) + mul(x.t1[b], x.e1[b], y.t1[a], y.e1[a]));
      z.t2[a][b] = c2.v;
      z.e2[a][b] = c2.e;
    }
  }
  // The products of degree 3 and 4 of the polynomial parts: collected per monomial, then each
  // through its monomial line (add_high_term); everything with a rest is bounded by magnitudes.
  double X[3], Y[3];
  degree_magnitudes(x, f, X);
  degree_magnitudes(y, f, Y);
  const double xall = X[0] + X[1] + X[2], yall = Y[0] + Y[1] + Y[2];
  z.rest = xall * y.rest + x.rest * yall + x.rest * y.rest;
  struct Term {
    int k[kMaxAxes];
    double v, e;
  };
  // the model's terms of degree 1 and 2 as (exponent, value, error)
  auto terms_of = [&](const Model& m, Term* out) {
    int n = 0;
    for (int a = 0; a < f.axes; ++a) {
      Term t{{0, 0, 0}, m.t1[a], m.e1[a]};
      t.k[a] = 1;
      out[n++] = t;
    }
    for (int a = 0; a < f.axes; ++a)
      for (int b = a; b < f.axes; ++b) {
        Term t{{0, 0, 0}, m.t2[a][b], m.e2[a][b]};
        ++t.k[a];
        ++t.k[b];
        out[n++] = t;
      }
    return n;
  };
  Term tx[9], ty[9];
  const int nx = terms_of(x, tx), ny = terms_of(y, ty);
  Term high[32];  // the distinct monomials of degree 3 and 4 (at most 25 for three axes), first seen first
  int nh = 0;
  std::int8_t slot[5][5][5];  // where each exponent's sum is in high (-1: not yet)
  std::memset(slot, -1, sizeof slot);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int k0 = tx[i].k[0] + ty[j].k[0], k1 = tx[i].k[1] + ty[j].k[1], k2 = tx[i].k[2] + ty[j].k[2];
      if (k0 + k1 + k2 < 3) continue;
      const VE c = mul(tx[i].v, tx[i].e, ty[j].v, ty[j].e);
      std::int8_t& h = slot[k0][k1][k2];
      if (h < 0) {
        h = static_cast<std::int8_t>(nh);
        high[nh++] = Term{{k0, k1, k2}, 0.0, 0.0};
      }
      high[h].v += c.v;
      high[h].e += c.e + one_rounding(high[h].v);
    }
  for (int h = 0; h < nh; ++h) add_high_term(z, f, high[h].k, high[h].v, high[h].e);
  return z;
}

namespace {

// The pieces of offset + scale * m that to_form and to_range share: the centre c0, the slopes,
// and the radius delta of everything else.
struct Linearized {
  double c0, slope[kMaxAxes], delta;
};
// rest, when given, is a second enclosure of the model's remainder P(c + d) - t0 - t1 . d
// (bernstein_rest); the tighter of it and the model's own is kept.
Linearized linearize(const Model& m, const Frame& f, double scale, double offset, const Enclosure* rest = nullptr) {
  // The quadratic part: over the box (d_a^2 in [0, h_a^2], d_a d_b in +-h_a h_b), and over the
  // symbols when the frame has them.
  double qneg = 0.0, qpos = 0.0, errs = m.e0;
  for (int a = 0; a < f.axes; ++a) {
    errs += m.e1[a] * f.h[a];
    for (int b = a; b < f.axes; ++b) {
      const double t = m.t2[a][b] * f.h[a] * f.h[b];
      if (a == b) {
        qneg += std::max(-t, 0.0);
        qpos += std::max(t, 0.0);
      } else {
        qneg += std::fabs(t);
        qpos += std::fabs(t);
      }
      errs += m.e2[a][b] * f.h[a] * f.h[b];
    }
  }
  double qlo = -(qneg * kSumMargin + kSumAbs), qhi = qpos * kSumMargin + kSumAbs;
  if (f.symbolic) {
    double P[kMaxAxes][kMaxAxes];
    for (int a = 0; a < kMaxAxes; ++a)
      for (int b = a; b < kMaxAxes; ++b) P[a][b] = P[b][a] = a == b ? m.t2[a][a] : 0.5 * m.t2[a][b];  // halving: exact
    const Bounds q = quadratic_bound(P, f.L);
    qlo = std::max(qlo, q.lo);
    qhi = std::min(qhi, q.hi);
  }
  double qmid, inner;
  if (rest == nullptr) {
    qmid = 0.5 * (qlo + qhi);
    const double qrad = std::max(qhi - qmid, qmid - qlo);
    inner = m.rest + errs + qrad + one_rounding(qrad) + one_rounding(m.t0 + qmid);
  } else {
    // The model's whole remainder as an interval (its spread and the two sums rounded outward),
    // intersected with the other enclosure: both contain every value of the remainder.
    const double spread = (m.rest + errs) * kSumMargin + kSumAbs;
    double lo = qlo - spread, hi = qhi + spread;
    lo -= one_rounding(lo);
    hi += one_rounding(hi);
    if (rest->lo <= hi && rest->hi >= lo) {  // (they overlap whenever both enclose)
      lo = std::max(lo, rest->lo);
      hi = std::min(hi, rest->hi);
    }
    qmid = 0.5 * (lo + hi);
    const double qrad = std::max(hi - qmid, qmid - lo);
    inner = qrad + one_rounding(qrad) + one_rounding(m.t0 + qmid);
  }
  const double v0 = m.t0 + qmid;
  Linearized out;
  const double sv0 = scale * v0;
  out.c0 = offset + sv0;
  double slack = one_rounding(sv0) + one_rounding(out.c0);
  for (int a = 0; a < kMaxAxes; ++a) {
    out.slope[a] = scale * m.t1[a];
    slack += one_rounding(out.slope[a]) * f.h[a];
  }
  out.delta = (std::fabs(scale) * inner + slack) * kSumMargin + kSumAbs;
  return out;
}

aa::Interval range_of(const Linearized& l, const Frame& f, const aa::Interval& bound) {
  double r = l.delta;
  for (int a = 0; a < f.axes; ++a) r += std::fabs(l.slope[a]) * f.h[a];
  r = r * kSumMargin + kSumAbs;
  const double lo = std::max(aa::sub_down(l.c0, r), bound.lo()), hi = std::min(aa::add_up(l.c0, r), bound.hi());
  return lo <= hi ? aa::Interval::raw(lo, hi, bound.flags()) : bound;
}

// A second range of the same model, exact for its separable quadratic part: each axis's
// t1_a d + t2_aa d^2 over [-h_a, h_a] has its range at the ends or the vertex (where a linear
// form can only take the midpoint of d^2's range), the mixed terms within +-|t2_ab| h_a h_b,
// plus the remainder and the coefficient errors. Each computed value is widened by four roundings
// of its magnitude.
aa::Interval separable_range(const Model& m, const Frame& f, double scale, double offset, const aa::Interval& bound) {
  double lo = m.t0, hi = m.t0;
  double slack = m.rest + m.e0 + one_rounding(m.t0);
  for (int a = 0; a < f.axes; ++a) {
    const double s = m.t1[a], q = m.t2[a][a], h = f.h[a];
    const double sh = s * h, qh = q * h * h;
    double glo = std::min(qh - sh, qh + sh), ghi = std::max(qh - sh, qh + sh);
    if (q != 0.0) {
      const double vertex = -s / (2.0 * q);  // inside the box: the extreme there
      if (std::fabs(vertex) < h) {
        const double gv = -(s * s) / (4.0 * q);
        glo = std::min(glo, gv);
        ghi = std::max(ghi, gv);
      }
      // the vertex value rounds too (a few ulps of s^2 / |q|, at most |s| h / 2 here)
      slack += 4.0 * one_rounding(std::fabs(sh));
    }
    lo += glo;
    hi += ghi;
    slack += 4.0 * (one_rounding(sh) + one_rounding(qh)) + 2.0 * (one_rounding(lo) + one_rounding(hi));
    slack += m.e1[a] * h + m.e2[a][a] * h * h;
    for (int b = a + 1; b < f.axes; ++b) slack += (std::fabs(m.t2[a][b]) + m.e2[a][b]) * h * f.h[b];
  }
  slack = slack * kSumMargin + kSumAbs;
  lo -= slack;
  hi += slack;
  // offset + scale [lo, hi], rounded outward
  const aa::Interval v = aa::Interval(offset) + aa::Interval(lo, hi) * scale;
  const double l2 = std::max(v.lo(), bound.lo()), h2 = std::min(v.hi(), bound.hi());
  return l2 <= h2 ? aa::Interval::raw(l2, h2, bound.flags()) : bound;
}

}  // namespace

namespace {

// One axis of the conversion from the power basis of e in [-1, 1] to the Bernstein basis of
// degree 3, times 3 (so that every factor is an integer): e^0 -> (3, 3, 3, 3),
// e^1 -> (-3, -1, 1, 3), e^2 -> (3, -1, -1, 3), e^3 -> (-3, 3, -3, 3). Three roundings along
// any path; on absolute values each output is at most 3 sum |c|.
// c[0], c[s], c[2 s], c[3 s] in place.
inline void to_bernstein3(double* c, int s) {
  const double s02 = c[0] + c[2 * s], s13 = c[s] + c[3 * s];
  const double b0 = 3.0 * (s02 - s13), b3 = 3.0 * (s02 + s13);
  const double b1 = 3.0 * (c[0] + c[3 * s]) - (c[s] + c[2 * s]);
  const double b2 = 3.0 * (c[0] - c[3 * s]) + (c[s] - c[2 * s]);
  c[0] = b0;
  c[s] = b1;
  c[2 * s] = b2;
  c[3 * s] = b3;
}

// to_bernstein3 along one used axis of b, for every used index of the other two.
void to_bernstein_along(double b[4][4][4], const int n[kMaxAxes], int axis) {
  constexpr int stride[kMaxAxes] = {16, 4, 1};
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  double* flat = &b[0][0][0];
  for (int i = 0; i < n[a1]; ++i)
    for (int j = 0; j < n[a2]; ++j) to_bernstein3(flat + i * stride[a1] + j * stride[a2], stride[axis]);
}

// The Bernstein coefficients over the frame's box of P(c + h e) - t0 - sum_a t1_a h_a e_a,
// times S = 3^axes, and a bound E on the distance of every true value of that polynomial (P
// within err) from the exact polynomial of the computed coefficients, plus the conversion's
// rounding (in units of the unscaled polynomial).
//
// Rounding: a_alpha = coef h^alpha takes at most 9 roundings (the powers, their product, the
// coefficient), so it is within 10 u |a| of coef times the exact power; the linear part's
// subtraction rounds twice more (at most 2 u (|coef h| + |T|) + u |a|, T = fl(t1 h)), the
// coefficient errors add err h^alpha. With A = sum |a_alpha| and Lin = |t0| + sum |T|, the
// conversion (9 roundings on any path; on absolute values at most S A) adds at most 10 u S A,
// the division by S u A: E = margin (sum err h^alpha + 32 u (A + Lin)) + 2^-1000 bounds it all
// (|e^alpha| <= 1 on the box, so a coefficient's error is at most its error on the range).
struct Bernstein {
  double b[4][4][4];
  int n[kMaxAxes];
  double scale;      // S
  double error;      // E
  double magnitude;  // A + Lin (as computed)
};
void bernstein_of(const double coef[4][4][4], const double err[4][4][4], const Frame& f, double t0,
                  const double t1[kMaxAxes], Bernstein& out) {
  for (int a = 0; a < kMaxAxes; ++a) out.n[a] = degree_limit(f, a);
  const int n0 = out.n[0], n1 = out.n[1], n2 = out.n[2];
  double abs_sum = 0.0, err_sum = 0.0, lin = std::fabs(t0);
  for (int p = 0; p < n0; ++p)
    for (int q = 0; q < n1; ++q)
      for (int r = 0; r < n2; ++r) {
        const double hp = f.hp[0][p] * f.hp[1][q] * f.hp[2][r];
        out.b[p][q][r] = coef[p][q][r] * hp;
        err_sum += err[p][q][r] * hp;
      }
  out.b[0][0][0] -= t0;
  for (int a = 0; a < f.axes; ++a) {
    const double T = t1[a] * f.h[a];
    lin += std::fabs(T) + std::fabs(coef[a == 0][a == 1][a == 2] * f.h[a]);
    out.b[a == 0][a == 1][a == 2] -= T;
  }
  for (int p = 0; p < n0; ++p)
    for (int q = 0; q < n1; ++q)
      for (int r = 0; r < n2; ++r) abs_sum += std::fabs(out.b[p][q][r]);
  // the tensor conversion, one used axis at a time
  for (int axis = kMaxAxes - 1; axis >= 0; --axis)
    if (out.n[axis] == 4) to_bernstein_along(out.b, out.n, axis);
  out.scale = f.axes == 3 ? 27.0 : (f.axes == 2 ? 9.0 : 3.0);
  out.magnitude = abs_sum + lin;
  out.error = (err_sum + 32.0 * aa::kUnitRoundoff * out.magnitude) * kSumMargin + kSumAbs;
}

// B with the linear part t0 + sum_a T_a e_a (T_a = fl(t1_a h_a)) added back: the Bernstein
// coefficients of P itself. Per coefficient S t0 + (S / 3) sum_a k_a T_a (k_a in {-3, -1, 1, 3},
// the linear monomial's scaled Bernstein coefficients; S / 3 k_a is an exact integer) and the
// sum: at most 6 roundings on S (|t0| + sum |T|) and one on the result, at most S (A + Lin) in
// magnitude: 8 u (A + Lin) more error in the unscaled polynomial (16 u with room).
void add_linear_part(Bernstein& B, const Frame& f, double t0, const double t1[kMaxAxes]) {
  constexpr double k[4] = {-3.0, -1.0, 1.0, 3.0};
  const double third = B.scale / 3.0;  // 1, 3 or 9: exact
  double T[kMaxAxes] = {0.0, 0.0, 0.0};
  for (int a = 0; a < f.axes; ++a) T[a] = third * t1[a] * f.h[a];
  const double c = B.scale * t0;
  for (int p = 0; p < B.n[0]; ++p)
    for (int q = 0; q < B.n[1]; ++q)
      for (int r = 0; r < B.n[2]; ++r) {
        double lin = c;
        if (B.n[0] == 4) lin += k[p] * T[0];
        if (B.n[1] == 4) lin += k[q] * T[1];
        if (B.n[2] == 4) lin += k[r] * T[2];
        B.b[p][q][r] += lin;
      }
  B.error += (16.0 * aa::kUnitRoundoff * B.magnitude) * kSumMargin;
}

Enclosure enclosure_of(const Bernstein& B) {
  double lo = B.b[0][0][0], hi = lo;
  for (int p = 0; p < B.n[0]; ++p)
    for (int q = 0; q < B.n[1]; ++q)
      for (int r = 0; r < B.n[2]; ++r) {
        lo = std::min(lo, B.b[p][q][r]);
        hi = std::max(hi, B.b[p][q][r]);
      }
  // the division by S and the subtraction of E round once each (2 u |v| + eta: one_rounding)
  lo = lo / B.scale - B.error;
  hi = hi / B.scale + B.error;
  return {lo - one_rounding(lo), hi + one_rounding(hi)};
}

bool wants_bernstein(const Frame& f) {
  for (int a = 0; a < f.axes; ++a)
    if (f.h[a] >= kBernsteinSide) return true;
  return false;
}

}  // namespace

Enclosure bernstein_rest(const double coef[4][4][4], const double err[4][4][4], const Frame& f, double t0,
                         const double t1[kMaxAxes], Enclosure* range) {
  Bernstein B;
  bernstein_of(coef, err, f, t0, t1, B);
  const Enclosure rest = enclosure_of(B);
  if (range != nullptr) {
    add_linear_part(B, f, t0, t1);
    *range = enclosure_of(B);
  }
  return rest;
}

namespace {
// range intersected with offset + scale [whole] (rounded outward); both contain the values.
aa::Interval narrowed_by(const aa::Interval& range, const Enclosure& whole, double scale, double offset) {
  const aa::Interval own = aa::Interval(offset) + aa::Interval(whole.lo, whole.hi) * scale;
  const double lo = std::max(range.lo(), own.lo()), hi = std::min(range.hi(), own.hi());
  return lo <= hi ? aa::Interval::raw(lo, hi, range.flags()) : range;
}
}  // namespace

aa::Affine to_form(const double coef[4][4][4], const double err[4][4][4], const Frame& f, const aa::Affine* const x[],
                   double scale, double offset, const aa::Interval& bound) {
  const Model m = from_coefficients(coef, err, f);
  if (!wants_bernstein(f)) return to_form(m, f, x, scale, offset, bound);
  Enclosure whole;
  const Enclosure rest = bernstein_rest(coef, err, f, m.t0, m.t1, &whole);
  const Linearized l = linearize(m, f, scale, offset, &rest);
  const aa::Interval r = narrowed_by(range_of(l, f, separable_range(m, f, scale, offset, bound)), whole, scale, offset);
  return aa::linear_form(l.c0, std::span<const double>(l.slope, f.axes), std::span<const aa::Affine* const>(x, f.axes),
                         std::span<const double>(f.c, f.axes), l.delta, r);
}

aa::Interval to_range(const double coef[4][4][4], const double err[4][4][4], const Frame& f, double scale,
                      double offset, const aa::Interval& bound) {
  const Model m = from_coefficients(coef, err, f);
  const aa::Interval range = to_range(m, f, scale, offset, bound);
  if (!wants_bernstein(f)) return range;
  const double zero[kMaxAxes] = {0.0, 0.0, 0.0};
  return narrowed_by(range, bernstein_rest(coef, err, f, 0.0, zero), scale, offset);  // t0 = t1 = 0: P's own
}

aa::Affine to_form(const Model& m, const Frame& f, const aa::Affine* const x[], double scale, double offset,
                   const aa::Interval& bound) {
  const Linearized l = linearize(m, f, scale, offset);
  // Both ranges contain the values: their intersection is the form's bound.
  const aa::Interval range = range_of(l, f, separable_range(m, f, scale, offset, bound));
  return aa::linear_form(l.c0, std::span<const double>(l.slope, f.axes), std::span<const aa::Affine* const>(x, f.axes),
                         std::span<const double>(f.c, f.axes), l.delta, range);
}

aa::Interval to_range(const Model& m, const Frame& f, double scale, double offset, const aa::Interval& bound) {
  return range_of(linearize(m, f, scale, offset), f, separable_range(m, f, scale, offset, bound));
}

void taylor_shift2(const double a[4][4], double cx, double cy, double coef[4][4][4], double err[4][4][4]) {
  // Repeated synthetic division: after pass k, c[k] is the k-th Taylor coefficient; at most 6
  // roundings per shift along any path, 12 for both.
  auto shift = [](VA c[4], VA x) {
    for (int k = 0; k < 3; ++k)
      for (int j = 2; j >= k; --j) c[j] = c[j] + c[j + 1] * x;
  };
  const VA X{cx, std::fabs(cx)}, Y{cy, std::fabs(cy)};
  VA r[4][4];  // r[i][p]: power y^i, dx^p
  for (int i = 0; i < 4; ++i) {
    VA row[4];
    for (int j = 0; j < 4; ++j) row[j] = {a[i][j], std::fabs(a[i][j])};
    shift(row, X);
    for (int p = 0; p < 4; ++p) r[i][p] = row[p];
  }
  for (int p = 0; p < 4; ++p) {
    VA col[4];
    for (int i = 0; i < 4; ++i) col[i] = r[i][p];
    shift(col, Y);
    for (int q = 0; q < 4; ++q)
      for (int s = 0; s < 4; ++s) {
        coef[p][q][s] = s == 0 ? col[q].v : 0.0;
        err[p][q][s] = s == 0 ? col[q].a * kCoefRel + kCoefAbs : 0.0;
      }
  }
}

}  // namespace aa::taylor
