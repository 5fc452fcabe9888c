#include "aa/provenance.hpp"

#include <bit>

namespace aa {

namespace {
void attribute(GroupWidths& w, GroupMask mask, double width) {
  if (mask == 0) {
    w.unattributed += width;
    return;
  }
  const double share = width / std::popcount(static_cast<unsigned>(mask));
  for (int g = 0; g < kGroupCount; ++g)
    if (mask & (1u << g)) w.width[g] += share;
}
}  // namespace

double GroupWidths::total() const {
  double t = unattributed;
  for (double v : width) t += v;
  return t;
}

GroupWidths width_by_group(const Affine& x) {
  GroupWidths w;
  for (int i = 0; i < x.size(); ++i) attribute(w, x.id(i).mask(), 2.0 * std::fabs(x.coef(i)));
  attribute(w, x.error_mask(), 2.0 * x.error());
  return w;
}

GroupWidths width_by_group(const Interval& x) {
  GroupWidths w;
  w.unattributed = x.width();
  return w;
}

double width_depending_on(const Affine& x, GroupMask groups) {
  double s = 0.0;
  for (int i = 0; i < x.size(); ++i)
    if (x.id(i).mask() & groups) s += 2.0 * std::fabs(x.coef(i));
  if (x.error_mask() & groups) s += 2.0 * x.error();
  return s;
}

bool depends_on(const Affine& x, GroupMask groups) { return (x.mask() & groups) != 0; }

std::string_view group_name(Group g) noexcept {
  switch (g) {
    case Group::Surface:
      return "Surface";
    case Group::Footprint:
      return "Footprint";
    case Group::View:
      return "View";
    case Group::Light:
      return "Light";
    case Group::Time:
      return "Time";
    case Group::Parameter:
      return "Parameter";
    default:
      return "User";
  }
}

}  // namespace aa
