// SPIR-V of the project's shaders, compiled from glsl/*.vert|frag at build time.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace glsl {

// The SPIR-V words of a shader variant ("mesh.vert", "texture_opaque.frag", ...). Throws
// std::out_of_range for an unknown name.
std::span<const std::uint32_t> spirv(std::string_view variant);

// The SPIR-V of the compute shaders that only tests run (library glsl_checks, not in the viewer):
// "lightfield_probe.comp", "svbrdf_ward_test.comp".
std::span<const std::uint32_t> check_spirv(std::string_view variant);

}  // namespace glsl
