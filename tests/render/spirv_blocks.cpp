#include "spirv_blocks.hpp"

#include <map>
#include <stdexcept>

namespace reftest {
namespace {

// Opcodes and the decoration of the SPIR-V specification used here.
constexpr std::uint32_t kOpName = 5, kOpMemberName = 6, kOpConstant = 43, kOpTypeArray = 28, kOpTypeStruct = 30,
                        kOpMemberDecorate = 72, kDecorationOffset = 35;

std::string literal_string(std::span<const std::uint32_t> words) {
  std::string s;
  for (std::uint32_t w : words)
    for (int b = 0; b < 4; ++b) {
      const char c = char((w >> (8 * b)) & 0xFFu);
      if (c == '\0') return s;
      s += c;
    }
  return s;
}

}  // namespace

std::vector<SpirvMember> spirv_block_members(std::span<const std::uint32_t> words, std::string_view block) {
  if (words.size() < 5 || words[0] != 0x07230203u) throw std::invalid_argument("not a SPIR-V module");
  std::map<std::uint32_t, std::string> names;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::string> member_names;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> offsets;
  std::map<std::uint32_t, std::vector<std::uint32_t>> structs;  // id -> member type ids
  std::map<std::uint32_t, std::uint32_t> array_length_id;       // array type id -> length constant id
  std::map<std::uint32_t, std::uint32_t> constants;             // id -> value (32-bit)
  for (std::size_t i = 5; i < words.size();) {
    const std::uint32_t count = words[i] >> 16, op = words[i] & 0xFFFFu;
    if (count == 0 || i + count > words.size()) throw std::invalid_argument("truncated SPIR-V");
    const std::span<const std::uint32_t> in = words.subspan(i + 1, count - 1);
    if (op == kOpName) names[in[0]] = literal_string(in.subspan(1));
    if (op == kOpMemberName) member_names[{in[0], in[1]}] = literal_string(in.subspan(2));
    if (op == kOpMemberDecorate && in[2] == kDecorationOffset) offsets[{in[0], in[1]}] = in[3];
    if (op == kOpTypeStruct) structs[in[0]].assign(in.begin() + 1, in.end());
    if (op == kOpTypeArray) array_length_id[in[0]] = in[2];
    if (op == kOpConstant && in.size() == 3) constants[in[1]] = in[2];
    i += count;
  }
  for (const auto& [id, name] : names) {
    if (name != block || !structs.count(id)) continue;
    std::vector<SpirvMember> out;
    const std::vector<std::uint32_t>& types = structs.at(id);
    for (std::uint32_t m = 0; m < types.size(); ++m) {
      SpirvMember member;
      member.name = member_names[{id, m}];
      member.offset = offsets[{id, m}];
      if (auto a = array_length_id.find(types[m]); a != array_length_id.end())
        member.array_length = constants[a->second];
      out.push_back(member);
    }
    return out;
  }
  return {};
}

}  // namespace reftest
