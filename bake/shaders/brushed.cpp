// Registers the brushed shader and instantiates it for the library's number types.
#include "shaders/brushed.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Brushed, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo brushed_info() { return make_shader_info<Brushed>(); }

}  // namespace shaders
