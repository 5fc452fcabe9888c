#include "flip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace reftest {
namespace {

constexpr double kPi = std::numbers::pi;

// The paper's parameters.
constexpr double kQc = 0.7;                 // exponent of the HyAB colour distance
constexpr double kPc = 0.4;                 // the remapping bends at pc * cmax ...
constexpr double kPt = 0.95;                // ... where it gives pt
constexpr double kFeatureWidthDeg = 0.082;  // w: the edge detector's peak-to-trough, in degrees
constexpr double kQf = 0.5;                 // exponent of the feature difference

// Contrast sensitivity of each opponent channel as a sum of Gaussians in the spatial domain:
// S(x) = sum_i a_i sqrt(pi / b_i) exp(-pi^2 x^2 / b_i), x in degrees of visual angle.
struct GaussianTerm {
  double a, b;
};
using Csf = std::array<GaussianTerm, 2>;
constexpr Csf kCsfAchromatic{{{1.0, 0.0047}, {0.0, 1e-5}}};
constexpr Csf kCsfRedGreen{{{1.0, 0.0053}, {0.0, 1e-5}}};
constexpr Csf kCsfBlueYellow{{{34.1, 0.04}, {13.5, 0.025}}};
constexpr double kLargestB = 0.04;  // the filters reach 3 standard deviations of the widest term

// Linear sRGB (D65) to CIE XYZ, the matrix of the reference implementation (in exact rational
// form); its inverse is computed from it.
constexpr double kRgbToXyz[3][3] = {{10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
                                    {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
                                    {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}};

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

Vec3 mul(const double m[3][3], Vec3 v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

struct Matrix3 {
  double m[3][3];
};

Matrix3 inverse(const double a[3][3]) {
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  Matrix3 r;
  r.m[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) / det;
  r.m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det;
  r.m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det;
  r.m[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) / det;
  r.m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det;
  r.m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det;
  r.m[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) / det;
  r.m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det;
  r.m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det;
  return r;
}

const Matrix3& xyz_to_rgb() {
  static const Matrix3 m = inverse(kRgbToXyz);
  return m;
}

// The reference white: XYZ of linear RGB (1, 1, 1).
const Vec3 kWhite = mul(kRgbToXyz, {1.0, 1.0, 1.0});

double srgb_decode(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }

// YCxCz (Zhang and Wandell's linearised CIELAB, used for filtering): Y = 116 Y/Yn - 16,
// Cx = 500 (X/Xn - Y/Yn), Cz = 200 (Y/Yn - Z/Zn).
Vec3 xyz_to_ycxcz(Vec3 c) {
  const double x = c.x / kWhite.x, y = c.y / kWhite.y, z = c.z / kWhite.z;
  return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxcz_to_xyz(Vec3 c) {
  const double y = (c.x + 16.0) / 116.0;
  return {(y + c.y / 500.0) * kWhite.x, y * kWhite.y, (y - c.z / 200.0) * kWhite.z};
}

Vec3 xyz_to_lab(Vec3 c) {
  constexpr double delta = 6.0 / 29.0;
  auto f = [](double t) { return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0; };
  const double fx = f(c.x / kWhite.x), fy = f(c.y / kWhite.y), fz = f(c.z / kWhite.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// The Hunt effect: colourfulness grows with luminance, so chroma is scaled by L* / 100.
Vec3 hunt(Vec3 lab) { return {lab.x, 0.01 * lab.x * lab.y, 0.01 * lab.x * lab.z}; }

// HyAB: city-block distance in lightness plus Euclidean distance in the chroma plane.
double hyab(Vec3 a, Vec3 b) { return std::abs(a.x - b.x) + std::hypot(a.y - b.y, a.z - b.z); }

Vec3 linear_rgb_to_hunt_lab(Vec3 rgb) { return hunt(xyz_to_lab(mul(kRgbToXyz, rgb))); }

// The largest colour distance between two colours of the gamut is between green and blue.
double cmax() {
  static const double c =
      std::pow(hyab(linear_rgb_to_hunt_lab({0.0, 1.0, 0.0}), linear_rgb_to_hunt_lab({0.0, 0.0, 1.0})), kQc);
  return c;
}

// Errors below pc * cmax take the lower pt of the range (they are the ones that matter), the
// rest share what is left up to 1.
double remap_color_error(double e) {
  const double knee = kPc * cmax();
  return e < knee ? e * kPt / knee : kPt + (e - knee) / (cmax() - knee) * (1.0 - kPt);
}

struct Plane {
  int width = 0, height = 0;
  std::vector<float> v;
  Plane(int w, int h) : width(w), height(h), v(std::size_t(w) * std::size_t(h), 0.0f) {}
  float& at(int x, int y) { return v[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  float at(int x, int y) const { return v[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// Weights for offsets -r..r.
using Kernel = std::vector<double>;

// sum_k w[k] in(x + k - r, y), edge pixels repeated beyond the border.
Plane filter_rows(const Plane& in, const Kernel& w) {
  const int r = int(w.size() / 2);
  Plane out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double s = 0.0;
      for (int k = -r; k <= r; ++k) s += w[std::size_t(k + r)] * in.at(std::clamp(x + k, 0, in.width - 1), y);
      out.at(x, y) = float(s);
    }
  return out;
}

Plane filter_columns(const Plane& in, const Kernel& w) {
  const int r = int(w.size() / 2);
  Plane out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double s = 0.0;
      for (int k = -r; k <= r; ++k) s += w[std::size_t(k + r)] * in.at(x, std::clamp(y + k, 0, in.height - 1));
      out.at(x, y) = float(s);
    }
  return out;
}

Plane separable(const Plane& in, const Kernel& along_x, const Kernel& along_y) {
  return filter_columns(filter_rows(in, along_x), along_y);
}

// The CSF filter of one channel, normalised to sum to 1 over its (2r+1)^2 footprint. Each term
// w_i g_i(x) g_i(y) (g_i(x) = exp(-pi^2 (x/ppd)^2 / b_i), w_i = a_i sqrt(pi / b_i)) is separable,
// so the filtered channel is sum_i c_i (normalised g_i (x) normalised g_i), with
// c_i = w_i G_i^2 / sum_j w_j G_j^2 and G_i = sum_x g_i(x): exactly the normalised 2-D filter.
Plane csf_filter(const Plane& in, const Csf& csf, double ppd, int radius) {
  std::vector<std::pair<double, Kernel>> terms;
  double total = 0.0;
  for (const GaussianTerm& t : csf) {
    if (t.a == 0.0) continue;
    Kernel g(std::size_t(2 * radius + 1));
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i) {
      const double x = i / ppd;
      g[std::size_t(i + radius)] = std::exp(-kPi * kPi * x * x / t.b);
      sum += g[std::size_t(i + radius)];
    }
    for (double& v : g) v /= sum;
    const double weight = t.a * std::sqrt(kPi / t.b) * sum * sum;
    total += weight;
    terms.emplace_back(weight, std::move(g));
  }
  Plane out(in.width, in.height);
  for (const auto& [weight, g] : terms) {
    const Plane f = separable(in, g, g);
    for (std::size_t i = 0; i < out.v.size(); ++i) out.v[i] += float(weight / total * f.v[i]);
  }
  return out;
}

// Normalises positive weights to sum to 1 and negative ones to sum to -1.
void balance(Kernel& k) {
  double pos = 0.0, neg = 0.0;
  for (double v : k) (v > 0.0 ? pos : neg) += std::abs(v);
  for (double& v : k) v /= v > 0.0 ? pos : (neg > 0.0 ? neg : 1.0);
}

struct FeatureKernels {
  Kernel gaussian, edge, point;  // g (sum 1), -x g and (x^2 / sigma^2 - 1) g (balanced)
};

FeatureKernels feature_kernels(double ppd) {
  const double sigma = 0.5 * kFeatureWidthDeg * ppd;  // in pixels
  const int radius = int(std::ceil(3.0 * sigma));
  FeatureKernels k;
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    const double x = i;
    const double g = std::exp(-x * x / (2.0 * sigma * sigma));
    k.gaussian.push_back(g);
    k.edge.push_back(-x * g);
    k.point.push_back((x * x / (sigma * sigma) - 1.0) * g);
    sum += g;
  }
  for (double& v : k.gaussian) v /= sum;
  balance(k.edge);
  balance(k.point);
  return k;
}

struct Features {
  Plane edge, point;  // magnitudes of the detectors' (x, y) responses
};

Features detect_features(const Plane& achromatic, const FeatureKernels& k) {
  const Plane ex = separable(achromatic, k.edge, k.gaussian), ey = separable(achromatic, k.gaussian, k.edge);
  const Plane px = separable(achromatic, k.point, k.gaussian), py = separable(achromatic, k.gaussian, k.point);
  Features f{Plane(achromatic.width, achromatic.height), Plane(achromatic.width, achromatic.height)};
  for (std::size_t i = 0; i < f.edge.v.size(); ++i) {
    f.edge.v[i] = float(std::hypot(double(ex.v[i]), double(ey.v[i])));
    f.point.v[i] = float(std::hypot(double(px.v[i]), double(py.v[i])));
  }
  return f;
}

struct Opponent {
  Plane y, cx, cz;
};

Opponent to_ycxcz(const Rgba8& img) {
  Opponent o{Plane(img.width, img.height), Plane(img.width, img.height), Plane(img.width, img.height)};
  for (std::size_t p = 0; p < o.y.v.size(); ++p) {
    const std::uint8_t* px = &img.pixels[4 * p];
    const Vec3 rgb{srgb_decode(px[0] / 255.0), srgb_decode(px[1] / 255.0), srgb_decode(px[2] / 255.0)};
    const Vec3 c = xyz_to_ycxcz(mul(kRgbToXyz, rgb));
    o.y.v[p] = float(c.x);
    o.cx.v[p] = float(c.y);
    o.cz.v[p] = float(c.z);
  }
  return o;
}

// Spatially filtered image in Hunt-adjusted CIELAB.
std::vector<Vec3> filtered_hunt_lab(const Opponent& o, double ppd) {
  const int radius = int(std::ceil(3.0 * std::sqrt(kLargestB / (2.0 * kPi * kPi)) * ppd));
  const Plane y = csf_filter(o.y, kCsfAchromatic, ppd, radius);
  const Plane cx = csf_filter(o.cx, kCsfRedGreen, ppd, radius);
  const Plane cz = csf_filter(o.cz, kCsfBlueYellow, ppd, radius);
  std::vector<Vec3> out(y.v.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    Vec3 rgb = mul(xyz_to_rgb().m, ycxcz_to_xyz({y.v[i], cx.v[i], cz.v[i]}));
    rgb = {std::clamp(rgb.x, 0.0, 1.0), std::clamp(rgb.y, 0.0, 1.0), std::clamp(rgb.z, 0.0, 1.0)};
    out[i] = linear_rgb_to_hunt_lab(rgb);
  }
  return out;
}

FlipMap make_map(int w, int h) { return FlipMap{w, h, std::vector<float>(std::size_t(w) * std::size_t(h), 0.0f)}; }

}  // namespace

double pixels_per_degree(double distance_m, double width_px, double width_m) {
  return distance_m * (width_px / width_m) * kPi / 180.0;
}

double default_pixels_per_degree() { return pixels_per_degree(0.7, 3840.0, 0.7); }

double FlipMap::mean(const std::vector<std::uint8_t>* mask) const {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    sum += values[i];
    ++n;
  }
  if (n == 0) throw std::invalid_argument("FlipMap::mean: no pixels");
  return sum / double(n);
}

FlipResult flip(const Rgba8& reference, const Rgba8& test, double ppd) {
  if (reference.width != test.width || reference.height != test.height)
    throw std::invalid_argument("flip: image sizes differ");
  if (reference.width <= 0 || reference.height <= 0) throw std::invalid_argument("flip: empty image");
  if (!(ppd > 0.0)) throw std::invalid_argument("flip: pixels per degree must be positive");
  const int w = reference.width, h = reference.height;
  const Opponent ref = to_ycxcz(reference), tst = to_ycxcz(test);

  FlipResult r{make_map(w, h), make_map(w, h), make_map(w, h), 0.0};
  const std::vector<Vec3> ref_lab = filtered_hunt_lab(ref, ppd), tst_lab = filtered_hunt_lab(tst, ppd);
  for (std::size_t i = 0; i < ref_lab.size(); ++i)
    r.color.values[i] = float(remap_color_error(std::pow(hyab(ref_lab[i], tst_lab[i]), kQc)));

  // Features on the unfiltered achromatic channel, normalised to [0, 1]: (Y + 16) / 116 = Y / Yn.
  auto achromatic = [](const Plane& y) {
    Plane a = y;
    for (float& v : a.v) v = float((double(v) + 16.0) / 116.0);
    return a;
  };
  const FeatureKernels k = feature_kernels(ppd);
  const Features fr = detect_features(achromatic(ref.y), k), ft = detect_features(achromatic(tst.y), k);
  double sum = 0.0;
  for (std::size_t i = 0; i < r.flip.values.size(); ++i) {
    const double d =
        std::max(std::abs(double(fr.edge.v[i]) - ft.edge.v[i]), std::abs(double(fr.point.v[i]) - ft.point.v[i]));
    const double feature = std::pow(d / std::sqrt(2.0), kQf);
    r.feature.values[i] = float(feature);
    r.flip.values[i] = float(std::pow(double(r.color.values[i]), 1.0 - feature));
    sum += r.flip.values[i];
  }
  r.mean = sum / double(r.flip.values.size());
  return r;
}

double mean_flip(const Rgba8& reference, const Rgba8& test, double ppd) { return flip(reference, test, ppd).mean; }

Rgba8 flip_heat_map(const FlipMap& map) {
  static constexpr double ramp[5][3] = {{0, 0, 4}, {87, 16, 110}, {188, 55, 84}, {249, 142, 9}, {252, 255, 164}};
  Rgba8 out{map.width, map.height, std::vector<std::uint8_t>(map.values.size() * 4, 255)};
  for (std::size_t p = 0; p < map.values.size(); ++p) {
    const double f = std::clamp(double(map.values[p]), 0.0, 1.0) * 4.0;
    const int i = std::min(int(f), 3);
    const double t = f - i;
    for (int c = 0; c < 3; ++c)
      out.pixels[4 * p + std::size_t(c)] = std::uint8_t(std::lround(ramp[i][c] + t * (ramp[i + 1][c] - ramp[i][c])));
  }
  return out;
}

}  // namespace reftest
