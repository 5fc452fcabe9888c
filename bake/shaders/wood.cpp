// Registers the wood shader and instantiates it for the library's number types.
#include "shaders/wood.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Wood, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo wood_info() { return make_shader_info<Wood>(); }

}  // namespace shaders
