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

# clay.blender runs in Blender's own Python, which has no clay._core (the package is on its
# sys.path, or its add-on zip is installed): importing clay there must not fail. Everything
# else needs the module, and says so when asked for (__getattr__ below).
try:
    from . import _core  # noqa: E402
except ImportError as _error:
    _CORE_ERROR: ImportError | None = _error
else:
    _CORE_ERROR = None

if _CORE_ERROR is not None:
    def __getattr__(name: str) -> object:
        raise ImportError(f"clay.{name} needs clay's compiled module clay._core, which this "
                          f"Python cannot import ({_CORE_ERROR}); only clay.blender works "
                          "without it") from _CORE_ERROR
else:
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
