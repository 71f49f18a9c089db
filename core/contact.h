// SPDX-License-Identifier: Apache-2.0
// How unblendable components meet: the contact rule of a scene (`contact sum|max [smooth R]`
// in the modelling language, docs/modelling-language.md; the derivation is in
// docs/contact.md).
//
// - `sum` is thesis 3.3.2's collision term: inside a collision the winner W subtracts the
//   sum of every influencing unblendable component's field, F_Wdef = F_W + F_B - F_U + Iso.
//   Where three or more objects interpenetrate, no component reaches Iso near the junction
//   and the union has a cavity (F = -0.136 at the centre of examples/collision-three.model).
// - `max` subtracts only the largest of those fields, F_Wdef = F_W + F_B - max_U F_U + Iso:
//   for two components it is the thesis's rule, and since F_W >= F_U for every U wherever W
//   wins, the field is >= Iso wherever some component's undeformed field is: no cavities.
// - `smooth R` adds, around every exterior rim where two unblendable components meet, a
//   local blend of range R (world units) that makes the surface tangent-continuous there and
//   leaves the contact surface exact farther than R from the rim (core/rim_blend.h).
// - `overlap` is the older approach the thesis argues against (3.3, Fig 3.7; [Wyvi89,
//   Beie90]): no collision term, so unblendable objects are superimposed. F >= Iso is the
//   union of their volumes (the 3D view is the same as with `sum` for two objects), and
//   inside an overlap the later component in the script covers the earlier one: it is the
//   winner wherever its own blended field reaches Iso (the painter's winner, decision 72),
//   which is what a cross-section shows. There is no contact surface.
#pragma once

#include <cstdint>

namespace clay {

enum class ContactRule : std::uint8_t {
  /// Thesis 3.3.2: subtract the sum of the unblendable components' fields.
  Sum,
  /// Subtract only the largest unblendable field: no cavities where three or more meet.
  Max,
  /// No collision term: objects superimposed, the later one on top (Fig 3.7, left).
  Overlap,
};

/// The rule's word in the modelling language ("sum", "max", "overlap").
inline const char* contactRuleName(ContactRule r) {
  switch (r) {
    case ContactRule::Max: return "max";
    case ContactRule::Overlap: return "overlap";
    case ContactRule::Sum: break;
  }
  return "sum";
}

struct ContactOptions {
  ContactRule rule = ContactRule::Sum;
  /// The range R of the rim blend in world units; 0 = none (the thesis's creased rims).
  double smooth = 0.0;

  bool operator==(const ContactOptions& o) const { return rule == o.rule && smooth == o.smooth; }
  bool operator!=(const ContactOptions& o) const { return !(*this == o); }
};

}  // namespace clay
