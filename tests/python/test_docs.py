# SPDX-License-Identifier: Apache-2.0
"""The worked example of docs/python.md runs (examples/python/dancer_slice.py) and makes
what it says: a two-panel picture that is not blank, .vdb frames and a valid USD stage; so
does every other Python block of that page, as written. And the module works from the
environment alone, as a fresh clone's set-up leaves it."""

import os
import re
import subprocess
import sys

import numpy as np
import pytest

import clay
from clay_support import SRC


def test_the_worked_example_runs(tmp_path):
    script = os.path.join(SRC, "examples", "python", "dancer_slice.py")
    done = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True,
                          text=True, cwd=tmp_path, timeout=600)
    assert done.returncode == 0, done.stderr
    assert "inside the surface" in done.stdout and "the head rises" in done.stdout
    assert "baked 7 frames" in done.stderr and "clay usd: wrote" in done.stderr
    import matplotlib.image
    picture = matplotlib.image.imread(tmp_path / "dancer-field-slice.png")[..., :3]
    height, width, _ = picture.shape
    left, right = picture[:, : width // 2], picture[:, width // 2:]
    for panel in (left, right):
        assert panel.std() > 0.1  # not blank
        assert len(np.unique(panel.reshape(-1, 3), axis=0)) > 50
    assert sorted(os.listdir(tmp_path / "frames")) == [f"dancer.{f:04d}.vdb" for f in range(7)]
    from pxr import Usd
    stage = Usd.Stage.Open(str(tmp_path / "dancer.usda"))
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (0, 6)


def test_the_module_works_from_the_environment_alone(tmp_path):
    """From another directory, with no PYTHONPATH and nothing of the checkout on sys.path,
    the environment's interpreter imports the installed package, with its stubs, and its
    bin directory has its tools (clay-usd, clay-farm, clay-plot)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "CLAY"))}
    code = ("import clay, os, sys; s = clay.load_model(sys.argv[1]); "
            "print(os.path.dirname(clay.__file__)); print(len(s.components))")
    done = subprocess.run([sys.executable, "-c", code, os.path.join(SRC, "examples",
                                                                   "dancer.model")],
                          capture_output=True, text=True, cwd=tmp_path, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    package, components = done.stdout.split()
    assert package.startswith(sys.prefix) and "site-packages" in package
    assert int(components) == 31
    for stub in ("_core.pyi", "commands.pyi", "py.typed"):
        assert os.path.exists(os.path.join(package, stub)), stub
    with open(os.path.join(package, "commands.pyi")) as f:
        stubs = f.read()
    assert "def bake(model:" in stubs and "max_voxels: int | None = None" in stubs
    with open(os.path.join(package, "_core.pyi")) as f:
        core = f.read()
    assert "class Scene" in core and "def field(self, points" in core
    for tool in ("clay-usd", "clay-farm", "clay-plot"):
        assert os.access(os.path.join(os.path.dirname(sys.executable), tool), os.X_OK), tool


@pytest.mark.parametrize("name", ["Scene", "Animation", "MotionCache", "load_model", "bake",
                                  "ScriptError", "Primitives"])
def test_everything_public_has_a_docstring(name):
    assert len(getattr(clay, name).__doc__ or "") > 40


def python_blocks(path):
    """The ```python blocks of a Markdown file: (line, code, reason it is not run or None).
    A block is left out only under a `<!-- not run here: REASON -->` line."""
    with open(path) as f:
        text = f.read()
    blocks = []
    for m in re.finditer(r"^```python\n(.*?)^```", text, re.S | re.M):
        before = text[: m.start()].rstrip("\n").splitlines()
        reason = None
        if before and before[-1].startswith("<!-- not run here:"):
            reason = before[-1][len("<!-- not run here:"):].rstrip(" ->").strip()
        blocks.append((text[: m.start()].count("\n") + 2, m.group(1), reason))
    return blocks


RUNNER = """
import json, sys
blocks = json.load(open(sys.argv[1]))
ns = {}
for line, code in blocks:
    exec(compile(code, "docs/python.md:%d" % line, "exec"), ns)
print("values", len(ns["values"]), "components", ns["components"].dtype)
print("frames", list(ns["jump"].frames)[-1], "cache", type(ns["cache"]).__name__)
"""


def test_every_python_block_of_the_python_page_runs(tmp_path):
    """docs/python.md's blocks, in order, in one interpreter, from a directory holding
    examples/ and out/ (as the page's paths assume): none raises, and they make what they say."""
    blocks = python_blocks(os.path.join(SRC, "docs", "python.md"))
    run = [(line, code) for line, code, reason in blocks if reason is None]
    left = [reason for _, _, reason in blocks if reason is not None]
    assert len(run) >= 4 and all(left), (len(run), left)
    os.symlink(os.path.join(SRC, "examples"), tmp_path / "examples")
    (tmp_path / "out").mkdir()
    import json
    (tmp_path / "blocks.json").write_text(json.dumps(run))
    done = subprocess.run([sys.executable, "-c", RUNNER, str(tmp_path / "blocks.json")],
                          capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "values 2 components int32" in done.stdout, done.stdout
    assert "frames 30 cache MotionCache" in done.stdout, done.stdout
    assert "out/broken.model 4 27" in done.stdout, done.stdout
    frames = sorted(os.listdir(tmp_path / "out" / "jump"))
    for f in range(8):
        assert f"dancer.{f:04d}.vdb" in frames and f"dancer.{f:04d}.ply" in frames, frames
    from pxr import Usd
    stage = Usd.Stage.Open(str(tmp_path / "out" / "jump" / "dancer.usda"))
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (0, 7)
