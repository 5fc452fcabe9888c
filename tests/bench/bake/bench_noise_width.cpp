// How tight the affine noise is over a surface piece, by the piece's size in lattice cells: what
// limits turbulence-based shaders (marble) at the texel scale, where the finest octaves span a
// large part of a cell. For random flat pieces (a centre in [0, 10)^3 and two random directions,
// both edges `side` cells long, as a texel's position is two surface symbols), the medians of
//   true      the range of the 3-D noise over the piece (33 x 33 points),
//   AA / IA   the width of the affine and the interval noise,
//   box       the range over the piece's 3-D bounding box (17^3 points), less the true range: what
//             any bound computed over the box of the coordinates cannot avoid,
// and the affine excess (AA - true) for pieces inside one cell and for pieces across cells.
//
//   bench_bake_noise_width [pieces=2000]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "aa/aa.hpp"
#include "shading/noise.hpp"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

using Point = std::array<double, 3>;

// A piece: p(s, t) = centre + s a + t b, s, t in [-1, 1].
struct Piece {
  Point centre, a, b;
  Point at(double s, double t) const {
    return {centre[0] + s * a[0] + t * b[0], centre[1] + s * a[1] + t * b[1], centre[2] + s * a[2] + t * b[2]};
  }
};

double point_noise(const Point& p) { return shading::noise(shading::Vec3<double>(p[0], p[1], p[2])); }

}  // namespace

int main(int argc, char** argv) {
  const int pieces = argc > 1 ? std::atoi(argv[1]) : 2000;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0), signed_unit(-1.0, 1.0);
  auto direction = [&](double half_length) {
    Point d{signed_unit(rng), signed_unit(rng), signed_unit(rng)};
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& x : d) x *= half_length / n;
    return d;
  };
  std::printf("%6s %8s %8s %8s %8s %8s | %-22s %-22s\n", "side", "true", "AA", "IA", "box", "AA/true",
              "AA excess in one cell", "AA excess across cells");
  for (const double side : {0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.8}) {
    std::vector<double> truth, affine, interval, box, ratio, one_cell, across;
    for (int n = 0; n < pieces; ++n) {
      const Piece piece{{10 * unit(rng), 10 * unit(rng), 10 * unit(rng)}, direction(side / 2), direction(side / 2)};
      aa::AffineContext ctx;
      const aa::Affine s = ctx.input(0.0, 1.0, aa::Group::Surface), t = ctx.input(0.0, 1.0, aa::Group::Surface);
      shading::Vec3<aa::Affine> p;
      shading::Vec3<aa::Interval> pi;
      for (int k = 0; k < 3; ++k) {
        p[k] = piece.centre[k] + s * piece.a[k] + t * piece.b[k];
        pi[k] = p[k].range();
      }
      const aa::Interval ra = shading::noise(p).range(), ri = shading::noise(pi);
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (int q = 0; q < 33 * 33; ++q) {
        const double v = point_noise(piece.at(-1 + (q % 33) / 16.0, -1 + (q / 33) / 16.0));
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
      double blo = HUGE_VAL, bhi = -HUGE_VAL;
      for (int q = 0; q < 17 * 17 * 17; ++q) {
        const int step[3] = {q % 17, (q / 17) % 17, q / 289};
        Point x;
        for (int k = 0; k < 3; ++k) x[k] = pi[k].lo() + (pi[k].hi() - pi[k].lo()) * step[k] / 16.0;
        const double v = point_noise(x);
        blo = std::min(blo, v), bhi = std::max(bhi, v);
      }
      bool in_one_cell = true;
      for (int k = 0; k < 3; ++k) in_one_cell = in_one_cell && std::floor(pi[k].lo()) == std::floor(pi[k].hi());
      truth.push_back(hi - lo);
      affine.push_back(ra.hi() - ra.lo());
      interval.push_back(ri.hi() - ri.lo());
      box.push_back((bhi - blo) - (hi - lo));
      ratio.push_back((ra.hi() - ra.lo()) / (hi - lo));
      (in_one_cell ? one_cell : across).push_back((ra.hi() - ra.lo()) - (hi - lo));
    }
    std::printf("%6.2f %8.4f %8.4f %8.4f %8.4f %8.2f | %5.1f %% of pieces %6.4f  %5.1f %% of pieces %6.4f\n", side,
                median(truth), median(affine), median(interval), median(box), median(ratio),
                100.0 * static_cast<double>(one_cell.size()) / pieces, median(one_cell),
                100.0 * static_cast<double>(across.size()) / pieces, median(across));
  }
  return 0;
}
