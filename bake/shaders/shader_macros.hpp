#pragma once
// extern-template / explicit-instantiation helpers for a shader struct's shade<S>.
#include "shading/number_types.hpp"

#define SHADEBAKE_SHADER_EXTERN_ONE(Sh, S) \
  extern template ::shading::Shaded<S> Sh::shade<S>(const ::shading::ShadingGlobals<S>&) const;
#define SHADEBAKE_SHADER_INSTANTIATE_ONE(Sh, S) \
  template ::shading::Shaded<S> Sh::shade<S>(const ::shading::ShadingGlobals<S>&) const;
