// SPDX-License-Identifier: Apache-2.0
// The frame's vocabulary and the command line's conventions as module attributes, so the
// pure-Python package (the farm, the USD author) takes them from the C++ that writes the
// files and the lines instead of re-typing them: file numbers, exit statuses, the progress
// line the farm follows, grid names, types and classes, metadata keys.
#include <nanobind/stl/string.h>

#include <csignal>

#include "cli/exit_codes.h"
#include "frames/vocabulary.h"
#include "io/stale_temporaries.h"
#include "pipeline/frame_numbering.h"
#include "pipeline/progress_line.h"
#include "python/bindings.h"

using namespace nanobind::literals;

namespace clay::python {
namespace {

nb::dict exitStatuses() {
  nb::dict d;
  d["ok"] = int(cli::kExitOk);
  d["input"] = int(cli::kExitInputError);
  d["usage"] = int(cli::kExitUsage);
  d["io"] = int(cli::kExitIoError);
  d["refused"] = int(cli::kExitResourceLimit);
  d["internal"] = int(cli::kExitInternal);
  d["interrupted"] = 128 + SIGINT;  // cli/interrupt.h: 128 + the signal
  return d;
}

nb::list grids() {
  nb::list out;
  for (const frames::GridSpec& g : frames::kGrids) {
    nb::dict d;
    d["name"] = g.name;
    d["value_type"] = g.valueType;
    d["grid_class"] = openvdb::GridBase::gridClassToString(g.gridClass);
    out.append(d);
  }
  return out;
}

nb::dict metadataKeys() {
  nb::dict d;
  d["frame"] = frames::kMetaFrame;
  d["isovalue"] = frames::kMetaIso;
  d["model"] = frames::kMetaModel;
  d["components"] = frames::kMetaComponents;
  d["blendable"] = frames::kMetaBlendable;
  d["fps"] = frames::kMetaFps;
  d["animation_frame"] = frames::kMetaAnimationFrame;
  d["field_isovalue"] = frames::kMetaFieldIso;
  d["creator"] = frames::kMetaCreator;
  return d;
}

}  // namespace

void bindVocabulary(nb::module_& m) {
  m.def("file_number", &pipeline::fileNumber, "animation_frame"_a, "frame_offset"_a,
        "The file number of an animation frame under a frame offset (animation_frame + "
        "frame_offset), as clay bake --frame-offset numbers files. Raises clay.UsageError "
        "when it does not fit a 32-bit int.");
  m.def("temporary_stem",
        [](nb::bytes name) {
          const std::string stem = io::temporaryStem(std::string(name.c_str(), name.size()));
          return nb::bytes(stem.data(), stem.size());
        },
        "name"_a,
        "The part of the file name `name` (bytes) that its temporaries "
        "`.NAME.clay-PID-XXXXXX` carry: the name, or its first bytes when the temporary's "
        "name would pass 255 bytes (io::temporaryStem; clay farm finds lost workers' "
        "temporaries by it).");
  m.attr("EXIT_STATUS") = exitStatuses();
  m.attr("FRAME_PROGRESS_PATTERN") = pipeline::kFrameLinePattern;
  m.attr("GRIDS") = grids();
  m.attr("METADATA_KEYS") = metadataKeys();
}

}  // namespace clay::python
