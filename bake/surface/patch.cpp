// The patch shapes as Patch objects, instantiated for the library's number types.
#include "surface/patch.hpp"

#include <cmath>

namespace surface {

template <class Shape>
ShapePatch<Shape>::ShapePatch(const Shape& shape) : shape_(shape) {
  // dPdu x dPdv against N at the patch centre (constant sign over a regular patch).
  PatchPoint<double> c = evaluate(0.5, 0.5);
  double d = shading::dot(shading::cross(shading::Du(c.P), shading::Dv(c.P)), shading::value_of(c.N));
  orientation_ = d < 0.0 ? -1.0 : 1.0;
}

#define SHADEBAKE_X(S)                                                                    \
  template <class Shape>                                                                  \
  PatchPoint<S> ShapePatch<Shape>::eval(const S& u, const S& v, Derivatives need) const { \
    return evaluate(u, v, need);                                                          \
  }
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

template class ShapePatch<PlaneShape>;
template class ShapePatch<SphereShape>;
template class ShapePatch<CylinderShape>;
template class ShapePatch<TorusShape>;
template class ShapePatch<BezierShape>;

#define SHADEBAKE_X(S)                                                                                  \
  template PatchPoint<S> ShapePatch<PlaneShape>::evaluate<S>(const S&, const S&, Derivatives) const;    \
  template PatchPoint<S> ShapePatch<SphereShape>::evaluate<S>(const S&, const S&, Derivatives) const;   \
  template PatchPoint<S> ShapePatch<CylinderShape>::evaluate<S>(const S&, const S&, Derivatives) const; \
  template PatchPoint<S> ShapePatch<TorusShape>::evaluate<S>(const S&, const S&, Derivatives) const;    \
  template PatchPoint<S> ShapePatch<BezierShape>::evaluate<S>(const S&, const S&, Derivatives) const;
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

std::shared_ptr<const Patch> make_plane(double size_x, double size_z) {
  return std::make_shared<ShapePatch<PlaneShape>>(PlaneShape{size_x, size_z});
}
std::shared_ptr<const Patch> make_sphere(double radius) {
  return std::make_shared<ShapePatch<SphereShape>>(SphereShape{radius});
}
std::shared_ptr<const Patch> make_cylinder(double radius, double height) {
  return std::make_shared<ShapePatch<CylinderShape>>(CylinderShape{radius, height});
}
std::shared_ptr<const Patch> make_torus(double major, double minor) {
  return std::make_shared<ShapePatch<TorusShape>>(TorusShape{major, minor});
}
std::shared_ptr<const Patch> make_bezier(const std::array<std::array<Vec3<double>, 4>, 4>& cp, double flip) {
  return std::make_shared<ShapePatch<BezierShape>>(BezierShape(cp, flip));
}

}  // namespace surface
