// Registers the checker shader and instantiates it for the library's number types.
#include "shaders/checker.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Checker, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo checker_info() { return make_shader_info<Checker>(); }

}  // namespace shaders
