# SPDX-License-Identifier: Apache-2.0
"""What the package's console scripts (``clay-usd``, ``clay-farm``) share: how an error
ends them. One rule for both, as the clay command line has it: a clay.Error prints its text
(prefixed with the program when it does not name one) and exits with its status; Ctrl-C
exits 130; anything else is a bug, said with its traceback, exit 70."""

from __future__ import annotations

import sys
import traceback
from collections.abc import Callable

from ._core import EXIT_STATUS
from .errors import Error


def run_guarded(program: str, body: Callable[[], int], *,
                say_interrupted: bool = False) -> int:
    """Runs ``body()`` and returns its exit status, or the status of the error that ended
    it, having said what went wrong on stderr as ``program`` ("clay usd", "clay farm").
    ``say_interrupted``: Ctrl-C also prints "PROGRAM: interrupted"."""
    try:
        return body()
    except Error as e:
        text = str(e)
        print(text if text.startswith("clay") else f"{program}: {text}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        if say_interrupted:
            print(f"{program}: interrupted", file=sys.stderr)
        return EXIT_STATUS["interrupted"]
    except Exception:  # a bug: say so, with where
        print(f"{program}: internal error:", file=sys.stderr)
        traceback.print_exc()
        return EXIT_STATUS["internal"]
