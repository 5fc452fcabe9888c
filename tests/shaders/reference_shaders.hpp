#pragma once
// An independent double-precision evaluation of every shader, written directly from SHADERS.md's
// formulas and the noise definition stated in bake/shading/noise.hpp. It shares no code with the
// templated library: its own vectors, hash, noise (corner-sum form with an analytic gradient),
// spline (matrix form), lights, turbulence (the literal loop) and analytic derivatives in place
// of dual numbers.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ref {

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(V3 a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(V3 a, double k) { return {a.x * k, a.y * k, a.z * k}; }
inline V3 operator*(double k, V3 a) { return {a.x * k, a.y * k, a.z * k}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double len(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 unit(V3 a) { return a * (1.0 / len(a)); }
using RGB = std::array<double, 3>;
inline RGB operator*(RGB a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
inline RGB operator*(RGB a, RGB b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
inline RGB operator+(RGB a, RGB b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

// ---- noise, from its stated definition ------------------------------------------------------------
inline uint32_t mix(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}
inline double grad(int64_t i, int64_t j, int64_t k, uint32_t a) {
  uint32_t h = mix(0u * 0x9E3779B9u + 0x632BE5ABu);
  h = mix(h ^ uint32_t(i));
  h = mix(h + uint32_t(j));
  h = mix(h ^ uint32_t(k));
  h = mix(h + 0x85EBCA6Bu * (a + 1));
  return double(h) / 2147483648.0 - 1.0;
}
inline double H0(int c, double f) {
  double w = 3 * f * f - 2 * f * f * f;
  return c ? w : 1 - w;
}
inline double H1(int c, double f) { return c ? -f * f * (1 - f) : f * (1 - f) * (1 - f); }
inline double dH0(int c, double f) {
  double dw = 6 * f - 6 * f * f;
  return c ? dw : -dw;
}
inline double dH1(int c, double f) { return c ? 3 * f * f - 2 * f : (1 - f) * (1 - 3 * f); }
constexpr double K3 = 0.66666666666666663;  // the double nearest 2/3 (below it)

// noise(p + o) with the offset o applied to the cell index; also its gradient.
inline double noise3(V3 p, const int64_t* o = nullptr, V3* gradient = nullptr) {
  double fl[3] = {std::floor(p.x), std::floor(p.y), std::floor(p.z)};
  double f[3] = {p.x - fl[0], p.y - fl[1], p.z - fl[2]};
  int64_t base[3];
  for (int a = 0; a < 3; ++a) base[a] = int64_t(fl[a]) + (o ? o[a] : 0);
  double sum = 0, g[3] = {0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    int cc[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
    for (int a = 0; a < 3; ++a) {
      double ga = grad(base[0] + cc[0], base[1] + cc[1], base[2] + cc[2], uint32_t(a));
      double term = ga;
      for (int b = 0; b < 3; ++b) term *= (b == a) ? H1(cc[b], f[b]) : H0(cc[b], f[b]);
      sum += term;
      for (int d = 0; d < 3; ++d) {  // d/d f_d
        double t = ga;
        for (int b = 0; b < 3; ++b) {
          if (b == d)
            t *= (b == a) ? dH1(cc[b], f[b]) : dH0(cc[b], f[b]);
          else
            t *= (b == a) ? H1(cc[b], f[b]) : H0(cc[b], f[b]);
        }
        g[d] += t;
      }
    }
  }
  if (gradient) *gradient = V3{K3 * g[0], K3 * g[1], K3 * g[2]};
  return 0.5 + K3 * sum;
}
inline double noise1(double x) {
  double fl = std::floor(x), f = x - fl;
  int64_t i = int64_t(fl);
  return 0.5 + 2 * (grad(i, 0, 0, 0) * H1(0, f) + grad(i + 1, 0, 0, 0) * H1(1, f));
}
constexpr int64_t kOffsets[3][3] = {{1013, -3217, 577}, {-2311, 797, 4099}, {5519, 2207, -1327}};
inline V3 pnoise3(V3 p) { return {noise3(p, kOffsets[0]), noise3(p, kOffsets[1]), noise3(p, kOffsets[2])}; }

// ---- built-ins -------------------------------------------------------------------------------------
inline double smoothstep(double a, double b, double x) {
  if (x < a) return 0;
  if (x >= b) return 1;
  double w = (x - a) / (b - a);
  return w * w * (3 - 2 * w);
}
inline double clamp(double x, double a, double b) { return x < a ? a : (x > b ? b : x); }
inline double spline(double x, const std::vector<double>& k) {
  int n = int(k.size()), segs = n - 3;
  x = clamp(x, 0, 1) * segs;
  int j = std::min(int(std::floor(x)), segs - 1);
  double t = x - j;
  const double* p = &k[j];
  // 1/2 [1 t t^2 t^3] M [p0 p1 p2 p3]^T
  double c0 = 2 * p[1], c1 = -p[0] + p[2], c2 = 2 * p[0] - 5 * p[1] + 4 * p[2] - p[3],
         c3 = -p[0] + 3 * p[1] - 3 * p[2] + p[3];
  return 0.5 * (c0 + t * (c1 + t * (c2 + t * c3)));
}

struct Light {
  int type = 0;  // 0 ambient, 1 distant, 2 point
  RGB color{1, 1, 1};
  double intensity = 1;
  V3 dir, pos;
};
inline RGB ambient(const std::vector<Light>& ls) {
  RGB s{0, 0, 0};
  for (auto& l : ls)
    if (l.type == 0) s = s + l.color * l.intensity;
  return s;
}
template <class F>
void each_light(const std::vector<Light>& ls, V3 P, F f) {
  for (auto& l : ls) {
    if (l.type == 1) f(-l.dir, l.color * l.intensity);
    if (l.type == 2) {
      V3 L = l.pos - P;
      f(L, l.color * (l.intensity / dot(L, L)));
    }
  }
}
inline RGB diffuse(const std::vector<Light>& ls, V3 P, V3 N) {
  RGB s{0, 0, 0};
  each_light(ls, P, [&](V3 L, RGB Cl) { s = s + Cl * std::max(0.0, dot(unit(L), N)); });
  return s;
}
inline RGB specular(const std::vector<Light>& ls, V3 P, V3 N, V3 V, double rough) {
  RGB s{0, 0, 0};
  each_light(ls, P, [&](V3 L, RGB Cl) {
    V3 H = unit(unit(L) + V);
    s = s + Cl * std::pow(std::max(0.0, dot(N, H)), 1 / rough);
  });
  return s;
}

// ---- inputs ----------------------------------------------------------------------------------------
struct Inputs {
  V3 P, dPdu, dPdv, N, dNdu, dNdv, Ng, E;
  double s, dsdu, dsdv, t, dtdu, dtdv, du, dv, orientation;
  double M[3][4];  // shader_from_world
  RGB Cs{1, 1, 1};
  double Os = 1;
  std::vector<Light> lights;
  V3 xf(V3 p) const {
    return {M[0][0] * p.x + M[0][1] * p.y + M[0][2] * p.z + M[0][3],
            M[1][0] * p.x + M[1][1] * p.y + M[1][2] * p.z + M[1][3],
            M[2][0] * p.x + M[2][1] * p.y + M[2][2] * p.z + M[2][3]};
  }
  V3 xv(V3 p) const {
    return {M[0][0] * p.x + M[0][1] * p.y + M[0][2] * p.z, M[1][0] * p.x + M[1][1] * p.y + M[1][2] * p.z,
            M[2][0] * p.x + M[2][1] * p.y + M[2][2] * p.z};
  }
};
struct Out {
  RGB Ci;
  double Oi;
};

inline double num(const nlohmann::json& p, const char* k, double d) { return p.contains(k) ? p[k].get<double>() : d; }
inline RGB col(const nlohmann::json& p, const char* k, RGB d) {
  if (!p.contains(k)) return d;
  if (p[k].is_number()) {
    double g = p[k].get<double>();
    return {g, g, g};
  }
  return {p[k][0].get<double>(), p[k][1].get<double>(), p[k][2].get<double>()};
}
inline V3 faceforward(V3 N, V3 I, V3 Ng) { return dot(I, Ng) > 0 ? -N : N; }

// d/du of normalize(N) given dN/du.
inline V3 d_unit(V3 N, V3 dN) {
  double l = len(N);
  V3 n = N * (1 / l);
  return (dN - n * dot(n, dN)) * (1 / l);
}

inline Out shade(const std::string& name, const nlohmann::json& p, const Inputs& in) {
  const V3 I = in.P - in.E;
  const V3 V = -unit(I);
  const V3 Nf = faceforward(unit(in.N), I, in.Ng);
  const auto& L = in.lights;
  if (name == "screen") {
    double Ks = num(p, "Ks", .5), Kd = num(p, "Kd", .5), Ka = num(p, "Ka", .1), r = num(p, "roughness", .1),
           d = num(p, "density", .25), f = num(p, "frequency", 20);
    RGB sc = col(p, "specularcolor", {1, 1, 1});
    double a = in.s * f - std::floor(in.s * f), b = in.t * f - std::floor(in.t * f);
    double Oi = (a < d || b < d) ? 1.0 : 0.0;
    Oi *= in.Os;
    RGB Ci = (in.Cs * (ambient(L) * Ka + diffuse(L, in.P, Nf) * Kd) + sc * (specular(L, in.P, Nf, V, r) * Ks)) * Oi;
    return {Ci, Oi};
  }
  if (name == "wood") {
    double rs = num(p, "ringscale", 10), Ka = num(p, "Ka", .2), Kd = num(p, "Kd", .4), Ks = num(p, "Ks", .6),
           ro = num(p, "roughness", .1);
    RGB lw = col(p, "lightwood", {.3, .12, .03}), dw = col(p, "darkwood", {.05, .01, .005});
    V3 PP = in.xf(in.P);
    PP = PP + pnoise3(PP);
    double r = std::sqrt(PP.y * PP.y + PP.z * PP.z) * rs;
    r += std::abs(noise1(r));
    r -= std::floor(r);
    r = smoothstep(0, .8, r) - smoothstep(.83, 1, r);
    RGB Ci = lw * (1 - r) + dw * r;
    double Oi = in.Os;
    Ci = Ci * Oi * (ambient(L) * Ka + diffuse(L, in.P, Nf) * Kd) + specular(L, in.P, Nf, V, ro) * ((.3 * r + .7) * Ks);
    return {Ci, Oi};
  }
  if (name == "marble") {
    double Ks = num(p, "Ks", .4), Kd = num(p, "Kd", .6), Ka = num(p, "Ka", .1), ro = num(p, "roughness", .1),
           ts = num(p, "txtscale", 1);
    RGB sc = col(p, "specularcolor", {1, 1, 1});
    V3 PP = in.xf(in.P) * ts;
    V3 dPPu = in.xv(in.dPdu) * ts, dPPv = in.xv(in.dPdv) * ts;
    double ps = std::sqrt(len(cross(dPPu * in.du, dPPv * in.dv)));
    double sum = 0, scale = 1;
    int octaves = 0;
    while (scale > 2 * ps && octaves < 16) {
      sum += scale * noise3(PP * (1 / scale));
      scale *= 0.5;
      ++octaves;
    }
    if (octaves < 16 && scale > ps) sum += clamp(scale / ps - 1, 0, 1) * scale * noise3(PP * (1 / scale));
    double csp = clamp(4 * sum - 3, 0, 1);
    static const double knots[13][3] = {{.25, .25, .35}, {.25, .25, .35}, {.20, .20, .30}, {.20, .20, .30},
                                        {.20, .20, .30}, {.25, .25, .35}, {.25, .25, .35}, {.15, .15, .26},
                                        {.15, .15, .26}, {.10, .10, .20}, {.10, .10, .20}, {.25, .25, .35},
                                        {.10, .10, .20}};
    RGB Ci;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> k(13);
      for (int i = 0; i < 13; ++i) k[i] = knots[i][c];
      Ci[c] = spline(csp, k);
    }
    Ci = Ci * (ambient(L) * Ka + diffuse(L, in.P, Nf) * Kd);
    double Oi = in.Os;
    Ci = Ci * Oi + sc * (specular(L, in.P, Nf, V, ro) * Ks);
    return {Ci, Oi};
  }
  if (name == "eroded") {
    double Ks = num(p, "Ks", .4), Ka = num(p, "Ka", .1), Km = num(p, "Km", .3), ro = num(p, "roughness", .25);
    double M = 0, dMu = 0, dMv = 0;
    for (double size = 4; size <= 128; size *= 2) {
      V3 g;
      double n = noise3(in.P * size, nullptr, &g);
      double sgn = (0.5 - n) < 0 ? -1.0 : 1.0;
      M += 4 * std::abs(0.5 - n) / size;
      // d/du |0.5 - n| = -sgn * grad . (size dP/du)
      dMu += 4 / size * (-sgn) * dot(g, in.dPdu * size);
      dMv += 4 / size * (-sgn) * dot(g, in.dPdv * size);
    }
    double mag = M * M * M * Km, dmagu = 3 * M * M * dMu * Km, dmagv = 3 * M * M * dMv * Km;
    V3 n = unit(in.N), dnu = d_unit(in.N, in.dNdu), dnv = d_unit(in.N, in.dNdv);
    V3 dPu = in.dPdu - n * dmagu - dnu * mag, dPv = in.dPdv - n * dmagv - dnv * mag;
    V3 Nb = cross(dPu, dPv) * in.orientation;
    V3 Nf2 = faceforward(unit(Nb), I, in.Ng);
    double Oi = smoothstep(0.0001, 0.003, mag) * in.Os;
    RGB Ci = in.Cs * (ambient(L) * Ka + specular(L, in.P, Nf2, V, ro) * Ks) * Oi;
    return {Ci, Oi};
  }
  if (name == "bumpmap") {
    double Km = num(p, "Km", .02), f = num(p, "frequency", 8), Ka = num(p, "Ka", .1), Kd = num(p, "Kd", .6),
           Ks = num(p, "Ks", .4), ro = num(p, "roughness", .1);
    const double w = 2 * M_PI * f;
    double h = Km * std::sin(w * in.s) * std::sin(w * in.t);
    double dhs = Km * w * std::cos(w * in.s) * std::sin(w * in.t),
           dht = Km * w * std::sin(w * in.s) * std::cos(w * in.t);
    double dhu = dhs * in.dsdu + dht * in.dtdu, dhv = dhs * in.dsdv + dht * in.dtdv;
    V3 n = unit(in.N), dnu = d_unit(in.N, in.dNdu), dnv = d_unit(in.N, in.dNdv);
    V3 dPu = in.dPdu + n * dhu + dnu * h, dPv = in.dPdv + n * dhv + dnv * h;
    V3 Nb = cross(dPu, dPv) * in.orientation;
    V3 Nf2 = faceforward(unit(Nb), I, in.Ng);
    RGB Ci = (in.Cs * (ambient(L) * Ka + diffuse(L, in.P, Nf2) * Kd) + specular(L, in.P, Nf2, V, ro) * Ks) * in.Os;
    return {Ci, in.Os};
  }
  if (name == "plastic") {
    double Ka = num(p, "Ka", 1), Kd = num(p, "Kd", .5), Ks = num(p, "Ks", .5), ro = num(p, "roughness", .1);
    RGB sc = col(p, "specularcolor", {1, 1, 1});
    RGB Ci = (in.Cs * (ambient(L) * Ka + diffuse(L, in.P, Nf) * Kd) + sc * (specular(L, in.P, Nf, V, ro) * Ks)) * in.Os;
    return {Ci, in.Os};
  }
  if (name == "matte") {
    double Ka = num(p, "Ka", 1), Kd = num(p, "Kd", 1);
    RGB Ci = in.Cs * (ambient(L) * Ka + diffuse(L, in.P, Nf) * Kd) * in.Os;
    return {Ci, in.Os};
  }
  if (name == "checker") {
    double f = num(p, "frequency", 8);
    RGB c0 = col(p, "color0", {.9, .9, .85}), c1 = col(p, "color1", {.1, .1, .15});
    // (floor(f s) + floor(f t)) mod 2
    double fs = std::floor(f * in.s), ft = std::floor(f * in.t);
    double c = std::fmod(std::abs(fs + ft), 2.0);
    RGB Ci = (c0 * (1 - c) + c1 * c) * in.Os;
    return {Ci, in.Os};
  }
  if (name == "brushed") {
    double Ka = num(p, "Ka", .05), Kd = num(p, "Kd", .1), Ks = num(p, "Ks", .8), ax = num(p, "alpha_along", .08),
           ay = num(p, "alpha_across", .3);
    RGB sc = col(p, "specularcolor", {.95, .93, .88});
    V3 X = unit(in.dPdu - Nf * dot(Nf, in.dPdu));
    V3 Y = cross(Nf, X);
    RGB sum{0, 0, 0};
    each_light(L, in.P, [&](V3 Lv, RGB Cl) {
      V3 Ln = unit(Lv);
      double cl = std::max(0.0, dot(Nf, Ln));
      V3 h = Ln + V;
      double hn = std::max(dot(h, Nf), 1e-3);
      double e = (std::pow(dot(h, X) / ax, 2) + std::pow(dot(h, Y) / ay, 2)) / (hn * hn);
      double ward = dot(h, h) / (M_PI * ax * ay * std::pow(hn, 4)) * std::exp(-e);
      RGB brdf = in.Cs * (Kd / M_PI) + sc * (Ks * ward);
      sum = sum + Cl * brdf * cl;
    });
    RGB Ci = (sum + in.Cs * ambient(L) * Ka) * in.Os;
    return {Ci, in.Os};
  }
  throw std::runtime_error("reference: no shader " + name);
}

}  // namespace ref
