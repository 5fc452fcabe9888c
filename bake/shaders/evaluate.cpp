// Compiles the evaluation entry point once for each library number type (a build check; the
// template is small and inline).
#include "shaders/evaluate.hpp"

namespace shaders {
#define SHADEBAKE_X(S)                                                                              \
  template Shaded<S> evaluate<S>(const Material&, const surface::TextureSurface&, surface::PieceId, \
                                 std::span<const shading::Light<S>>, const Vec3<double>&, const ShadeInput<S>&);
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X
}  // namespace shaders
