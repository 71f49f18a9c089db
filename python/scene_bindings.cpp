// SPDX-License-Identifier: Apache-2.0
// clay.Scene: a positioned scene (a model, or one frame of an animation or motion cache),
// its components and primitives as NumPy arrays, and its ABC field evaluated over NumPy
// arrays of points in parallel, without the GIL.
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>

#include "pipeline/scene_json.h"
#include "core/field.h"
#include "core/suggest.h"
#include "core/scene_builder.h"
#include "python/bindings.h"

using namespace nanobind::literals;

namespace clay::python {
namespace {

using PointsIn = nb::ndarray<const double, nb::shape<-1, 3>, nb::device::cpu>;
template <class T, int... Shape>
using ArrayOut = nb::ndarray<nb::numpy, T, nb::shape<Shape...>>;

/// A NumPy array over a new buffer of `count` T, owned by the array.
template <class T>
struct Buffer {
  explicit Buffer(size_t count) : data(new T[count]), owner(data, [](void* p) noexcept {
                                                          delete[] static_cast<T*>(p);
                                                        }) {}
  T* data;
  nb::capsule owner;
};

BlendingRule ruleNamed(const std::string& name) {
  if (name == "conditional") return BlendingRule::Conditional;
  if (name == "naive") return BlendingRule::Naive;
  throw nb::value_error(("blending '" + name + "': expected 'conditional' or 'naive'").c_str());
}

/// One component instance, as Python sees it.
struct ComponentInfo {
  int index;
  std::string name, definition, object;
  bool joint;
  std::array<double, 3> colour;
  std::uint32_t firstPrimitive, primitiveCount;
};

std::vector<ComponentInfo> componentsOf(const Scene& scene) {
  std::vector<ComponentInfo> out;
  for (size_t i = 0; i < scene.components.size(); ++i) {
    const SceneComponent& c = scene.components[i];
    const std::string object =
        c.object >= 0 && size_t(c.object) < scene.objects.size() ? scene.objects[c.object].name : "";
    out.push_back({int(i), c.name, c.definition, object, c.joint, {c.colour.r, c.colour.g, c.colour.b},
                   c.firstPrimitive, c.primitiveCount});
  }
  return out;
}

/// The world-space primitives of a scene as read-only NumPy arrays, one row per primitive.
struct Primitives {
  ArrayOut<const double, -1, 3> center, end;
  ArrayOut<const double, -1> radius, strength, blobbiness;
  ArrayOut<const bool, -1> segment;
  ArrayOut<const std::int32_t, -1> component;
  std::vector<std::string> potential;
};

Primitives primitivesOf(const Scene& scene) {
  const size_t n = scene.primitives.size();
  Buffer<double> centre(3 * n), end(3 * n), radius(n), strength(n), blobbiness(n);
  Buffer<bool> segment(n);
  Buffer<std::int32_t> component(n);
  Primitives out;
  for (size_t i = 0; i < n; ++i) {
    const Primitive& p = scene.primitives[i];
    for (int a = 0; a < 3; ++a) {
      centre.data[3 * i + a] = p.center[a];
      end.data[3 * i + a] = p.end[a];
    }
    radius.data[i] = p.radius();
    strength.data[i] = p.strength();
    blobbiness.data[i] = p.potential.blobbiness();
    segment.data[i] = p.generator == GeneratorKind::Segment;
    component.data[i] = scene.componentOfPrimitive(std::uint32_t(i));
    out.potential.emplace_back(potentialName(p.potential.kind()));
  }
  out.center = {centre.data, {n, 3}, centre.owner};
  out.end = {end.data, {n, 3}, end.owner};
  out.radius = {radius.data, {n}, radius.owner};
  out.strength = {strength.data, {n}, strength.owner};
  out.blobbiness = {blobbiness.data, {n}, blobbiness.owner};
  out.segment = {segment.data, {n}, segment.owner};
  out.component = {component.data, {n}, component.owner};
  return out;
}

/// A shared immutable scene and its fields, built on first use (one per blending rule).
class PyScene {
 public:
  explicit PyScene(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {}
  const Scene& scene() const { return *scene_; }
  const std::shared_ptr<const Scene>& shared() const { return scene_; }
  const Primitives& primitives() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!primitives_) primitives_ = std::make_unique<Primitives>(primitivesOf(*scene_));
    return *primitives_;
  }
  const SceneField& field(BlendingRule rule) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto& f = fields_[rule == BlendingRule::Naive ? 1 : 0];
    if (!f) f = std::make_unique<SceneField>(*scene_, FieldOptions{rule});
    return *f;
  }

 private:
  std::shared_ptr<const Scene> scene_;
  mutable std::mutex mutex_;
  mutable std::unique_ptr<SceneField> fields_[2];
  mutable std::unique_ptr<Primitives> primitives_;
};

nb::tuple evaluateField(const PyScene& self, PointsIn points, const std::string& blending);

// Scene.field: an (N, 3) float64 array is read in place (any strides); anything else NumPy
// reads as numbers (a list, a big-endian or integer array) is converted once, as a whole;
// a shape other than (N, 3) is a TypeError saying so.
nb::tuple evaluateFieldOf(const PyScene& self, nb::handle points, const std::string& blending) {
  PointsIn direct;
  if (nb::try_cast(points, direct, /*convert=*/false)) return evaluateField(self, direct, blending);
  nb::module_ np = nb::module_::import_("numpy");
  nb::object array;
  try {
    array = np.attr("ascontiguousarray")(points, "dtype"_a = "float64");
  } catch (const nb::python_error&) {
    throw nb::type_error("points: expected an (N, 3) array of numbers (world coordinates)");
  }
  const nb::tuple shape = nb::cast<nb::tuple>(array.attr("shape"));
  if (shape.size() != 2 || nb::cast<size_t>(shape[1]) != 3) {
    const std::string text = "points: expected an (N, 3) array of numbers (world coordinates), "
                             "got shape " + nb::cast<std::string>(nb::str(shape));
    throw nb::type_error(text.c_str());
  }
  return evaluateField(self, nb::cast<PointsIn>(array), blending);
}

nb::tuple evaluateField(const PyScene& self, PointsIn points, const std::string& blending) {
  const SceneField& field = self.field(ruleNamed(blending));
  const size_t n = points.shape(0);
  const double* p = points.data();
  const int64_t s0 = points.stride(0), s1 = points.stride(1);  // in elements: any layout
  Buffer<double> values(n), gradients(3 * n);
  Buffer<std::int32_t> components(n);
  std::atomic<size_t> firstBad{n};
  {
    nb::gil_scoped_release nogil;  // no Python object is touched in here
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 256), [&](const auto& range) {
      for (size_t i = range.begin(); i < range.end(); ++i) {
        const Vec3 q(p[i * s0], p[i * s0 + s1], p[i * s0 + 2 * s1]);
        if (!q.allFinite()) {
          size_t seen = firstBad.load();
          while (i < seen && !firstBad.compare_exchange_weak(seen, i)) {
          }
        }
        const FieldSample s = field.sample(q);
        values.data[i] = s.value;
        components.data[i] = s.component;
        for (int a = 0; a < 3; ++a) gradients.data[3 * i + a] = s.gradient[a];
      }
    });
  }
  if (const size_t bad = firstBad.load(); bad < n) {
    const std::string text = "points[" + std::to_string(bad) + "] is not finite";
    throw nb::value_error(text.c_str());
  }
  return nb::make_tuple(ArrayOut<double, -1>(values.data, {n}, values.owner),
                        ArrayOut<std::int32_t, -1>(components.data, {n}, components.owner),
                        ArrayOut<double, -1, 3>(gradients.data, {n, 3}, gradients.owner));
}

void bindPrimitives(nb::module_& m) {
  nb::class_<Primitives>(m, "Primitives",
                         "A scene's primitives in world space as read-only NumPy arrays, one "
                         "row per primitive, grouped by component (Scene.primitives).")
      .def_prop_ro("center", [](const Primitives& p) { return p.center; }, nb::rv_policy::automatic,
              "(P, 3) float64: the point generator, or the segment's first end.")
      .def_prop_ro("end", [](const Primitives& p) { return p.end; }, nb::rv_policy::automatic,
              "(P, 3) float64: the segment's second end; equals center for points.")
      .def_prop_ro("radius", [](const Primitives& p) { return p.radius; }, nb::rv_policy::automatic, "(P,) float64: R, the radius of influence.")
      .def_prop_ro("strength", [](const Primitives& p) { return p.strength; }, nb::rv_policy::automatic, "(P,) float64: the potential's strength.")
      .def_prop_ro("blobbiness", [](const Primitives& p) { return p.blobbiness; }, nb::rv_policy::automatic, "(P,) float64: Blinn's blobbiness.")
      .def_prop_ro("segment", [](const Primitives& p) { return p.segment; }, nb::rv_policy::automatic, "(P,) bool: True for segment generators.")
      .def_prop_ro("component", [](const Primitives& p) { return p.component; }, nb::rv_policy::automatic,
              "(P,) int32: the owning component's index in Scene.components.")
      .def_ro("potential", &Primitives::potential,
              "The potential of each primitive: 'pov', 'wyvill', 'nishimura' or 'blinn'.")
      .def("__len__", [](const Primitives& p) { return p.potential.size(); });
}

nb::object sceneJsonObject(const Scene& scene) {
  return nb::module_::import_("json").attr("loads")(pipeline::sceneJson(scene).dump());
}

nb::object loadModel(const std::filesystem::path& path) {
  std::shared_ptr<const Scene> scene;
  {
    nb::gil_scoped_release nogil;
    scene = std::make_shared<const Scene>(loadScene(path.string()));
  }
  return wrapScene(std::move(scene));
}

void bindComponent(nb::module_& m) {
  nb::class_<ComponentInfo>(m, "Component",
                            "One component instance of a scene: a link, or one placement of a "
                            "joint (`Obj/joint#2`).")
      .def_ro("index", &ComponentInfo::index, "Its index in Scene.components (as Scene.field gives).")
      .def_ro("name", &ComponentInfo::name, "'Object/component', or 'Object/joint#k'.")
      .def_ro("definition", &ComponentInfo::definition, "The component's name in the script.")
      .def_ro("object", &ComponentInfo::object, "The name of the object it belongs to.")
      .def_ro("joint", &ComponentInfo::joint, "True for a joint instance, False for a link.")
      .def_ro("colour", &ComponentInfo::colour, "Linear RGB in [0, 1].")
      .def_ro("first_primitive", &ComponentInfo::firstPrimitive,
              "Its primitives are Scene.primitives rows [first_primitive, first_primitive + "
              "primitive_count).")
      .def_ro("primitive_count", &ComponentInfo::primitiveCount)
      .def("__repr__", [](const ComponentInfo& c) {
        return "<clay.Component " + std::to_string(c.index) + " '" + c.name + "'>";
      });
}

}  // namespace

nb::object wrapScene(std::shared_ptr<const Scene> scene) {
  return nb::cast(new PyScene(std::move(scene)), nb::rv_policy::take_ownership);
}

std::shared_ptr<const Scene> sceneArgument(nb::handle model) {
  if (nb::isinstance<PyScene>(model)) return nb::cast<const PyScene&>(model).shared();
  const auto path = nb::cast<std::filesystem::path>(model);
  nb::gil_scoped_release nogil;
  return std::make_shared<const Scene>(loadScene(path.string()));
}

void bindScene(nb::module_& m) {
  bindComponent(m);
  bindPrimitives(m);
  nb::class_<PyScene>(m, "Scene",
                      "A scene in world space: a model as `clay.load_model` builds it, or one "
                      "frame of an Animation or MotionCache. Immutable; safe to share between "
                      "threads.")
      .def("field", &evaluateFieldOf, "points"_a, "blending"_a = "conditional",
           nb::sig("def field(self, points: numpy.typing.ArrayLike, blending: str = 'conditional') "
                   "-> tuple[numpy.typing.NDArray[numpy.float64], "
                   "numpy.typing.NDArray[numpy.int32], numpy.typing.NDArray[numpy.float64]]"),
           "The ABC scene field at points (world coordinates), exactly as `clay field` "
           "evaluates it.\n\n"
           "points: an (N, 3) float64 array, read in place whatever its strides (other dtypes "
           "are converted once, as a whole). blending: 'conditional' (thesis 3.3.2) or 'naive' "
           "(Fig 3.19).\n\n"
           "Returns (values (N,) float64, components (N,) int32: the winning component's index "
           "in Scene.components or -1 for none, gradients (N, 3) float64: the analytic gradient). "
           "Evaluated in parallel with the GIL released, so other Python threads run meanwhile. "
           "Raises ValueError for a non-finite point, TypeError (saying the shape) for points that "
           "are not (N, 3).")
      .def_prop_ro("iso", [](const PyScene& s) { return s.scene().iso; }, "The isovalue.")
      .def_prop_ro("source_file", [](const PyScene& s) { return s.scene().sourceFile; },
                   "The modelling script it came from ('' for frames of a cache).")
      .def_prop_ro("objects",
                   [](const PyScene& s) {
                     std::vector<std::string> names;
                     for (const auto& o : s.scene().objects) names.push_back(o.name);
                     return names;
                   },
                   "The objects' names, in script order.")
      .def_prop_ro("components", [](const PyScene& s) { return componentsOf(s.scene()); },
                   "Every component instance, in index order.")
      .def("component_index", [](const PyScene& s, const std::string& name) {
             const int i = s.scene().findComponent(name);
             if (i >= 0) return i;
             // An index of -1 would silently pick the last component: refuse, with a hint.
             const auto near = nearestName(name, s.scene().componentNames());
             const std::string text = "no component '" + abbreviate(name) + "'" +
                                      (near ? "; did you mean '" + *near + "'?" : "");
             throw nb::key_error(text.c_str());
           }, "name"_a, "The index of the component named `name` ('Obj/comp'). Raises "
           "KeyError, naming the nearest component, for a name the scene does not have.")
      .def_prop_ro("primitives", &PyScene::primitives, nb::rv_policy::reference_internal,
                   "The primitives in world space as NumPy arrays (clay.Primitives).")
      .def_prop_ro("blendable",
                   [](const PyScene& s) { return s.scene().blending.pairs(); },
                   "The blendable pairs of component indices (a < b); every other pair is "
                   "unblendable.")
      .def_prop_ro("bounds",
                   [](const PyScene& s) {
                     const Aabb box = s.scene().influenceBounds();
                     Buffer<double> b(6);
                     for (int a = 0; a < 3; ++a) b.data[a] = box.min[a], b.data[3 + a] = box.max[a];
                     return ArrayOut<double, 2, 3>(b.data, {2, 3}, b.owner);
                   },
                   nb::rv_policy::automatic,
                   "[[min x, y, z], [max x, y, z]]: the field is 0 outside this box.")
      .def("to_json", [](const PyScene& s) { return sceneJsonObject(s.scene()); },
           nb::sig("def to_json(self) -> dict[str, typing.Any]"),
           "The scene as `clay info --json` prints it (world space), parsed.")
      .def("__repr__", [](const PyScene& s) {
        const Scene& sc = s.scene();
        return "<clay.Scene '" + sc.sourceFile + "': " + std::to_string(sc.components.size()) +
               " components, " + std::to_string(sc.primitives.size()) + " primitives>";
      });
  m.def("load_model", &loadModel, "path"_a,
        nb::sig("def load_model(path: str | os.PathLike[str]) -> Scene"),
        "Reads, parses and positions a modelling script (.model) as `clay info` does. Raises "
        "clay.ScriptError (with path, line, column) for script errors and clay.IoError when "
        "the file cannot be read, with the CLI's messages.");
}

}  // namespace clay::python
