// The noise block approximations (shading/noise_block.hpp): the Taylor coefficients reproduce the
// cell polynomial within their error bounds; the affine and interval blocks, values and partial
// derivatives, contain MPFR evaluations of the cell polynomial at dense points of random boxes
// (affine images of two inputs, as on a surface, plus an error term); and on small boxes the
// block is never wider than following the polynomial operation by operation (the previous
// method), for affine forms and for intervals.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "mpfr.hpp"
#include "shading/noise_block.hpp"
#include "shading/noise_impl.hpp"

#ifndef BLOCK_TRIAL_SCALE
#define BLOCK_TRIAL_SCALE 1  // the stress variant runs 100x the containment trials
#endif

namespace {

using aa::Affine;
using aa::Interval;
using shadebake_test::Mp;
using shading::Dual;
using shading::Vec3;
using shading::detail::noise1_cell;
using shading::detail::noise3_cell;

// The noise of one cell in MPFR (no clamping: the cell polynomial itself), and its partial
// derivative along axis a through a dual number.
Mp cell_value(const Vec3<Mp>& f, int64_t i, int64_t j, int64_t k) { return noise3_cell(f, i, j, k, 0); }
Mp cell_partial(const Vec3<Mp>& f, int64_t i, int64_t j, int64_t k, int a) {
  Vec3<Dual<Mp>> fd(Dual<Mp>(f.x, Mp(a == 0), Mp(0)), Dual<Mp>(f.y, Mp(a == 1), Mp(0)),
                    Dual<Mp>(f.z, Mp(a == 2), Mp(0)));
  return noise3_cell(fd, i, j, k, 0).du;
}

bool contains(const Interval& r, const Mp& v) { return Mp(r.lo()) <= v && v <= Mp(r.hi()); }

TEST(NoiseBlock, TaylorCoefficientsReproduceTheCellPolynomial) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01(0, 1), sym(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int64_t i = int64_t(rng() % 100) - 50, j = int64_t(rng() % 100) - 50, k = int64_t(rng() % 100) - 50;
    const double c[3] = {u01(rng), u01(rng), u01(rng)};
    shading::detail::Noise3Taylor t;
    shading::detail::noise3_taylor(c, i, j, k, 0, t);
    for (int s = 0; s < 5; ++s) {
      const Mp d[3] = {Mp(sym(rng)) * 0.3, Mp(sym(rng)) * 0.3, Mp(sym(rng)) * 0.3};
      Mp sum = 0, err = 0;
      for (int p = 0; p < 4; ++p)
        for (int q = 0; q < 4; ++q)
          for (int r = 0; r < 4; ++r) {
            const Mp mono = pow(d[0], p) * pow(d[1], q) * pow(d[2], r);
            sum += Mp(t.b[p][q][r]) * mono;
            err += Mp(t.err[p][q][r]) * abs(mono);
          }
      const Mp exact = cell_value(Vec3<Mp>(Mp(c[0]) + d[0], Mp(c[1]) + d[1], Mp(c[2]) + d[2]), i, j, k);
      // noise = 1/2 + K n3
      const Mp n3 = (exact - Mp(0.5)) / Mp(shading::kNoise3Scale);
      ASSERT_LE(abs(sum - n3), err) << "trial " << trial;
      EXPECT_GT(err, Mp(0));
    }
  }
  for (int trial = 0; trial < 200; ++trial) {
    const int64_t i = int64_t(rng() % 100) - 50;
    const double c = u01(rng);
    shading::detail::Noise1Taylor t;
    shading::detail::noise1_taylor(c, i, 0, t);
    const Mp d = Mp(sym(rng)) * 0.4;
    Mp sum = 0, err = 0;
    for (int p = 0; p < 4; ++p) {
      sum += Mp(t.b[p]) * pow(d, p);
      err += Mp(t.err[p]) * pow(abs(d), p);
    }
    const Mp exact = noise1_cell(Mp(c) + d, i, 0);
    ASSERT_LE(abs(sum - (exact - Mp(0.5)) / 2), err);
  }
}

struct Box {
  Vec3<double> centre, a, e;  // p = centre + U a + V e, U, V in [-1, 1]
};

// Fractional coordinate forms of a box (inside cell 0 of each axis after shifting by the cell),
// with a small error term so that the forms are not pure inputs.
Vec3<Affine> forms_of(aa::AffineContext& ctx, const Box& b, const Affine& U, const Affine& V) {
  auto one = [&](double c, double a, double e) {
    return U * a + V * e + c + Affine::from_interval(Interval(-1e-9, 1e-9));
  };
  return Vec3<Affine>(one(b.centre.x, b.a.x, b.e.x), one(b.centre.y, b.a.y, b.e.y), one(b.centre.z, b.a.z, b.e.z));
}

Box random_box(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> u01(0, 1);
  Box b;
  // keep the box inside [0, 1]^3 (one cell): centre in [size, 1 - size]
  auto centre = [&] { return size + (1 - 2 * size) * u01(rng); };
  b.centre = Vec3<double>(centre(), centre(), centre());
  b.a = Vec3<double>(size * (u01(rng) - 0.5), size * (u01(rng) - 0.5), size * u01(rng)) * 0.5;
  b.e = Vec3<double>(size * u01(rng), size * (u01(rng) - 0.5), size * (u01(rng) - 0.5)) * 0.5;
  return b;
}

TEST(NoiseBlock, AffineAndIntervalBlocksContainMpfrSamples) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0;
  for (double size : {1e-4, 1e-2, 0.1, 0.45}) {
    for (int trial = 0; trial < 60 * BLOCK_TRIAL_SCALE; ++trial) {
      const Box b = random_box(rng, size);
      const int64_t i = int64_t(rng() % 64) - 32, j = int64_t(rng() % 64) - 32, k = int64_t(rng() % 64) - 32;
      aa::AffineContext ctx;
      const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface), V = ctx.input(0.0, 1.0, aa::Group::Surface);
      const Vec3<Affine> f = forms_of(ctx, b, U, V);
      const Interval box[3] = {f.x.range(), f.y.range(), f.z.range()};
      Vec3<Affine> grad;
      const Affine n = shading::detail::noise3_cell_block(f, box, i, j, k, 0, &grad);
      Vec3<Interval> igrad;
      const Interval ni = shading::detail::noise3_cell_range(box, i, j, k, 0, &igrad);
      for (int s = 0; s < 30; ++s) {
        const double eu = s < 4 ? ((s & 1) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
        const double ev = s < 4 ? ((s & 2) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
        const Mp mu(eu), mv(ev);
        const Vec3<Mp> p(Mp(b.centre.x) + mu * b.a.x + mv * b.e.x, Mp(b.centre.y) + mu * b.a.y + mv * b.e.y,
                         Mp(b.centre.z) + mu * b.a.z + mv * b.e.z);
        // The form at this assignment of the inputs, widened by its other symbols and error.
        auto at = [&](const Affine& x) {
          return x.evaluate([&](aa::SymbolId id) { return id == U.id(0) ? eu : (id == V.id(0) ? ev : 0.0); });
        };
        auto widened = [&](const Affine& x) {
          Interval v = at(x);
          double other = 0;
          for (int t = 0; t < x.size(); ++t)
            if (x.id(t) != U.id(0) && x.id(t) != V.id(0)) other += std::fabs(x.coef(t));
          return Interval(aa::sub_down(v.lo(), other * (1 + 1e-15)), aa::add_up(v.hi(), other * (1 + 1e-15)));
        };
        const Mp truth = cell_value(p, i, j, k);
        ASSERT_TRUE(contains(widened(n), truth)) << "size " << size << " trial " << trial;
        ASSERT_TRUE(contains(n.range(), truth));
        ASSERT_TRUE(contains(ni, truth));
        for (int a = 0; a < 3; ++a) {
          const Mp d = cell_partial(p, i, j, k, a);
          ASSERT_TRUE(contains(widened(grad[a]), d)) << "axis " << a << " size " << size;
          ASSERT_TRUE(contains(igrad[a], d)) << "axis " << a << " size " << size;
        }
        ++checks;
      }
    }
  }
  // 1-D
  for (double size : {1e-4, 1e-2, 0.2, 0.45}) {
    for (int trial = 0; trial < 60 * BLOCK_TRIAL_SCALE; ++trial) {
      const double c = size + (1 - 2 * size) * u01(rng), a = size * u01(rng) * 0.9;
      const int64_t i = int64_t(rng() % 64) - 32;
      aa::AffineContext ctx;
      const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface);
      const Affine f = U * a + c;
      Affine slope;
      const Affine n = shading::detail::noise1_cell_block(f, f.range(), i, 0, &slope);
      Interval islope;
      const Interval ni = shading::detail::noise1_cell_range(f.range(), i, 0, &islope);
      for (int s = 0; s < 30; ++s) {
        const double eu = s < 2 ? (s ? 1.0 : -1.0) : 2 * u01(rng) - 1;
        const Mp x = Mp(c) + Mp(eu) * a;
        const Mp truth = noise1_cell(x, i, 0);
        const Mp dtruth = noise1_cell(Dual<Mp>(x, Mp(1), Mp(0)), i, 0).du;
        ASSERT_TRUE(contains(n.range(), truth));
        ASSERT_TRUE(contains(ni, truth));
        ASSERT_TRUE(contains(slope.range(), dtruth));
        ASSERT_TRUE(contains(islope, dtruth));
        ++checks;
      }
    }
  }
  std::printf("noise block containment: %ld points checked\n", checks);
}

// Pieces across several cells (one linear part for all of them, noise3_cells_block): the form at
// each point of the piece, its other symbols free, contains the MPFR noise there, at the piece's
// corners and inside, near the origin and at coordinates up to 1e6; and it is narrower than the
// join of per-cell forms it replaced.
TEST(NoiseBlock, CellsBlockContainsMpfrAtEveryPointOfItsForm) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0;
  for (double far : {10.0, 1e6}) {
    for (double size : {0.05, 0.3, 1.0, 1.8}) {
      double w_cells = 0, w_join = 0;
      int multi = 0;
      for (int trial = 0; trial < 100 * BLOCK_TRIAL_SCALE; ++trial) {
        Box b;
        b.centre = Vec3<double>(far * (2 * u01(rng) - 1), far * (2 * u01(rng) - 1), far * (2 * u01(rng) - 1));
        b.a = Vec3<double>(size * (u01(rng) - 0.5), size * (u01(rng) - 0.5), size * u01(rng)) * 0.5;
        b.e = Vec3<double>(size * u01(rng), size * (u01(rng) - 0.5), size * (u01(rng) - 0.5)) * 0.5;
        aa::AffineContext ctx;
        const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface), V = ctx.input(0.0, 1.0, aa::Group::Surface);
        const Vec3<Affine> p = forms_of(ctx, b, U, V);
        const Affine n = shading::noise(p);
        int64_t first[3], last[3];
        bool several = false;
        for (int a = 0; a < 3; ++a) {
          first[a] = int64_t(std::floor(p[a].range().lo()));
          last[a] = int64_t(std::floor(p[a].range().hi()));
          several = several || last[a] > first[a];
        }
        const bool capped = (last[0] - first[0] + 1) * (last[1] - first[1] + 1) * (last[2] - first[2] + 1) <= 8;
        Vec3<Affine> grad;
        const int64_t zero[3] = {0, 0, 0};
        const Affine direct = capped ? shading::detail::noise3_cells_block(p, first, last, zero, 0, &grad) : Affine();
        if (several && capped) {
          // the join it replaced: per-cell blocks over the cell parts, joined
          Affine joined;
          bool start = true;
          for (int64_t i = first[0]; i <= last[0]; ++i)
            for (int64_t j = first[1]; j <= last[1]; ++j)
              for (int64_t k = first[2]; k <= last[2]; ++k) {
                const Vec3<Affine> f(p.x - double(i), p.y - double(j), p.z - double(k));
                auto part_of = [](const Interval& r) {
                  return Interval(std::clamp(r.lo(), 0.0, 1.0), std::clamp(r.hi(), 0.0, 1.0));
                };
                const Interval box[3] = {part_of(f.x.range()), part_of(f.y.range()), part_of(f.z.range())};
                const Affine part = shading::detail::noise3_cell_block(f, box, i, j, k, 0, nullptr);
                joined = start ? part : aa::join(joined, part);
                start = false;
              }
          w_cells += n.radius();
          w_join += joined.radius();
          ++multi;
        }
        for (int s = 0; s < 24; ++s) {
          const double eu = s < 4 ? ((s & 1) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
          const double ev = s < 4 ? ((s & 2) ? 1.0 : -1.0) : 2 * u01(rng) - 1;
          const Mp mu(eu), mv(ev);
          const Vec3<Mp> q(Mp(b.centre.x) + mu * b.a.x + mv * b.e.x, Mp(b.centre.y) + mu * b.a.y + mv * b.e.y,
                           Mp(b.centre.z) + mu * b.a.z + mv * b.e.z);
          const Mp truth = shading::noise(q);
          auto at = [&](const Affine& z) { return shadebake_test::form_at(z, {{U.id(0), mu}, {V.id(0), mv}}); };
          ASSERT_TRUE(at(n).contains(truth)) << "far " << far << " size " << size << " trial " << trial;
          ASSERT_TRUE(contains(n.range(), truth)) << "far " << far << " size " << size << " trial " << trial;
          if (capped) {
            // the block itself, and its partial derivatives against the cell polynomial's at q
            ASSERT_TRUE(at(direct).contains(truth)) << "block, far " << far << " size " << size << " trial " << trial;
            const Vec3<Mp> cellf(q.x - floor(q.x), q.y - floor(q.y), q.z - floor(q.z));
            const int64_t ci = int64_t(floor(q.x)), cj = int64_t(floor(q.y)), ck = int64_t(floor(q.z));
            for (int a = 0; a < 3; ++a) {
              const Mp d = cell_partial(cellf, ci, cj, ck, a);
              ASSERT_TRUE(at(grad[a]).contains(d))
                  << "axis " << a << ", far " << far << " size " << size << " trial " << trial;
              ASSERT_TRUE(contains(grad[a].range(), d)) << "axis " << a;
            }
          }
          ++checks;
        }
      }
      if (multi > 0) {
        std::printf("far %g, size %g: %d pieces across cells, radius one linear part / join %.3f\n", far, size, multi,
                    w_cells / w_join);
        EXPECT_LT(w_cells, w_join) << "far " << far << " size " << size;
      }
    }
  }
  std::printf("pieces across cells: %ld points checked\n", checks);
}

// The 1-D noise across cells (noise1_cells_block): value and slope forms against MPFR at every
// sample point, the ends included, near the origin and at 1e6.
TEST(NoiseBlock, CellsBlock1ContainsMpfrAtEveryPointOfItsForm) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  long checks = 0;
  for (double far : {10.0, 1e6}) {
    for (double size : {0.05, 0.5, 2.0, 6.0}) {
      for (int trial = 0; trial < 200 * BLOCK_TRIAL_SCALE; ++trial) {
        const double c = far * (2 * u01(rng) - 1), a = 0.5 * size * u01(rng);
        aa::AffineContext ctx;
        const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface);
        const Affine x = U * a + c + Affine::from_interval(Interval(-1e-9, 1e-9));
        const int64_t first = int64_t(std::floor(x.range().lo())), last = int64_t(std::floor(x.range().hi()));
        if (last - first + 1 > 8) continue;
        Affine slope;
        const Affine n = shading::detail::noise1_cells_block(x, first, last, 0, 0, &slope);
        // through noise() too (within_certified on top)
        const Affine via = shading::noise(x);
        for (int s = 0; s < 24; ++s) {
          const double eu = s < 2 ? (s ? 1.0 : -1.0) : 2 * u01(rng) - 1;
          for (double tiny : {-1e-9, 1e-9}) {
            const Mp q = Mp(c) + Mp(eu) * a + Mp(tiny);
            const int64_t i = int64_t(floor(q));
            const Mp truth = noise1_cell(q - Mp(double(i)), i, 0);
            const Mp dtruth = noise1_cell(Dual<Mp>(q - Mp(double(i)), Mp(1), Mp(0)), i, 0).du;
            auto check = [&](const Affine& z, const Mp& v, const char* what) {
              ASSERT_TRUE(shadebake_test::form_at(z, {{U.id(0), Mp(eu)}}).contains(v))
                  << what << ", far " << far << " size " << size << " trial " << trial;
              ASSERT_TRUE(contains(z.range(), v)) << what << " range, far " << far << " size " << size;
            };
            check(n, truth, "value");
            check(via, truth, "noise()");
            check(slope, dtruth, "slope");
            ++checks;
          }
        }
      }
    }
  }
  std::printf("1-D pieces across cells: %ld points checked\n", checks);
}

// On small boxes (the sampler refines down to texels, where the noise's argument spans a small
// part of a cell) the block is at least as tight as the polynomial followed operation by
// operation, for affine forms and for intervals.
TEST(NoiseBlock, AtLeastAsTightAsTheOperationLevelPolynomialOnSmallBoxes) {
  std::mt19937_64 rng(3);
  for (double size : {1e-4, 1e-3, 1e-2, 0.05}) {
    double ratio_aa = 0, ratio_ia = 0, worst_aa = 0, worst_ia = 0;
    const int trials = 200;
    for (int trial = 0; trial < trials; ++trial) {
      const Box b = random_box(rng, size);
      const int64_t i = int64_t(rng() % 64) - 32, j = int64_t(rng() % 64) - 32, k = int64_t(rng() % 64) - 32;
      aa::AffineContext ctx;
      const Affine U = ctx.input(0.0, 1.0, aa::Group::Surface), V = ctx.input(0.0, 1.0, aa::Group::Surface);
      const Vec3<Affine> f = forms_of(ctx, b, U, V);
      const Interval box[3] = {f.x.range(), f.y.range(), f.z.range()};
      const double w_block = shading::detail::noise3_cell_block(f, box, i, j, k, 0, nullptr).range().width();
      const double w_ops = noise3_cell(f, i, j, k, 0).range().width();
      const double wi_block = shading::detail::noise3_cell_range(box, i, j, k, 0, nullptr).width();
      const double wi_ops = noise3_cell(Vec3<Interval>(box[0], box[1], box[2]), i, j, k, 0).width();
      EXPECT_LE(w_block, w_ops) << "size " << size << " trial " << trial;
      EXPECT_LE(wi_block, wi_ops) << "size " << size << " trial " << trial;
      ratio_aa += w_block / w_ops / trials;
      ratio_ia += wi_block / wi_ops / trials;
      worst_aa = std::max(worst_aa, w_block / w_ops);
      worst_ia = std::max(worst_ia, wi_block / wi_ops);
    }
    std::printf("box size %-6g block / operation-level width: AA mean %.3f worst %.3f, IA mean %.3f worst %.3f\n", size,
                ratio_aa, worst_aa, ratio_ia, worst_ia);
  }
}

}  // namespace
