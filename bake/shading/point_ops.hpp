#pragma once
// Temporary stand-in for aa's point-type helpers until the aa branch publishes them.
#include <algorithm>
#include <cmath>

namespace aa {
inline double sqr(double x) { return x * x; }
inline double recip(double x) { return 1.0 / x; }
inline double fract(double x) { return x - std::floor(x); }
inline double mod(double a, double b) { return a - b * std::floor(a / b); }
inline double step(double e, double x) { return x < e ? 0.0 : 1.0; }
inline double clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }
inline double smoothstep(double a, double b, double x) {
  if (x < a) return 0.0;
  if (x >= b) return 1.0;
  double w = (x - a) / (b - a);
  return w * w * (3.0 - 2.0 * w);
}
inline double mix(double a, double b, double t) { return (1.0 - t) * a + t * b; }
inline double select(bool c, double a, double b) { return c ? a : b; }
inline double lower(double x) { return x; }
inline double upper(double x) { return x; }
enum class Bool3 { False, True, Unknown };
}  // namespace aa
