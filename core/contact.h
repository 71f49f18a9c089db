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
#pragma once

#include <cstdint>

namespace clay {

enum class ContactRule : std::uint8_t {
  /// Thesis 3.3.2: subtract the sum of the unblendable components' fields.
  Sum,
  /// Subtract only the largest unblendable field: no cavities where three or more meet.
  Max,
};

struct ContactOptions {
  ContactRule rule = ContactRule::Sum;
  /// The range R of the rim blend in world units; 0 = none (the thesis's creased rims).
  double smooth = 0.0;

  bool operator==(const ContactOptions& o) const { return rule == o.rule && smooth == o.smooth; }
  bool operator!=(const ContactOptions& o) const { return !(*this == o); }
};

}  // namespace clay
