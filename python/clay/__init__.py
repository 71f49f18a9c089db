# SPDX-License-Identifier: Apache-2.0
"""Clay for Python pipelines: skeleton-based implicit surfaces (the ABC model of Opalach,
1996) over the same C++ libraries as the ``clay`` command line.

- ``clay.load_model(path)`` -> ``clay.Scene``; ``Scene.field(points)`` evaluates the ABC
  field over an (N, 3) NumPy array in parallel without the GIL; ``Scene.components`` and
  ``Scene.primitives`` describe it.
- ``clay.Animation(model, anim, sets=[...], knobs={...})`` and ``clay.MotionCache(path)``:
  frame sources whose ``.scene(t)`` is a Scene; ``clay.lennard_jones_force(d, r)`` the
  flesh's pair force (Fig 4.13).
- ``clay.bake(...)``, ``clay.mesh(...)``, ... and ``clay.run(...)``: the command line's own
  commands, in-process, with its options as keyword arguments (clay.commands).
- ``clay.usd(...)`` / ``clay.stage.write_stage``: USD stages of baked frames (usd-core).
- Errors are ``clay.Error`` subclasses carrying the command line's messages (clay.errors).

See docs/python.md.
"""

import os as _os

# Commands load their plugins (OpenImageIO's for images, VTK's for view, slice and tet)
# from beside this package (io/plugin_library.h).
_os.environ.setdefault("CLAY_PLUGIN_DIR", _os.path.dirname(__file__))

# clay.blender runs in Blender's own Python, where this package has no compiled module
# clay._core (the package is on its sys.path, or its add-on zip is installed): importing clay
# there must not fail. Everything else needs the module, and says so when asked for. A
# module that is there but fails to load fails here, as it is.
import importlib.util as _util  # noqa: E402

_CORE_MISSING = _util.find_spec(__name__ + "._core") is None

if _CORE_MISSING:
    def __getattr__(name: str) -> object:
        if name.startswith("__"):
            raise AttributeError(name)
        raise AttributeError(f"clay.{name} needs clay's compiled module clay._core, which "
                             "this clay does not have (Blender's Python, or a source tree "
                             "not built); only clay.blender works without it")
else:
    from . import _core  # noqa: E402
    from .errors import (  # noqa: E402
        Error,
        InputError,
        InternalError,
        IoError,
        RefusedError,
        ScriptError,
        UsageError,
    )

    # (Private: nanobind's stubgen leaves _register_errors and __version__ out of _core.pyi.)
    _core._register_errors({c.__name__: c for c in (  # type: ignore[attr-defined]
        Error, InputError, ScriptError, UsageError, IoError, RefusedError, InternalError)})

    from . import commands as _commands  # noqa: E402
    from ._core import (  # noqa: E402
        Animation,
        Component,
        FramePattern,
        MotionCache,
        Primitives,
        ProgressLine,
        Scene,
        lennard_jones_force,
        load_model,
    )
    from .commands import run as run  # noqa: E402  (in __all__ through _command_names)
    from .commands import usd as usd  # noqa: E402

    # bake, mesh, info, field, ...: every subcommand (clay.slice too, though `import *` leaves
    # it out, as it would shadow the builtin).
    globals().update({name: getattr(_commands, name) for name in _commands._COMMANDS})
    _command_names = _commands.__all__

    __version__: str = _core.__version__  # type: ignore[attr-defined]

    __all__ = ["Animation", "Component", "Error", "FramePattern", "InputError", "InternalError",
               "IoError", "MotionCache", "Primitives", "ProgressLine", "RefusedError", "Scene",
               "ScriptError", "UsageError", "lennard_jones_force", "load_model", *_command_names]
