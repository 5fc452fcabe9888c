// Registers the plastic shader and instantiates it for the library's number types.
#include "shaders/plastic.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Plastic, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo plastic_info() { return make_shader_info<Plastic>(); }

}  // namespace shaders
