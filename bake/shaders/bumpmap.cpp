// Registers the bumpmap shader and instantiates it for the library's number types.
#include "shaders/bumpmap.hpp"

#include <nlohmann/json.hpp>

namespace shaders {

#define SHADEBAKE_X(S) SHADEBAKE_SHADER_INSTANTIATE_ONE(Bumpmap, S)
SHADEBAKE_FOR_EACH_NUMBER_TYPE(SHADEBAKE_X)
#undef SHADEBAKE_X

ShaderInfo bumpmap_info() { return make_shader_info<Bumpmap>(); }

}  // namespace shaders
