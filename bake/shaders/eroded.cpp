// Registers the eroded shader and instantiates it for the library's number types.
#include "shaders/eroded.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Eroded, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo eroded_info() { return make_shader_info<Eroded>(); }

}  // namespace shaders
