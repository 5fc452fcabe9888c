// SPIR-V of the project's shaders, compiled from glsl/*.vert|frag at build time.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace glsl {

// The SPIR-V words of a shader variant ("mesh.vert", "texture_opaque.frag", ...). Throws
// std::out_of_range for an unknown name.
std::span<const std::uint32_t> spirv(std::string_view variant);

}  // namespace glsl
