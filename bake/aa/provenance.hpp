#pragma once
// Provenance queries: which input groups a result's width comes from.
#include <array>

#include "aa/affine.hpp"
#include "aa/group.hpp"
#include "aa/interval.hpp"

namespace aa {

// Width (2 * |coefficient|) per group. Attribution rule:
//   * a term whose symbol mask holds k groups gives each of them 1/k of its width (an input
//     symbol has one group; a derived symbol the OR of its operands');
//   * the error term is attributed the same way by its mask (error_mask(): the groups of
//     everything folded into it: condensed symbols, rounding of coefficients, operand errors);
//   * a term or error term with an empty mask (rounding of constants) counts as unattributed.
// So the groups' widths plus `unattributed` add up to the affine width 2 * x.radius() (up to
// rounding); range() may be narrower than that where the form's interval bound cuts it.
struct GroupWidths {
  std::array<double, kGroupCount> width{};
  double unattributed = 0.0;
  double operator[](Group g) const { return width[static_cast<int>(g)]; }
  double total() const;
};

GroupWidths width_by_group(const Affine& x);
// An interval carries no provenance: all of its width is unattributed.
GroupWidths width_by_group(const Interval& x);

// Width (2 |coefficient|, error term included) of the terms whose mask meets `groups`: an upper
// bound on how much narrower x would get if the inputs of those groups were fixed.
double width_depending_on(const Affine& x, GroupMask groups);

// Whether any term (or the error term) of x depends on a group in `groups`.
bool depends_on(const Affine& x, GroupMask groups);

}  // namespace aa
