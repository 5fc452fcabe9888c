#pragma once
// Flags carried by every Interval and Affine and OR-ed through every operation, so the caller of
// a long computation can see whether anything degenerate happened on the way.
#include <cstdint>
#include <string>

namespace aa {

enum class Flag : std::uint8_t {
  // A divisor range contained 0, or the range reached a pole (tan, log at 0, pow with a negative
  // exponent at 0): the result is unbounded (the whole real line for a divisor containing 0).
  DivisionByZero = 1u << 0,
  // An argument range reached outside the function's domain (sqrt or log or pow below 0, ...): the
  // argument was clipped to the domain's closure first. This assumes the true argument lies in the
  // domain (a point evaluation would give NaN otherwise); affine over-approximation can trigger it
  // on arguments that are nonnegative in truth (e.g. sqrt(max(0, x)) where the range of max(0, x)
  // dips slightly below 0).
  DomainClipped = 1u << 1,
  // A bound or coefficient overflowed: the result is unbounded (the whole line for Affine).
  Overflow = 1u << 2,
  // A NaN or infinite value entered as input (a constant, a bound, an input symbol).
  NonFiniteInput = 1u << 3,
  // A discontinuous function (floor, ceil, fract, mod, step, select with an unknown condition,
  // ...) had a range that crossed a discontinuity: the result is the join of the sides.
  Discontinuity = 1u << 4,
};

class Flags {
 public:
  constexpr Flags() noexcept = default;
  constexpr Flags(Flag f) noexcept : bits_(static_cast<std::uint8_t>(f)) {}  // NOLINT: implicit
  constexpr static Flags from_bits(std::uint8_t bits) noexcept {
    Flags f;
    f.bits_ = bits;
    return f;
  }
  constexpr std::uint8_t bits() const noexcept { return bits_; }
  constexpr bool any() const noexcept { return bits_ != 0; }
  constexpr bool none() const noexcept { return bits_ == 0; }
  constexpr bool has(Flag f) const noexcept { return (bits_ & static_cast<std::uint8_t>(f)) != 0; }
  constexpr Flags& operator|=(Flags o) noexcept {
    bits_ |= o.bits_;
    return *this;
  }
  friend constexpr Flags operator|(Flags a, Flags b) noexcept { return from_bits(a.bits_ | b.bits_); }
  friend constexpr bool operator==(Flags a, Flags b) noexcept = default;

 private:
  std::uint8_t bits_ = 0;
};

constexpr Flags operator|(Flag a, Flag b) noexcept { return Flags(a) | Flags(b); }

// "DivisionByZero|DomainClipped", or "none".
std::string to_string(Flags f);

}  // namespace aa
