// SPDX-License-Identifier: Apache-2.0
// The scene field of the ABC model (thesis 3.3.2, READING-NOTES decision 4): each
// component's field deformed by its blendable and unblendable components, and the scene as
// the union of deformed components.
//
// At a point P, with F_C the undeformed field (sum of C's primitives) of every component C
// influencing P:
//   - the winner W is the component with the largest F_C; P is in M(W) when F_W > 0
//     (otherwise the field is 0 and no component wins);
//   - the blending term sums F_B over the influencing B in B(W) that beat every influencing
//     component unblendable with B;
//   - if F_W >= Iso and some influencing U in U(W) has F_U >= Iso, the collision term
//     F_U(W) (the sum over all influencing unblendable components; under `contact max` only
//     the largest of them, core/contact.h) is subtracted and Iso added;
//   - under `contact ... smooth R` the rim blend of core/rim_blend.h is added;
//   - the scene field is F_Wdef(P), and the component at P is W.
// Ties (equal fields, a set of measure zero) go to the lower component index, both for the
// winner and in the blending term's comparison, so exactly one of two tied components is
// counted there; that keeps the field continuous across contact planes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/contact.h"
#include "core/math.h"
#include "core/packed_primitive.h"
#include "core/potential.h"
#include "core/scene.h"
#include "core/spatial_index.h"

namespace clay {

enum class BlendingRule : std::uint8_t {
  /// Thesis 3.3.2: only blendable components that beat their unblendable ones count.
  Conditional,
  /// Fig 3.19's naive rule: every influencing blendable component counts. Kept to show
  /// the C0 discontinuity the conditional rule removes.
  Naive,
};

struct FieldOptions {
  BlendingRule rule = BlendingRule::Conditional;
};

struct FieldSample {
  double value = 0.0;            ///< F_Wdef(P); 0 outside every maximal influence area.
  int component = -1;            ///< W, or -1 when no component has a positive field at P.
  Vec3 gradient = Vec3::Zero();  ///< Analytic gradient of the winner's deformed field.
  /// The part of `value` the rim blend added (`contact ... smooth R`; 0 elsewhere).
  double rimBlend = 0.0;
};

/// F_C, C's undeformed field, and its gradient at a point, for one component C influencing
/// it.
struct ComponentTerm {
  int component = 0;
  double f = 0.0;
  Vec3 g = Vec3::Zero();  ///< Read only when the gradient is wanted.
  /// Under `contact ... smooth R` only: the gradient with each primitive's term tapered
  /// by (1 - r²/R²) / (1 - r_iso²/R²), which vanishes with its derivative at R (unlike g,
  /// whose derivative jumps there) and equals it at the primitive's radius in isolation.
  /// The rim blend measures its range and the crease's angle with it, so that they vary
  /// smoothly (core/rim_blend.h).
  Vec3 rimGradient = Vec3::Zero();
};

/// What combineTerms finds besides the scene field, for what is derived from it.
struct TermGroup {
  /// F_W plus the blending term, without the collision term: the field of the union of the
  /// objects. Its isosurface is the model's outer surface, without the contact surfaces
  /// inside it or the cavities where three or more objects meet (docs/decisions.md 43);
  /// 0 where no component wins.
  double unionValue = 0.0;
  /// Caller-provided, one entry per term (may be null): set to 1 for the terms that make
  /// the winner's value — the winner and the blendable components its blending term
  /// counts — and 0 for the others. Colours and velocities are weighted over these only,
  /// so they change crisply across a contact surface.
  std::uint8_t* members = nullptr;
};

/// The ABC combination above, from the undeformed fields of the n components that influence
/// a point, in increasing component order (n may be 0). The one place the rule lives: the
/// SceneField and the grid sampler (which sums F_C its own way) both call it. The gradient
/// is filled only when WithGradient; `group`, when given, receives the union value and the
/// winner's members. `contact` is the scene's contact rule (Scene::contact); under
/// `contact overlap` the winner is the painter's (core/contact.h) and there is no collision
/// term. Preconditions:
/// component indices < blending.size(); when contact.smooth > 0 the terms' g and
/// rimGradient are filled whatever WithGradient is (the rim blend's range is a distance).
template <bool WithGradient>
FieldSample combineTerms(const ComponentTerm* terms, size_t n, const BlendingGraph& blending,
                         double iso, BlendingRule rule, const ContactOptions& contact = {},
                         TermGroup* group = nullptr);

/// The colour at a point with these terms: the mean of the colours of the terms with
/// F_C > 0 (and, with `members`, members[k] set), weighted by F_C; a lone such component's
/// own colour exactly. nullopt where no term qualifies. `colours[c]` is component c's
/// linear RGB. The one colour rule of the Cd grid, meshes and renders.
std::optional<Vec3> blendColours(const ComponentTerm* terms, size_t n, const Vec3* colours,
                                 const std::uint8_t* members = nullptr);

/// Evaluates a scene's ABC field. Keeps its own copy of what it needs, so the scene may
/// change or go away afterwards. Thread-safe for concurrent queries.
class SceneField {
 public:
  /// Precondition: scene.validate() passes.
  explicit SceneField(const Scene& scene, FieldOptions options = {});

  /// The scene field at p (world coordinates).
  double value(const Vec3& p) const;
  /// Value, winning component and gradient at p. Where the rim blend acts the gradient is
  /// the central difference of value() (the blend's range depends on |grad F_C|).
  FieldSample sample(const Vec3& p) const;
  /// F_C(p) of every component influencing p, in component order (gradients left zero).
  std::vector<ComponentTerm> componentValues(const Vec3& p) const;
  /// Adds to each of the n terms' g the gradient of its component's field at p (world
  /// coordinates), and to rimGradient its tapered form, from the primitives influencing p.
  /// Precondition: terms in increasing component order.
  void addGradients(const Vec3& p, ComponentTerm* terms, size_t n) const;
  /// The terms of the components that make the winner's value at p (TermGroup::members),
  /// in component order; empty where no component wins. What colours are weighted over.
  std::vector<ComponentTerm> winnerGroup(const Vec3& p) const;
  FieldOptions options() const { return options_; }
  /// The scene's contact rule, as the field applies it.
  const ContactOptions& contact() const { return contact_; }

  double iso() const { return iso_; }
  size_t componentCount() const { return blending_.size(); }
  const BlendingGraph& blending() const { return blending_; }
  const UniformGrid& index() const { return index_; }

 private:
  template <bool WithGradient>
  FieldSample evaluate(const Vec3& p) const;
  /// The slope of primitive q's term in ComponentTerm::rimGradient at r².
  double rimTapered(const PackedPrimitive& q, double r2, double slope) const {
    return slope * (1.0 - r2 / q.radius2) * rimTaper_[static_cast<size_t>(&q - prims_.data())];
  }
  /// Calls f(primitive, r², p - closest point) for every primitive whose area of influence
  /// holds p, in primitive order (hence grouped by component).
  template <class F>
  void forEachInfluence(const Vec3& p, F&& f) const;

  double iso_;
  FieldOptions options_;
  ContactOptions contact_;
  BlendingGraph blending_;
  std::vector<PackedPrimitive> prims_;
  /// Per primitive, 1 / (1 - r_iso²/R²): the taper of ComponentTerm::rimGradient (empty
  /// without `contact ... smooth R`).
  std::vector<double> rimTaper_;
  UniformGrid index_;
};

}  // namespace clay
