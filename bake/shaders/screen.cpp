// Registers the screen shader and instantiates it for the library's number types.
#include "shaders/screen.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Screen, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo screen_info() { return make_shader_info<Screen>(); }

}  // namespace shaders
