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
//     F_U(W) (the sum over all influencing unblendable components) is subtracted and Iso
//     added;
//   - the scene field is F_Wdef(P), and the component at P is W.
// Ties (equal fields, a set of measure zero) go to the lower component index, both for the
// winner and in the blending term's comparison, so exactly one of two tied components is
// counted there; that keeps the field continuous across contact planes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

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
};

/// F_C, C's undeformed field, and its gradient at a point, for one component C influencing
/// it.
struct ComponentTerm {
  int component = 0;
  double f = 0.0;
  Vec3 g = Vec3::Zero();  ///< Read only when the gradient is wanted.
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
/// winner's members. Precondition: component indices < blending.size().
template <bool WithGradient>
FieldSample combineTerms(const ComponentTerm* terms, size_t n, const BlendingGraph& blending,
                         double iso, BlendingRule rule, TermGroup* group = nullptr);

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
  /// Value, winning component and gradient at p.
  FieldSample sample(const Vec3& p) const;
  /// F_C(p) of every component influencing p, in component order (gradients left zero).
  std::vector<ComponentTerm> componentValues(const Vec3& p) const;
  /// The terms of the components that make the winner's value at p (TermGroup::members),
  /// in component order; empty where no component wins. What colours are weighted over.
  std::vector<ComponentTerm> winnerGroup(const Vec3& p) const;
  FieldOptions options() const { return options_; }

  double iso() const { return iso_; }
  size_t componentCount() const { return blending_.size(); }
  const BlendingGraph& blending() const { return blending_; }
  const UniformGrid& index() const { return index_; }

 private:
  template <bool WithGradient>
  FieldSample evaluate(const Vec3& p) const;
  /// Calls f(primitive, r², p - closest point) for every primitive whose area of influence
  /// holds p, in primitive order (hence grouped by component).
  template <class F>
  void forEachInfluence(const Vec3& p, F&& f) const;

  double iso_;
  FieldOptions options_;
  BlendingGraph blending_;
  std::vector<PackedPrimitive> prims_;
  UniformGrid index_;
};

}  // namespace clay
