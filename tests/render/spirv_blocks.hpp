// The members of a named block (a push-constant or uniform block) as a SPIR-V module declares
// them: names, byte offsets and array lengths, read from the debug names and decorations that
// glslang keeps. Enough for tests that compare the GLSL's layout with the C++ mirror's.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace reftest {

struct SpirvMember {
  std::string name;
  std::uint32_t offset = 0;
  std::uint32_t array_length = 0;  // 0: not an array
};

// The members of the struct type named `block`, in order; empty when the module has none.
std::vector<SpirvMember> spirv_block_members(std::span<const std::uint32_t> words, std::string_view block);

}  // namespace reftest
