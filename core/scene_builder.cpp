// SPDX-License-Identifier: Apache-2.0
#include "core/scene_builder.h"

#include <fmt/format.h>

#include <map>

#include "core/error.h"
#include "core/model_parser.h"
#include "core/positioning.h"
#include "core/suggest.h"

namespace clay {
namespace {

class SceneBuilder {
 public:
  SceneBuilder(const ModelDef& model, const SourceText* source) : model_(model), source_(source) {}

  Scene run() {
    scene_.iso = model_.iso;
    scene_.contact = model_.contact;
    scene_.sourceFile = model_.file;
    std::map<std::string, SourceLocation> objectNames;
    objects_.resize(model_.objects.size());
    for (size_t o = 0; o < model_.objects.size(); ++o) {
      const ObjectDef& def = model_.objects[o];
      auto [it, fresh] = objectNames.emplace(def.name, def.location);
      if (!fresh) {
        fail(def.location,
             fmt::format("object '{}' is already defined at line {}", def.name, it->second.line));
      }
      buildObject(static_cast<int>(o));
    }
    positionScene(scene_);
    checkWorldPrimitives();
    for (size_t o = 0; o < model_.objects.size(); ++o) addBlending(static_cast<int>(o));
    scene_.validate();
    return std::move(scene_);
  }

 private:
  struct ObjectState {
    std::map<std::string, int> defIndex;
    std::vector<std::vector<int>> instances;  // per component definition
    std::vector<bool> isJoint;
    std::vector<SourceLocation> jointDeclared;
  };

  [[noreturn]] void fail(const SourceLocation& loc, const std::string& message) const {
    throw ScriptError(loc, message, source_ ? source_->lineText(loc.line) : std::string());
  }

  const ObjectDef& def(int o) const { return model_.objects[o]; }

  // Placement can push finite local positions out of range (1e308 + 1e308): report that at
  // the primitive, not as an unlocated model error later.
  void checkWorldPrimitives() const {
    for (size_t ci = 0; ci < scene_.components.size(); ++ci) {
      const SceneComponent& c = scene_.components[ci];
      const ComponentDef& cd = def(c.object).components[static_cast<size_t>(instanceDef_[ci])];
      for (std::uint32_t k = 0; k < c.primitiveCount; ++k) {
        const Primitive& p = scene_.primitives[c.firstPrimitive + k];
        if (!isFinite(p.center) || !isFinite(p.end)) {
          fail(cd.primitiveLocations[k],
               fmt::format("primitive {} of component '{}' lands at a world position out of "
                           "range; check the coordinates and displacements",
                           k + 1, c.name));
        }
      }
    }
  }

  int lookupDef(int o, const NameRef& ref) const {
    const ObjectState& st = objects_[o];
    auto it = st.defIndex.find(ref.name);
    if (it != st.defIndex.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& c : def(o).components) names.push_back(c.name);
    fail(ref.location, fmt::format("unknown component '{}' in object '{}'{}", abbreviate(ref.name),
                                   def(o).name, didYouMean(ref.name, names)));
  }

  int requireLink(int o, const NameRef& ref, std::string_view role) const {
    const int d = lookupDef(o, ref);
    const ObjectState& st = objects_[o];
    if (st.isJoint[d]) {
      fail(ref.location,
           fmt::format("'{}' is a joint (declared at line {}); {} takes links", ref.name,
                       st.jointDeclared[d].line, role));
    }
    return d;
  }

  void markJoint(int o, const NameRef& ref) {
    const int d = lookupDef(o, ref);
    ObjectState& st = objects_[o];
    if (!st.isJoint[d]) {
      st.isJoint[d] = true;
      st.jointDeclared[d] = ref.location;
    }
  }

  // "comp" -> all its instances; "comp#k" -> the k-th. Names may be qualified "Obj/comp".
  std::vector<int> resolveInstances(int o, const NameRef& ref, bool allowOtherObjects) const {
    std::string name = ref.name;
    int object = o;
    if (auto slash = name.find('/'); slash != std::string::npos) {
      if (!allowOtherObjects) {
        fail(ref.location, fmt::format("'{}': name a component of object '{}' here, without an "
                                       "object prefix",
                                       ref.name, def(o).name));
      }
      const std::string objName = name.substr(0, slash);
      object = -1;
      std::vector<std::string> objNames;
      for (size_t k = 0; k < model_.objects.size(); ++k) {
        objNames.push_back(model_.objects[k].name);
        if (model_.objects[k].name == objName) object = static_cast<int>(k);
      }
      if (object < 0) {
        fail(ref.location, fmt::format("unknown object '{}'{}", abbreviate(objName),
                                       didYouMean(objName, objNames)));
      }
      name = name.substr(slash + 1);
    }
    int instance = 0;  // 0: every instance
    if (auto hash = name.find('#'); hash != std::string::npos) {
      const std::string digits = name.substr(hash + 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
          digits.size() > 6 || digits[0] == '0') {
        fail(ref.location, fmt::format("expected an instance number 1, 2, ... after '#' in '{}'",
                                       abbreviate(ref.name)));
      }
      instance = std::stoi(digits);
      name = name.substr(0, hash);
    }
    const int d = lookupDef(object, NameRef{name, ref.location});
    const auto& inst = objects_[object].instances[d];
    if (instance == 0) return inst;
    if (static_cast<size_t>(instance) > inst.size()) {
      fail(ref.location, fmt::format("'{}' has {} instance{}, so '#{}' does not exist", name,
                                     inst.size(), inst.size() == 1 ? "" : "s", instance));
    }
    return {inst[static_cast<size_t>(instance - 1)]};
  }

  // An object's component instances, appearance-graph edges, anchor and positioning
  // order, checked step by step against its script.
  void buildObject(int o) {
    indexDefinitions(o);
    const Placements placements = countPlacements(o);
    SceneObject sceneObj;
    sceneObj.name = def(o).name;
    addInstances(o, placements, sceneObj);
    const std::vector<SourceLocation> edgeLocations = addEdges(o, placements, sceneObj);
    chooseAnchor(o, sceneObj);
    orderFromAnchor(o, edgeLocations, sceneObj);
    addSkins(o);
    scene_.objects.push_back(std::move(sceneObj));
  }

  // Component names, unique within the object, and which of them are joints.
  void indexDefinitions(int o) {
    const ObjectDef& obj = def(o);
    ObjectState& st = objects_[o];
    const size_t n = obj.components.size();
    st.isJoint.assign(n, false);
    st.jointDeclared.assign(n, SourceLocation{});
    st.instances.assign(n, {});
    for (size_t d = 0; d < n; ++d) {
      const ComponentDef& c = obj.components[d];
      auto [it, fresh] = st.defIndex.emplace(c.name, static_cast<int>(d));
      if (!fresh) {
        fail(c.location,
             fmt::format("component '{}' is already defined at line {}", c.name,
                         obj.components[static_cast<size_t>(it->second)].location.line));
      }
    }
    for (const auto& j : obj.singleJoints) markJoint(o, j);
    for (const auto& a : obj.articulations) markJoint(o, a.joint);
    for (const auto& a : obj.attachments) markJoint(o, a.joint);
  }

  // How many `between` lines place each joint, and which placement each line is.
  struct Placements {
    std::vector<int> betweenCount;    // per component definition
    std::vector<int> betweenOrdinal;  // per articulation: which instance of its joint
  };
  Placements countPlacements(int o) const {
    const ObjectDef& obj = def(o);
    Placements p;
    p.betweenCount.assign(obj.components.size(), 0);
    for (const auto& a : obj.articulations) {
      const int la = requireLink(o, a.linkA, "`between`");
      const int lb = requireLink(o, a.linkB, "`between`");
      if (la == lb) {
        fail(a.linkB.location,
             fmt::format("joint '{}' between '{}' and itself: `between` takes two different "
                         "links",
                         a.joint.name, a.linkA.name));
      }
      p.betweenOrdinal.push_back(p.betweenCount[static_cast<size_t>(lookupDef(o, a.joint))]++);
    }
    for (const auto& a : obj.attachments) {
      requireLink(o, a.link, "`attachedto`");
      const int j = lookupDef(o, a.joint);
      if (p.betweenCount[j] > 1) {
        fail(a.location,
             fmt::format("joint '{}' is placed by {} `between` lines, so `attachedto` cannot "
                         "tell which placement to attach to; attach to a joint placed once",
                         a.joint.name, p.betweenCount[j]));
      }
    }
    return p;
  }

  // One scene component per link, and per placement of a joint (Object/joint#k).
  void addInstances(int o, const Placements& placements, SceneObject& sceneObj) {
    const ObjectDef& obj = def(o);
    ObjectState& st = objects_[o];
    for (size_t d = 0; d < obj.components.size(); ++d) {
      const ComponentDef& c = obj.components[d];
      const int count = st.isJoint[d] ? std::max(1, placements.betweenCount[d]) : 1;
      for (int k = 0; k < count; ++k) {
        SceneComponent sc;
        sc.name = count == 1 ? fmt::format("{}/{}", obj.name, c.name)
                             : fmt::format("{}/{}#{}", obj.name, c.name, k + 1);
        sc.definition = c.name;
        sc.object = o;
        sc.joint = st.isJoint[d];
        sc.colour = c.colour ? *c.colour : obj.colour ? *obj.colour : Colour{};
        sc.rotation = c.rotation;
        const int index = scene_.addComponent(sc, c.primitives);
        instanceDef_.push_back(static_cast<int>(d));
        st.instances[d].push_back(index);
        sceneObj.components.push_back(index);
      }
    }
  }

  // The appearance graph's edges; returns where each was written.
  std::vector<SourceLocation> addEdges(int o, const Placements& placements,
                                       SceneObject& sceneObj) const {
    const ObjectDef& obj = def(o);
    const ObjectState& st = objects_[o];
    std::vector<SourceLocation> edgeLocations;
    auto instanceOf = [&](const NameRef& ref, int ordinal) {
      return st.instances[static_cast<size_t>(lookupDef(o, ref))][ordinal];
    };
    for (size_t i = 0; i < obj.articulations.size(); ++i) {
      const auto& a = obj.articulations[i];
      const int j = instanceOf(a.joint, placements.betweenOrdinal[i]);
      sceneObj.edges.push_back({j, instanceOf(a.linkA, 0), a.tA});
      sceneObj.edges.push_back({j, instanceOf(a.linkB, 0), a.tB});
      edgeLocations.push_back(a.linkA.location);
      edgeLocations.push_back(a.linkB.location);
    }
    for (const auto& a : obj.attachments) {
      sceneObj.edges.push_back({instanceOf(a.joint, 0), instanceOf(a.link, 0), a.t});
      edgeLocations.push_back(a.link.location);
    }
    return edgeLocations;
  }

  // The anchor: the `anchor` line's component, or the only component.
  void chooseAnchor(int o, SceneObject& sceneObj) const {
    const ObjectDef& obj = def(o);
    if (obj.anchor) {
      const auto inst = resolveInstances(o, obj.anchor->component, false);
      if (inst.size() != 1) {
        const std::string& anchorName = obj.anchor->component.name;
        fail(obj.anchor->component.location,
             fmt::format("'{}' has {} instances; anchor one of them ('{}#1' ... '{}#{}') or a "
                         "link",
                         anchorName, inst.size(), anchorName, anchorName, inst.size()));
      }
      sceneObj.anchor = inst[0];
      sceneObj.anchorTranslation = obj.anchor->t;
    } else if (sceneObj.components.size() == 1) {
      sceneObj.anchor = sceneObj.components[0];
    } else {
      fail(obj.location, fmt::format("object '{}' has {} components but no anchor: add "
                                     "`anchor COMPONENT (x,y,z)` before its `end`",
                                     obj.name, sceneObj.components.size()));
    }
  }

  // The positioning order (3.2.3): the graph must be a tree reaching every component.
  void orderFromAnchor(int o, const std::vector<SourceLocation>& edgeLocations,
                       SceneObject& sceneObj) const {
    const ObjectDef& obj = def(o);
    const ObjectState& st = objects_[o];
    const Traversal tr = traverseFromAnchor(sceneObj);
    if (!tr.cycleEdges.empty()) {
      const int e = tr.cycleEdges.front();
      const AppearanceEdge& edge = sceneObj.edges[e];
      fail(edgeLocations[e],
           fmt::format("this line closes a cycle in the appearance graph: '{}' and '{}' are "
                       "already connected; an appearance graph must be a tree",
                       scene_.components[edge.joint].name,
                       scene_.components[edge.link].name));
    }
    std::vector<bool> reached(scene_.components.size(), false);
    for (int c : tr.order) reached[c] = true;
    for (size_t d = 0; d < obj.components.size(); ++d) {
      for (int c : st.instances[d]) {
        if (!reached[c]) {
          fail(obj.components[d].location,
               fmt::format("component '{}' is not connected to the anchor '{}': add a `joint` "
                           "line that links it",
                           scene_.components[c].name,
                           scene_.components[sceneObj.anchor].name));
        }
      }
    }
    sceneObj.order = tr.order;
    sceneObj.parent = tr.parent;
    sceneObj.parentEdge = tr.parentEdge;
  }

  void addSkins(int o) {
    for (const auto& skin : def(o).skins) {
      SceneSkin s;
      s.object = o;
      s.radius = skin.radius;
      for (const auto& ref : skin.cover) {
        for (int c : resolveInstances(o, ref, false)) s.components.push_back(c);
      }
      scene_.skins.push_back(s);
    }
  }

  void addBlending(int o) {
    const ObjectDef& obj = def(o);
    const SceneObject& sceneObj = scene_.objects[o];
    for (const auto& e : sceneObj.edges) scene_.blending.addPair(e.joint, e.link);
    if (obj.blendAll) {
      for (int a : sceneObj.components) {
        for (int b : sceneObj.components) scene_.blending.addPair(a, b);
      }
    }
    for (const auto& bd : obj.blendables) {
      const auto as = resolveInstances(o, bd.a, true);
      const auto bs = resolveInstances(o, bd.b, true);
      for (int a : as) {
        for (int b : bs) {
          if (a == b) {
            fail(bd.b.location, fmt::format("a component always blends with itself: "
                                            "`blendable` takes two different components"));
          }
          scene_.blending.addPair(a, b);
        }
      }
    }
  }

  const ModelDef& model_;
  const SourceText* source_;
  Scene scene_;
  std::vector<ObjectState> objects_;
  std::vector<int> instanceDef_;  // per scene component: its ComponentDef's index
};

}  // namespace

Scene buildScene(const ModelDef& model, const SourceText* source) {
  return SceneBuilder(model, source).run();
}

Scene loadScene(const std::string& path) {
  const SourceText source = SourceText::fromFile(path);
  return buildScene(parseModel(source), &source);
}

}  // namespace clay
