// Registers the marble shader and instantiates it for the library's number types.
#include "shaders/marble.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Marble, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo marble_info() { return make_shader_info<Marble>(); }

}  // namespace shaders
