// Built-ins: vectors, faceforward/reflect, spline's end rule, turbulence's octave rule, lights,
// and dual-number derivatives of composite expressions against MPFR differences.
#include <gtest/gtest.h>

#include <random>

#include "mpfr.hpp"
#include "shading/dual.hpp"
#include "shading/globals.hpp"
#include "shading/light.hpp"
#include "shading/noise_impl.hpp"
#include "shading/spline.hpp"
#include "shading/turbulence.hpp"

namespace {

using shadebake_test::Mp;
using shading::Color;
using shading::Dual;
using shading::Vec3;

TEST(Vectors, BasicBuiltins) {
  Vec3<double> a(1, 2, 3), b(-2, 0.5, 4);
  EXPECT_EQ(shading::dot(a, b), -2 + 1 + 12);
  Vec3<double> c = shading::cross(a, b);
  EXPECT_EQ(shading::dot(c, a), 0);
  EXPECT_EQ(shading::dot(c, b), 0);
  EXPECT_NEAR(shading::length(shading::normalize(b)), 1.0, 1e-15);
  // faceforward: N faces against I, judged by Ng (not by N itself).
  Vec3<double> N(0, 1, 0), Ng(0, 1, 0);
  EXPECT_EQ(shading::faceforward(N, Vec3<double>(0, -1, 0), Ng).y, 1.0);
  EXPECT_EQ(shading::faceforward(N, Vec3<double>(0, 1, 0), Ng).y, -1.0);
  EXPECT_EQ(shading::faceforward(N, Vec3<double>(0, 1, 0), Vec3<double>(0, -1, 0)).y, 1.0);
  Vec3<double> r = shading::reflect(Vec3<double>(1, -1, 0), N);
  EXPECT_EQ(r.x, 1.0);
  EXPECT_EQ(r.y, 1.0);
}

TEST(Spline, RenderManEndRuleAndKnots) {
  std::vector<double> k = {9, 1, 2, 7, 3, -4, 8};                            // n = 7: 4 segments
  EXPECT_DOUBLE_EQ(shading::spline(0.0, std::span<const double>(k)), 1.0);   // k1
  EXPECT_DOUBLE_EQ(shading::spline(1.0, std::span<const double>(k)), -4.0);  // k(n-2)
  EXPECT_DOUBLE_EQ(shading::spline(-3.0, std::span<const double>(k)), 1.0);  // clamped
  EXPECT_DOUBLE_EQ(shading::spline(7.0, std::span<const double>(k)), -4.0);
  for (int j = 0; j <= 4; ++j) EXPECT_NEAR(shading::spline(j / 4.0, std::span<const double>(k)), k[j + 1], 1e-14);
  // C1 at the breakpoints; the Catmull-Rom tangent (k(j+2) - k(j)) / 2 per segment.
  for (int j = 1; j < 4; ++j) {
    double x = j / 4.0, h = 1e-7;
    double left =
        (shading::spline(x, std::span<const double>(k)) - shading::spline(x - h, std::span<const double>(k))) / h;
    double right =
        (shading::spline(x + h, std::span<const double>(k)) - shading::spline(x, std::span<const double>(k))) / h;
    EXPECT_NEAR(left, right, 1e-4);
    EXPECT_NEAR(left / 4.0, 0.5 * (k[j + 2] - k[j]), 1e-4);
  }
  std::vector<Color<double>> ck = {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 5}};
  Color<double> c = shading::spline(0.5, std::span<const Color<double>>(ck));
  EXPECT_NEAR(c.r, 1.5, 1e-14);
  EXPECT_NEAR(c.b, 3.5, 1e-14);
  EXPECT_THROW(shading::spline(0.5, std::span<const double>(k.data(), 3)), std::invalid_argument);
}

TEST(Turbulence, BranchFreeFormIsTheLoop) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> d(-3, 3), e(-7, 1);
  for (int k = 0; k < 3000; ++k) {
    Vec3<double> P(d(rng), d(rng), d(rng));
    double ps = k % 50 == 0 ? 0.0 : std::pow(10.0, e(rng));
    double sum = 0, scale = 1;
    int n = 0;
    while (scale > 2 * ps && n < 16) {
      sum += scale * shading::noise(P * (1 / scale));
      scale *= 0.5;
      ++n;
    }
    if (n < 16 && scale > ps) sum += std::clamp(scale / ps - 1, 0.0, 1.0) * scale * shading::noise(P * (1 / scale));
    EXPECT_NEAR(shading::turbulence(P, ps), sum, 1e-14) << ps;
  }
}

TEST(Lights, AmbientDiffuseSpecular) {
  std::vector<shading::LightSpec> specs(3);
  specs[0].type = shading::LightType::Ambient;
  specs[0].intensity = 0.25;
  specs[0].color = {1, 0.5, 0};
  specs[1].type = shading::LightType::Distant;
  specs[1].direction = {0, -1, 0};  // travelling down
  specs[1].intensity = 2;
  specs[2].type = shading::LightType::Point;
  specs[2].position = {0, 0, 2};
  specs[2].intensity = 8;
  auto lights = shading::make_lights<double>(specs);
  std::span<const shading::Light<double>> L(lights);
  Color<double> a = shading::ambient(L);
  EXPECT_EQ(a.r, 0.25);
  EXPECT_EQ(a.g, 0.125);
  Vec3<double> P(0, 0, 0), N(0, 1, 0);
  // distant light straight from above: 2; point light at distance 2 along +z: grazing, 0.
  EXPECT_NEAR(shading::diffuse(L, P, N).r, 2.0, 1e-15);
  Vec3<double> Nz(0, 0, 1);
  EXPECT_NEAR(shading::diffuse(L, P, Nz).r, 8.0 / 4.0, 1e-15);  // 1/|L|^2
  // specular exponent 1/roughness: half-vector at 45 degrees, cos = sqrt(1/2).
  Vec3<double> V(0, 0, 1);
  double want = 2.0 * std::pow(std::sqrt(0.5), 10) + 2.0 * 1.0;  // distant + point (H = N)
  EXPECT_NEAR(shading::specular(L, P, Nz, V, 0.1).r, want, 1e-12);
  EXPECT_NEAR(shading::specular(L, P, Nz, V, 0.3).r, 2.0 * std::pow(std::sqrt(0.5), 1 / 0.3) + 2.0, 1e-12);
}

TEST(Duals, DerivativesOfCompositesMatchMpfr) {
  // f(u, v) = normalize(P) . something + sqrt, sin, cos, division, abs and pow on top.
  auto f = [](const auto& u, const auto& v) {
    using namespace aa;
    using namespace shading;
    using T = std::remove_cvref_t<decltype(u)>;
    Vec3<T> P(u * 2.0 + v, sin(u) * v, cos(v) + 3.0);
    Vec3<T> n = normalize(P);
    T x = dot(n, Vec3<T>(T(0.3), T(-0.2), T(0.9)));
    return pow(abs(x - 0.5) + sqrt(u * u + 1.0) / (v + 2.0), 3) + noise(P * 3.0);
  };
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  const Mp h("1e-25");
  for (int k = 0; k < 1000; ++k) {
    double u = d(rng), v = d(rng);
    Dual<double> r = f(Dual<double>::variable_u(u), Dual<double>::variable_v(v));
    Mp U(u), V(v);
    double fu = ((f(U + h, V) - f(U - h, V)) / (2 * h)).convert_to<double>();
    double fv = ((f(U, V + h) - f(U, V - h)) / (2 * h)).convert_to<double>();
    EXPECT_NEAR(r.v, f(U, V).convert_to<double>(), 1e-13 * (1 + std::abs(r.v)));
    EXPECT_NEAR(r.du, fu, 1e-11 * (1 + std::abs(fu)));
    EXPECT_NEAR(r.dv, fv, 1e-11 * (1 + std::abs(fv)));
  }
}

TEST(Duals, AreaAndCalculatenormalOfASphere) {
  // P(u, v) on a sphere of radius r with phi = 2 pi u, theta = pi v:
  // |dPdu x dPdv| = 2 pi^2 r^2 sin(theta).
  const double r = 1.7, pi = 3.141592653589793;
  for (double v : {0.2, 0.5, 0.8}) {
    auto P = [&](const Dual<double>& U, const Dual<double>& V) {
      Dual<double> phi = U * (2 * pi), theta = V * pi;
      return Vec3<Dual<double>>(sin(theta) * sin(phi) * r, cos(theta) * r, sin(theta) * cos(phi) * r);
    };
    Vec3<Dual<double>> p = P(Dual<double>::variable_u(0.3), Dual<double>::variable_v(v));
    double want = 2 * pi * pi * r * r * std::sin(pi * v);
    EXPECT_NEAR(shading::area(p, 1e-3, 2e-3), want * 2e-6, 1e-15);
    shading::ShadingGlobals<double> g;
    g.orientation = -1;  // this parametrisation is left-handed seen from outside
    Vec3<double> n = shading::calculatenormal(p, g);
    EXPECT_GT(shading::dot(n, shading::value_of(p)), 0.0);
    EXPECT_NEAR(shading::length(n), want, 1e-12);
  }
}

}  // namespace
