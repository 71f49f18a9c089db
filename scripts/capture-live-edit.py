#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The screen capture of docs/viewer.md's authoring loop: `clay view --watch` on a copy of the
Dancer, edited as a person would, a screenshot after each save is drawn.

  1. the Dancer as loaded;
  2. her head's top primitives grown (POV 5 -> 6.5): only the head's pieces are meshed again;
  3. a typo (`pont` for `point`): the error in the window, the picture kept;
  4. the typo repaired.

Run under a display:  xvfb-run -a python3 scripts/capture-live-edit.py OUT_DIR
(CLAY: the binary, default build/cli/clay). Writes OUT_DIR/live-edit.0001.png to .0004.png.
"""
import os
import queue
import subprocess
import sys
import tempfile
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLAY = os.environ.get("CLAY", os.path.join(ROOT, "build", "cli", "clay"))
HEAD = "  point (-1.5,6,0) POV 5 1.2\n  point (1.5,6,0) POV 5 1.2\n"


def main():
    out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(ROOT, "examples", "dancer.model")) as f:
        text = f.read()
    assert HEAD in text, "the Dancer's head is not as this script expects"
    grown = text.replace(HEAD, HEAD.replace("POV 5", "POV 6.5"))
    typo = grown.replace("  point (0,2,0) POV 5 1.2", "  pont (0,2,0) POV 5 1.2", 1)
    with tempfile.TemporaryDirectory() as tmp:
        model = os.path.join(tmp, "dancer.model")
        with open(model, "w") as f:
            f.write(text)
        # Run beside the model, so that the error names it as a person editing it would see.
        view = subprocess.Popen(
            [CLAY, "view", "dancer.model", "--watch", "--size", "800x560", "--keys", "i",
             "--screenshot", os.path.join(out, "live-edit.####.png"), "--screenshot-updates",
             "--exit-after-updates", "3"], stderr=subprocess.PIPE, text=True, cwd=tmp)
        lines = queue.Queue()
        threading.Thread(target=lambda: [lines.put(x) for x in view.stderr], daemon=True).start()

        def wait(shot):
            while f"live-edit.{shot:04d}.png" not in (line := lines.get(timeout=300)):
                print(line, end="", file=sys.stderr)
            print(line, end="", file=sys.stderr)

        wait(1)
        for shot, version in ((2, grown), (3, typo), (4, grown)):
            with open(model, "w") as f:
                f.write(version)
            wait(shot)
        view.wait(timeout=120)


if __name__ == "__main__":
    main()
