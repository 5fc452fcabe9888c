#pragma once
// Provenance: which input groups a symbol depends on, and how symbols are identified.
#include <array>
#include <cstdint>
#include <string_view>

namespace aa {

// Input groups. An input symbol is created with one group; every derived symbol carries the OR
// of the groups of the operands it came from. Values up to 15 are free for later products
// (a sampler that wants per-axis attribution may give u and v groups of their own, e.g. User0).
// clang-format off
// a table: kept as written
enum class Group : std::uint8_t {
  Surface = 0,    // surface position: s, t / u, v
  Footprint = 1,  // size of the sampled area: du, dv
  View = 2,       // view direction / eye position
  Light = 3,      // light direction / position
  Time = 4,
  Parameter = 5,  // a shader parameter varied over a range
  User0 = 6, User1 = 7, User2 = 8, User3 = 9, User4 = 10, User5 = 11,
  User6 = 12, User7 = 13, User8 = 14, User9 = 15,
};
// clang-format on
inline constexpr int kGroupCount = 16;

std::string_view group_name(Group g) noexcept;

// A set of groups, one bit per group.
using GroupMask = std::uint16_t;
constexpr GroupMask mask_of(Group g) noexcept { return static_cast<GroupMask>(1u << static_cast<unsigned>(g)); }

// Symbol id: 64 bits, unique within one AffineContext.
//   bits 63..17  serial number (creation order, so sorting by id sorts by age)
//   bit  16      1 for an input symbol (never condensed)
//   bits 15..0   group mask of the symbol
// Carrying the mask in the id means an operation never has to look a symbol up in its context.
class SymbolId {
 public:
  constexpr SymbolId() noexcept = default;
  constexpr explicit SymbolId(std::uint64_t bits) noexcept : bits_(bits) {}
  constexpr static SymbolId make(std::uint64_t serial, bool input, GroupMask mask) noexcept {
    return SymbolId((serial << 17) | (std::uint64_t{input} << 16) | mask);
  }
  constexpr std::uint64_t bits() const noexcept { return bits_; }
  constexpr std::uint64_t serial() const noexcept { return bits_ >> 17; }
  constexpr bool is_input() const noexcept { return (bits_ >> 16) & 1u; }
  constexpr GroupMask mask() const noexcept { return static_cast<GroupMask>(bits_ & 0xffffu); }
  friend constexpr auto operator<=>(SymbolId, SymbolId) noexcept = default;

 private:
  std::uint64_t bits_ = 0;
};

constexpr GroupMask mask_of_bits(std::uint64_t id_bits) noexcept { return static_cast<GroupMask>(id_bits & 0xffffu); }
constexpr bool is_input_bits(std::uint64_t id_bits) noexcept { return (id_bits >> 16) & 1u; }

}  // namespace aa
