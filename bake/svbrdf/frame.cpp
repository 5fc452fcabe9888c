#include "svbrdf/frame.hpp"

#include <stdexcept>

namespace svbrdf {

TexelFrame TexelFrame::from_normal_tangent(const Vec3& normal, const Vec3& dp_ds) {
  double nn = normal.norm();
  if (!(nn > 0.0) || !std::isfinite(nn)) throw std::invalid_argument("texel frame: the normal is zero or not finite");
  TexelFrame f;
  f.n_ = normal / nn;
  Vec3 t = dp_ds - dp_ds.dot(f.n_) * f.n_;
  double tn = t.norm();
  if (!(tn > 1e-12 * std::max(1.0, dp_ds.norm())) || !std::isfinite(tn))
    throw std::invalid_argument("texel frame: dP/ds is zero or parallel to the normal");
  f.t_ = t / tn;
  f.b_ = f.n_.cross(f.t_);
  return f;
}

}  // namespace svbrdf
