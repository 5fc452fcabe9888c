// Vectors of symbol-free affine forms (a plane's normal, a distant light's direction): each
// component is a number with a private error (x0 + err e, e used by no other form), which is
// exactly an interval. Their dot products and normalisation in interval arithmetic are as tight
// as on the forms and cost a tenth of the operations (measured: the operation-level normalize of
// such a vector took about 3000 instructions, a dot product about 1000).
#include "shading/vec.hpp"

namespace shading {

namespace {

Vec3<aa::Interval> ranges(const Vec3<aa::Affine>& v) { return {v.x.range(), v.y.range(), v.z.range()}; }

}  // namespace

bool symbol_free(const Vec3<aa::Affine>& v) {
  return v.x.size() == 0 && v.y.size() == 0 && v.z.size() == 0 && !v.x.is_entire() && !v.y.is_entire() &&
         !v.z.is_entire();
}

aa::Affine dot_symbol_free(const Vec3<aa::Affine>& a, const Vec3<aa::Affine>& b) {
  const Vec3<aa::Interval> ia = ranges(a), ib = ranges(b);
  // A vector dotted with itself: each component's square, never below 0.
  const aa::Interval d = &a == &b ? sqr(ia.x) + sqr(ia.y) + sqr(ia.z) : dot(ia, ib);
  return aa::Affine::from_interval(d);
}

Vec3<aa::Affine> normalize_symbol_free(const Vec3<aa::Affine>& v) {
  const Vec3<aa::Interval> n = normalize(ranges(v));  // each component within [-1, 1]
  return {aa::Affine::from_interval(n.x), aa::Affine::from_interval(n.y), aa::Affine::from_interval(n.z)};
}

}  // namespace shading
