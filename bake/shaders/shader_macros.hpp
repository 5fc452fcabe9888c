#pragma once
// extern-template / explicit-instantiation helpers for a shader struct's shade<S>.
#include "shading/number_types.hpp"

#define SHADEBAKE_SHADER_EXTERN_ONE(Sh, S) \
  extern template ::shading::Shaded<S> Sh::shade<S>(const ::shading::ShadingGlobals<S>&) const;
#define SHADEBAKE_SHADER_INSTANTIATE_ONE(Sh, S) \
  template ::shading::Shaded<S> Sh::shade<S>(const ::shading::ShadingGlobals<S>&) const;

// A shader's parameters, declared once as in its .sl parameter list: LIST(P) calls
// P(type, name, default) for each, in the .sl order. SHADEBAKE_PARAMETERS(LIST) declares the members
// with their defaults and the params(self, f) visitor that binds them by name (shader.hpp).
#define SHADEBAKE_PARAM_MEMBER(type, name, ...) type name = __VA_ARGS__;
#define SHADEBAKE_PARAM_VISIT(type, name, ...) f(#name, self.name);
#define SHADEBAKE_PARAMETERS(LIST)        \
  LIST(SHADEBAKE_PARAM_MEMBER)            \
  template <class Self, class F>          \
  static void params(Self& self, F&& f) { \
    LIST(SHADEBAKE_PARAM_VISIT)           \
  }
