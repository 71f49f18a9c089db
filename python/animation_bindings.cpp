// SPDX-License-Identifier: Apache-2.0
// clay.Animation (an animation script run by Clay's engine, as `clay animate` runs it) and
// clay.MotionCache (a motion cache read back): frame sources whose .scene(t) is a clay.Scene.
#include <nanobind/stl/filesystem.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "anim/animation.h"
#include "anim/flesh_motion.h"
#include "anim/motion_cache.h"
#include "pipeline/anim_inputs.h"
#include "pipeline/frame_selection.h"
#include "core/error.h"
#include "python/bindings.h"

using namespace nanobind::literals;

namespace clay::python {
namespace {
namespace fs = std::filesystem;

/// A frame source behind a mutex: sources keep state between frames (the engine simulates
/// forward, a cache shares one file handle), and Python threads may share one object.
template <class Source>
class LockedSource {
 public:
  explicit LockedSource(std::unique_ptr<Source> source) : source_(std::move(source)) {}

  /// "frames A-B", for reprs.
  std::string framesText() const {
    const anim::FrameRange r = source_->frames();
    return "frames " + std::to_string(r.first) + "-" + std::to_string(r.last);
  }
  nb::object frames() const {
    const anim::FrameRange r = source_->frames();
    return nb::module_::import_("builtins").attr("range")(r.first, r.last + 1);
  }
  nb::object scene(int frame) {
    const anim::FrameRange r = source_->frames();
    if (!r.contains(frame)) {
      const std::string text = "frame " + std::to_string(frame) + " is outside frames " +
                               std::to_string(r.first) + "-" + std::to_string(r.last);
      throw nb::index_error(text.c_str());
    }
    std::shared_ptr<const Scene> scene;
    {
      nb::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      scene = std::make_shared<const Scene>(source_->sceneAt(frame));
    }
    return wrapScene(std::move(scene));
  }
  template <class F>
  auto locked(F&& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    return f(*source_);
  }

 private:
  std::unique_ptr<Source> source_;
  std::mutex mutex_;
};

using PyAnimation = LockedSource<anim::AnimationSource>;
using PyMotionCache = LockedSource<anim::MotionCache>;

// A --frames value from Python: None, "A-B", N, or (A, B).
std::string framesText(nb::handle frames) {
  if (frames.is_none()) return "";
  if (nb::isinstance<nb::str>(frames)) return nb::cast<std::string>(frames);
  if (nb::isinstance<nb::int_>(frames)) return std::to_string(nb::cast<long long>(frames));
  const auto pair = nb::cast<std::pair<long long, long long>>(frames);
  return std::to_string(pair.first) + "-" + std::to_string(pair.second);
}

std::unique_ptr<anim::AnimationSource> makeAnimation(nb::handle model, const fs::path& anim,
                           const std::vector<std::string>& sets, nb::dict knobs,
                           nb::handle frames) {
  pipeline::AnimInputs inputs;
  inputs.sets = sets;
  for (auto [name, value] : knobs) {
    inputs.knobs.push_back(nb::cast<std::string>(nb::str(name)) + "=" +
                           nb::cast<std::string>(nb::str(value)));
  }
  const pipeline::FrameSelection selection(framesText(frames));
  std::shared_ptr<const Scene> scene = sceneArgument(model);
  nb::gil_scoped_release nogil;
  std::optional<anim::FrameRange> range;
  if (selection.given()) range = selection.within(anim::kAnimationFrames);
  pipeline::overrideTexts(inputs);  // a malformed --knob, before any work
  return pipeline::openAnimation(*scene, anim.string(), inputs, range);
}

// The model a motion cache names in its header: as written (relative to the working
// directory), else relative to the cache's directory or one of its ancestors, since
// `clay animate` writes the model's path as it was given.
fs::path cacheModel(const fs::path& cache) {
  std::ifstream in(cache);
  std::string first;
  if (!in || !std::getline(in, first)) {
    throw IoError("cannot read motion cache " + cache.string());
  }
  const auto header = nlohmann::json::parse(first, nullptr, false);
  if (!header.is_object() || !header.contains("model") || !header["model"].is_string()) {
    throw IoError(cache.string() + ": the header names no model; give model=");
  }
  const fs::path named = header["model"].get<std::string>();
  std::error_code ec;
  if (named.is_absolute() || fs::exists(named, ec)) return named;
  for (fs::path dir = fs::absolute(cache, ec).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / named, ec)) return dir / named;
    if (dir == dir.root_path()) break;
  }
  throw IoError(cache.string() + ": its model " + named.string() +
                " is found neither as given nor beside the cache; give model=");
}

std::unique_ptr<anim::MotionCache> makeMotionCache(const fs::path& path, nb::handle model) {
  std::shared_ptr<const Scene> scene =
      model.is_none() ? sceneArgument(nb::cast(cacheModel(path))) : sceneArgument(model);
  nb::gil_scoped_release nogil;
  return std::make_unique<anim::MotionCache>(*scene, path.string());
}

nb::dict reportOf(const anim::AnimationFrameReport& r) {
  nb::dict d;
  d["frame"] = r.frame;
  d["coherence_moved"] = r.coherenceMoved;
  d["breached"] = r.breached;
  d["floor_lifted"] = r.floorLifted;
  d["kinetic_energy"] = r.kineticEnergy;
  d["changed"] = nb::cast(r.changed);
  return d;
}

nb::list samplesOf(const std::vector<anim::FleshSample>& samples) {
  static const char* const kOutcomes[] = {"kept", "starts inside", "no crossing",
                                          "other component", "suppressed"};
  nb::list out;
  for (const anim::FleshSample& s : samples) {
    nb::dict d;
    d["start"] = nb::make_tuple(s.start.x(), s.start.y(), s.start.z());
    d["end"] = nb::make_tuple(s.end.x(), s.end.y(), s.end.z());
    d["parent"] = s.parent;
    d["strand"] = s.strand;
    d["outcome"] = kOutcomes[static_cast<int>(s.outcome)];
    out.append(d);
  }
  return out;
}

constexpr const char* kModelDoc =
    "model: a clay.Scene from load_model, or the path of a modelling script.";

void bindAnimationClass(nb::module_& m) {
  nb::class_<PyAnimation>(m, "Animation",
                          "An animation script run by Clay's engine on a model, frame by "
                          "frame: the same frames, bit for bit, as `clay animate MODEL ANIM "
                          "--set ... --knob ...` writes.")
      .def("__init__",
           [](PyAnimation* self, nb::handle model, const fs::path& anim,
              const std::vector<std::string>& sets, nb::dict knobs, nb::handle frames) {
             new (self) PyAnimation(makeAnimation(model, anim, sets, knobs, frames));
           },
           "model"_a, "anim"_a, "sets"_a = std::vector<std::string>{}, "knobs"_a = nb::dict(),
           "frames"_a = nb::none(),
           nb::sig("def __init__(self, model: Scene | str | os.PathLike[str], "
                   "anim: str | os.PathLike[str], sets: collections.abc.Sequence[str] = [], "
                   "knobs: collections.abc.Mapping[str, float | str] = {}, "
                   "frames: str | int | tuple[int, int] | None = None) -> None"),
           (std::string(kModelDoc) +
            "\nanim: the animation script (.anim). sets: statements as --set takes them "
            "('damping 0.9'). knobs: {name: k} as --knob NAME=K. frames: the range to run, "
            "'A-B', N or (A, B), from 0 up (default: the script's). Raises the CLI's errors "
            "(clay.ScriptError, clay.UsageError, clay.IoError).")
               .c_str())
      .def_prop_ro("frames", &PyAnimation::frames, nb::sig("def frames(self) -> range"),
                   "The frames it produces, as a range.")
      .def("scene", &PyAnimation::scene, "frame"_a,
           "The scene at `frame` (GIL released while it simulates). Frames asked in "
           "increasing order cost one step each; an earlier frame restarts from the rest "
           "pose. Raises IndexError outside .frames.")
      .def_prop_ro("warnings",
                   [](PyAnimation& a) { return a.locked([](auto& s) { return s.warnings(); }); },
                   "Warnings of setting up (long connections, dropped flesh, ...).")
      .def_prop_ro("iso", [](PyAnimation& a) { return a.locked([](auto& s) { return s.iso(); }); })
      .def("__repr__", [](PyAnimation& a) {
        const auto flesh = a.locked([](auto& s) { return s.fleshCount(); });
        return "<clay.Animation: " + a.framesText() + ", " + std::to_string(flesh) +
               " flesh primitives>";
      })
      .def_prop_ro("flesh_count",
                   [](PyAnimation& a) { return a.locked([](auto& s) { return s.fleshCount(); }); },
                   "How many flesh primitives the animation adds.")
      .def("flesh_samples",
           [](PyAnimation& a) {
             return samplesOf(a.locked([](auto& s) { return s.fleshSamples(); }));
           },
           nb::sig("def flesh_samples(self) -> list[dict[str, typing.Any]]"),
           "Every sample of the flesh's generation at rest, kept or not (thesis 4.5, Figs "
           "4.2-4.3's top rows), in generation order: start and end (world; end is the "
           "isosurface crossing when kept), parent (the model's primitive index), strand "
           "(bool) and outcome: 'kept', 'starts inside', 'no crossing' (the thesis's "
           "crosses), 'other component', 'suppressed' (a strand's squares).")
      .def_prop_ro("last_report",
                   [](PyAnimation& a) {
                     return reportOf(a.locked([](auto& s) { return s.lastReport(); }));
                   },
                   nb::sig("def last_report(self) -> dict[str, typing.Any]"),
                   "What the last simulated frame did: frame, coherence_moved, breached, "
                   "floor_lifted, kinetic_energy, changed [(component, rank)].");
}

void bindMotionCacheClass(nb::module_& m) {
  nb::class_<PyMotionCache>(m, "MotionCache",
                            "A motion cache (docs/motion-cache.md) read back for a model, as "
                            "`clay bake --motion` reads it: every frame's world primitives.")
      .def("__init__",
           [](PyMotionCache* self, const fs::path& path, nb::handle model) {
             new (self) PyMotionCache(makeMotionCache(path, model));
           },
           "path"_a, "model"_a = nb::none(),
           nb::sig("def __init__(self, path: str | os.PathLike[str], "
                   "model: Scene | str | os.PathLike[str] | None = None) -> None"),
           (std::string("path: the cache (.jsonl). ") + kModelDoc +
            " Default: the model its header names, as written or relative to the cache's "
            "directory or an ancestor of it. Raises clay.ScriptError for a malformed line.")
               .c_str())
      .def_prop_ro("frames", &PyMotionCache::frames, nb::sig("def frames(self) -> range"),
                   "The frames it holds, as a range.")
      .def("scene", &PyMotionCache::scene, "frame"_a,
           "The scene at `frame`, read from its line. Raises IndexError outside .frames.")
      .def_prop_ro("model_name",
                   [](PyMotionCache& c) { return c.locked([](auto& s) { return s.modelName(); }); },
                   "The model its header names.")
      .def_prop_ro("iso", [](PyMotionCache& c) { return c.locked([](auto& s) { return s.iso(); }); })
      .def("__repr__", [](PyMotionCache& c) {
        const std::string path = c.locked([](auto& s) { return s.path(); });
        return "<clay.MotionCache '" + path + "': " + c.framesText() + ">";
      });
}

// The flesh's pair force (thesis 4.9.2, Fig 4.13) as the simulator applies it, for plots.
double lennardJones(double distance, double equilibrium, double b1, int n, int m, double cutoff) {
  if (!(distance >= 0.0) || !std::isfinite(distance) || !(equilibrium > 0.0) ||
      !std::isfinite(equilibrium)) {
    throw std::invalid_argument("lennard_jones_force: the distance must be finite and >= 0 and "
                                "the equilibrium distance finite and > 0");
  }
  if (!(n > m) || m < 1 || n > 64 || !(b1 >= 0.0) || !(cutoff > 1.0) || !std::isfinite(b1) ||
      !std::isfinite(cutoff)) {
    throw std::invalid_argument("lennard_jones_force: needs 64 >= n > m >= 1, b1 >= 0 and "
                                "cutoff > 1 "
                                "(as the script's `lennard_jones` statement)");
  }
  anim::PhysicsParameters p;
  p.ljB1 = b1;
  p.ljN = n;
  p.ljM = m;
  p.ljCutoff = cutoff;
  return anim::lennardJonesForce(Vec3::Zero(), Vec3(distance, 0, 0), equilibrium, p).x();
}

void bindLennardJones(nb::module_& m) {
  const anim::PhysicsParameters d;
  m.def("lennard_jones_force", &lennardJones, "distance"_a, "equilibrium"_a, "b1"_a = d.ljB1,
        "n"_a = d.ljN, "m"_a = d.ljM, "cutoff"_a = d.ljCutoff,
        "The Lennard-Jones force between two flesh primitives `distance` apart (world units) "
        "whose equilibrium distance is `equilibrium`, as the flesh simulator applies it "
        "(thesis 4.9.2, Fig 4.13; anim/flesh_motion.h): the component along the line from "
        "the first to the second, positive when it attracts, negative when it repels, 0 at "
        "the equilibrium and beyond cutoff * equilibrium. The defaults are the script's "
        "(`lennard_jones b1 B n N m M cutoff C`). Raises ValueError for parameters the "
        "script refuses.");
}

}  // namespace

void bindAnimation(nb::module_& m) {
  bindAnimationClass(m);
  bindMotionCacheClass(m);
  bindLennardJones(m);
}

}  // namespace clay::python
