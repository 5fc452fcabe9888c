#pragma once
// Three-valued truth for comparisons of ranges (Kleene logic).
#include <cstdint>

#include "aa/group.hpp"

namespace aa {

// The result of comparing two Interval or Affine values over their whole ranges: certainly
// true, certainly false, or unknown (true for some values in the ranges, false for others).
// An unknown result from an Affine comparison remembers the groups of the compared difference,
// so select() can charge the join's width to them.
class Bool3 {
 public:
  enum class Value : std::uint8_t { False = 0, True = 1, Unknown = 2 };

  constexpr Bool3() noexcept = default;
  constexpr Bool3(bool b) noexcept : value_(b ? Value::True : Value::False) {}  // NOLINT: implicit
  constexpr Bool3(Value v, GroupMask mask = 0) noexcept : value_(v), mask_(v == Value::Unknown ? mask : 0) {}
  constexpr static Bool3 unknown(GroupMask mask = 0) noexcept { return Bool3(Value::Unknown, mask); }

  constexpr Value value() const noexcept { return value_; }
  constexpr bool is_true() const noexcept { return value_ == Value::True; }
  constexpr bool is_false() const noexcept { return value_ == Value::False; }
  constexpr bool is_unknown() const noexcept { return value_ == Value::Unknown; }
  constexpr GroupMask mask() const noexcept { return mask_; }

  friend constexpr bool operator==(Bool3 a, Bool3 b) noexcept { return a.value_ == b.value_; }

 private:
  Value value_ = Value::False;
  GroupMask mask_ = 0;  // only meaningful when unknown
};

constexpr Bool3 operator!(Bool3 a) noexcept {
  if (a.is_unknown()) return a;
  return Bool3(!a.is_true());
}
constexpr Bool3 operator&&(Bool3 a, Bool3 b) noexcept {
  if (a.is_false() || b.is_false()) return Bool3(false);
  if (a.is_true() && b.is_true()) return Bool3(true);
  return Bool3::unknown(static_cast<GroupMask>(a.mask() | b.mask()));
}
constexpr Bool3 operator||(Bool3 a, Bool3 b) noexcept {
  if (a.is_true() || b.is_true()) return Bool3(true);
  if (a.is_false() && b.is_false()) return Bool3(false);
  return Bool3::unknown(static_cast<GroupMask>(a.mask() | b.mask()));
}

// For generic code: the same names work on bool (point types) and Bool3.
constexpr bool certainly(bool b) noexcept { return b; }
constexpr bool possibly(bool b) noexcept { return b; }
constexpr bool certainly(Bool3 b) noexcept { return b.is_true(); }
constexpr bool possibly(Bool3 b) noexcept { return !b.is_false(); }

}  // namespace aa
