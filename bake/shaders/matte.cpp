// Registers the matte shader and instantiates it for the library's number types.
#include "shaders/matte.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Matte, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo matte_info() { return make_shader_info<Matte>(); }

}  // namespace shaders
