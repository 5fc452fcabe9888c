// Surfaces: atlas layout, exact derivatives (dual numbers vs MPFR central differences), outward
// normals, the teapot, the evaluation entry point on real surfaces.
#include <gtest/gtest.h>

#include <boost/multiprecision/mpfr.hpp>
#include <random>

#include "shaders/evaluate.hpp"
#include "shaders/registry.hpp"
#include "surface/parametric_surface.hpp"
#include "surface/teapot.hpp"

namespace {

using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<120>, boost::multiprecision::et_off>;
using namespace surface;
using shading::Vec3;

TEST(Atlas, GridChartsAreDisjointAndInside) {
  auto charts = grid_atlas(32, 1.0 / 256);
  ASSERT_EQ(charts.size(), 32u);
  for (size_t i = 0; i < charts.size(); ++i) {
    const Rect& a = charts[i];
    EXPECT_GE(a.s0, 1.0 / 256 - 1e-15);
    EXPECT_LE(a.s1, 1 - 1.0 / 256 + 1e-15);
    EXPECT_LT(a.s0, a.s1);
    for (size_t j = i + 1; j < charts.size(); ++j) {
      const Rect& b = charts[j];
      EXPECT_FALSE(a.overlaps(b)) << i << " " << j;
      // gutters of 2/256 between neighbours
      if (std::abs(a.t0 - b.t0) < 1e-12 && b.s0 > a.s1) {
        EXPECT_GE(b.s0 - a.s1, 2.0 / 256 - 1e-12);
      }
    }
  }
  EXPECT_THROW(grid_atlas(4, 0.3), std::invalid_argument);
}

template <class Shape>
void check_derivatives(const Shape& shape, const char* name) {
  // Dual-number derivatives of P and N against central differences evaluated in MPFR (h = 1e-15,
  // so the difference error O(h^2) is far below the double rounding of the duals).
  ShapePatch<Shape> patch(shape);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(0.05, 0.95);
  const Mp h("1e-15");
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    double u = d(rng), v = d(rng);
    PatchPoint<double> p = patch.evaluate(u, v);
    auto pos = [&](const Mp& uu, const Mp& vv) { return shape.position(uu, vv); };
    auto nrm = [&](const Mp& uu, const Mp& vv) { return shape.normal(uu, vv); };
    Mp U(u), V(v);
    Vec3<Mp> dPu = (pos(U + h, V) - pos(U - h, V)) / (2 * h), dPv = (pos(U, V + h) - pos(U, V - h)) / (2 * h);
    Vec3<Mp> dNu = (nrm(U + h, V) - nrm(U - h, V)) / (2 * h), dNv = (nrm(U, V + h) - nrm(U, V - h)) / (2 * h);
    for (int c = 0; c < 3; ++c) {
      auto check = [&](double got, const Mp& want) {
        double w = double(want);
        double err = std::abs(got - w);
        worst = std::max(worst, err / (1 + std::abs(w)));
        EXPECT_LE(err, 1e-12 * (1 + std::abs(w))) << name << " u=" << u << " v=" << v;
      };
      check(p.P[c].du, dPu[c]);
      check(p.P[c].dv, dPv[c]);
      check(p.N[c].du, dNu[c]);
      check(p.N[c].dv, dNv[c]);
    }
  }
  std::printf("%s: max relative derivative error %.3g\n", name, worst);
}

TEST(Derivatives, DualsMatchMpfrDifferences) {
  check_derivatives(SphereShape{1.3}, "sphere");
  check_derivatives(CylinderShape{0.7, 2.0}, "cylinder");
  check_derivatives(TorusShape{1.0, 0.3}, "torus");
  check_derivatives(PlaneShape{2.0, 3.0}, "plane");
  auto cps = teapot_patches(1.0);
  for (int p : {0, 5, 13, 17, 21, 26, 30}) check_derivatives(BezierShape{cps[p], 1.0}, "teapot patch");
}

TEST(Derivatives, BezierDerivativeMatchesDual) {
  // The analytic dPdu of the Bezier shape equals the dual-number derivative of P.
  auto cps = teapot_patches(1.0);
  BezierShape b{cps[9], 1.0};
  ShapePatch<BezierShape> patch(b);
  auto p = patch.evaluate(0.3, 0.6);
  Vec3<double> du = b.dpdu(0.3, 0.6), dv = b.dpdv(0.3, 0.6);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(p.P[c].du, du[c], 1e-13);
    EXPECT_NEAR(p.P[c].dv, dv[c], 1e-13);
  }
}

TEST(Surfaces, NormalsPointOutward) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(0.02, 0.98);
  auto sphere = make_sphere(1.0);
  auto cyl = make_cylinder(1.0, 2.0);
  for (int k = 0; k < 100; ++k) {
    double u = d(rng), v = d(rng);
    auto p = sphere->eval(u, v);
    EXPECT_GT(shading::dot(shading::value_of(p.N), shading::value_of(p.P)), 0.99);
    EXPECT_NEAR(shading::length(shading::value_of(p.P)), 1.0, 1e-14);
    auto c = cyl->eval(u, v);
    Vec3<double> P = shading::value_of(c.P);
    EXPECT_GT(shading::dot(shading::value_of(c.N), Vec3<double>(P.x, 0.0, P.z)), 0.99);
  }
  // Image-like parametrisations are left-handed from outside: orientation -1.
  EXPECT_EQ(sphere->orientation(), -1.0);
  EXPECT_EQ(make_plane()->orientation(), -1.0);
}

TEST(Teapot, ThirtyTwoPatchesOutwardAndYUp) {
  auto teapot = make_teapot();
  ASSERT_EQ(teapot->piece_count(), 32u);
  auto cps = teapot_patches(1.0);
  double ymin = 1e9, ymax = -1e9;
  for (int p = 0; p < 32; ++p) {
    int outward = 0, total = 0;
    for (int i = 1; i < 8; ++i)
      for (int j = 1; j < 8; ++j) {
        auto pp = teapot->patch(PieceId(p)).eval(i / 8.0, j / 8.0);
        Vec3<double> P = shading::value_of(pp.P), N = shading::value_of(pp.N);
        ymin = std::min(ymin, P.y);
        ymax = std::max(ymax, P.y);
        // Away from the axis the part is built around: the body's y axis, the handle's and
        // spout's centre lines (in the rotated frame).
        Vec3<double> c(0, P.y, 0);
        if (p >= 12 && p < 20) {
          // Handle and spout: half tubes with u around the tube, so the tube's centre at this v
          // is the midpoint of the half circle's ends.
          auto end0 = teapot->patch(PieceId(p)).eval(0.0, j / 8.0), end1 = teapot->patch(PieceId(p)).eval(1.0, j / 8.0);
          c = (shading::value_of(end0.P) + shading::value_of(end1.P)) * 0.5;
        }
        if (p >= 28) c = Vec3<double>(0, 1.0, 0);   // bottom: away from the inside
        if (p < 4 || p == 18 || p == 19) continue;  // the rim's and spout tip's lips curl over: see below
        total++;
        outward += shading::dot(N, P - c) > 0;
      }
    if (total) {
      EXPECT_GE(outward, total * 9 / 10) << "patch " << p;
    }
  }
  EXPECT_NEAR(ymin, 0.0, 0.05);   // base at y = 0 after the rotation to +Y up
  EXPECT_NEAR(ymax, 3.15, 0.05);  // the lid knob on top
}

TEST(Teapot, NeighbouringPatchesAgreeAlongSharedEdges) {
  // Orientation is consistent across every shared edge, so the outward checks above carry over to
  // the lips that curl (rim, spout tip).
  auto teapot = make_teapot();
  auto edge_point = [&](int p, int e, double t) {
    double u = e == 0 ? 0.0 : e == 1 ? 1.0 : t, v = e == 2 ? 0.0 : e == 3 ? 1.0 : t;
    return teapot->patch(PieceId(p)).eval(u, v);
  };
  int shared = 0;
  for (int p = 0; p < 32; ++p)
    for (int q = p + 1; q < 32; ++q)
      for (int e = 0; e < 4; ++e)
        for (int f = 0; f < 4; ++f) {
          for (double t : {0.3, 0.6}) {
            auto a = edge_point(p, e, t);
            for (double t2 : {t, 1.0 - t}) {
              auto b = edge_point(q, f, t2);
              if (shading::length(shading::value_of(a.P) - shading::value_of(b.P)) > 1e-9) continue;
              Vec3<double> na = shading::value_of(a.N), nb = shading::value_of(b.N);
              if (shading::length(na) < 1e-9 || shading::length(nb) < 1e-9) continue;
              ++shared;
              EXPECT_GT(shading::dot(na, nb), 0.0) << "patches " << p << " and " << q;
            }
          }
        }
  EXPECT_GT(shared, 60);
}

TEST(Surfaces, PiecesAndChartsAnswerQueries) {
  auto teapot = make_teapot();
  const Rect& c = teapot->charts()[5];
  double s = 0.5 * (c.s0 + c.s1), t = 0.5 * (c.t0 + c.t1);
  ASSERT_TRUE(teapot->piece_at(s, t).has_value());
  EXPECT_EQ(*teapot->piece_at(s, t), 5u);
  EXPECT_TRUE(teapot->outside_all_charts(0.9999, 0.9999));  // the empty grid cells
  std::vector<PieceId> hits;
  teapot->pieces_overlapping(Rect{c.s0 - 0.01, c.t0 - 0.01, c.s0 + 0.001, c.t0 + 0.001}, hits);
  EXPECT_NE(std::find(hits.begin(), hits.end(), 5u), hits.end());
  // u, v run over [0, 1] across the chart and the texture coordinates' derivatives are the scale.
  Geometry<double> g = teapot->geometry(5, c.s1, c.t0);
  EXPECT_NEAR(g.u, 1.0, 1e-14);
  EXPECT_NEAR(g.v, 0.0, 1e-14);
  EXPECT_NEAR(g.s.du, c.s1 - c.s0, 1e-15);
  EXPECT_NEAR(g.du_per_ds * (c.s1 - c.s0), 1.0, 1e-15);
}

TEST(Surfaces, TessellationIsCounterClockwiseOutward) {
  for (auto surf : {make_sphere_surface(1.0), make_teapot(), make_torus_surface()}) {
    TriangleMesh m = surf->tessellate(8);
    ASSERT_GT(m.triangle_count(), 0u);
    int agree = 0, total = 0;
    for (size_t f = 0; f < m.triangle_count(); ++f) {
      auto a = m.positions[m.indices[3 * f]], b = m.positions[m.indices[3 * f + 1]],
           c = m.positions[m.indices[3 * f + 2]];
      Vec3<double> face = shading::cross(b - a, c - a);
      if (shading::length(face) < 1e-12) continue;
      Vec3<double> n = m.normals[m.indices[3 * f]] + m.normals[m.indices[3 * f + 1]] + m.normals[m.indices[3 * f + 2]];
      ++total;
      agree += shading::dot(face, n) > 0;
    }
    EXPECT_GE(agree, total * 99 / 100);
  }
}

TEST(Evaluate, EntryPointShadesASphere) {
  auto sphere = make_sphere_surface(1.0);
  auto material = shaders::make_material("plastic");
  std::vector<shading::LightSpec> specs(2);
  specs[0].type = shading::LightType::Ambient;
  specs[0].intensity = 0.2;
  specs[1].type = shading::LightType::Distant;
  specs[1].direction = {0, 0, -1};  // travelling towards -z: lights the +z side
  auto lights = shading::make_lights<double>(specs);
  const Vec3<double> eye(0, 0, 5);
  const Rect& c = sphere->charts()[0];
  auto shade_at = [&](double u, double v, const Vec3<double>& e) {
    shaders::ShadeInput<double> in{c.s0 + u * (c.s1 - c.s0), c.t0 + v * (c.t1 - c.t0), 1.0 / 512, 1.0 / 512};
    return shaders::evaluate<double>(material, *sphere, 0, lights, e, in);
  };
  auto front = shade_at(0.0 + 1e-9, 0.5, eye);  // u = 0: the +z side, facing the light and the eye
  auto back = shade_at(0.5, 0.5, -eye);         // -z side seen from -z: ambient only
  EXPECT_EQ(front.Oi, 1.0);
  EXPECT_GT(front.Ci.r, back.Ci.r + 0.4);
  EXPECT_NEAR(back.Ci.r, 0.2, 1e-12);  // Ka = 1 times the ambient light
  // A view direction input replaces the eye.
  Vec3<double> view(0, 0, 1);
  shaders::ShadeInput<double> in{c.s0 + 1e-9, 0.5 * (c.t0 + c.t1), 0.0, 0.0, &view};
  auto viewed = shaders::evaluate<double>(material, *sphere, 0, lights, Vec3<double>(100, 0, 0), in);
  EXPECT_NEAR(viewed.Ci.r, front.Ci.r, 1e-6);
}

}  // namespace

namespace {

// The lid tip and the base centre are apexes (a patch row collapsed to one point): their normals
// stay defined there and keep the direction of dPdu x dPdv nearby.
TEST(Teapot, ApexNormalsAreDefined) {
  auto cps = teapot_patches(1.0);
  for (int p : {20, 21, 22, 23, 28, 29, 30, 31}) {
    ShapePatch<BezierShape> patch(BezierShape(cps[p], 1.0));
    EXPECT_TRUE(patch.shape().apex_v0) << p;
    for (double u : {0.0, 0.3, 0.8}) {
      Vec3<double> n0 = shading::value_of(patch.evaluate(u, 0.0, Derivatives::None).N);
      ASSERT_GT(shading::length(n0), 1e-6) << p;
      double up = shading::normalize(n0).y;
      EXPECT_GT(std::abs(up), 0.99) << p;  // vertical at the tip and at the base centre
      EXPECT_EQ(up > 0, p < 28) << p;      // up on the lid, down under the base
      // away from the apex: same direction as the cross product of the derivatives
      BezierShape b(cps[p], 1.0);
      Vec3<double> c = shading::cross(b.dpdu(u, 0.3), b.dpdv(u, 0.3));
      Vec3<double> n = b.normal(u, 0.3);
      EXPECT_NEAR(shading::dot(shading::normalize(c), shading::normalize(n)), 1.0, 1e-12);
    }
  }
  EXPECT_FALSE(BezierShape(cps[5], 1.0).apex_v0);
}

}  // namespace
