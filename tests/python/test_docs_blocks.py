# SPDX-License-Identifier: Apache-2.0
"""Every fenced block of README.md, docs/*.md and docs/benchmarks/*.md is what its tag says,
and runs as written (issue 25 item 8). One test a page; its blocks in order, in one
temporary directory laid out like the checkout (a copy of examples/, .venv the environment
running the tests, an empty docs/figures/ for the outputs the figure recipes write there),
with clay (CLAY) first on PATH and then the environment's bin (clay-usd, clay-farm, dask):

- ```sh: bash -euo pipefail; ```python: the environment's interpreter (docs/python.md's
  are run in one interpreter by test_docs.py instead);
- ```anim and ```model: an animation or modelling script, animated by `clay animate` on the
  example model holding its object (`clay info` for a model);
- ```json: each line JSON; a motion cache (a header naming its model) is baked;
- ```text: a synopsis, grammar or output, not run; every `--option` of a `clay SUB` line
  in it (and in a block not run) is one `clay SUB --help` lists. Under a
  `<!-- output of: COMMAND -->` line it is what COMMAND (bash, in that directory) prints:
  its lines are a run of the lines of COMMAND's stdout and stderr together, trailing
  blanks aside.

A block is left out only under a `<!-- not run here: REASON -->` line. An untagged block
fails. A failure names the page, the block's first line, the block and the error."""

import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import clay_support
import pytest

KINDS = ("sh", "python", "anim", "model", "json", "text")
NOT_RUN = "<!-- not run here:"
OUTPUT_OF = "<!-- output of:"
#: Absolute: the blocks run in another directory.
CLAY = os.path.abspath(clay_support.CLAY)
SRC = os.path.abspath(clay_support.SRC)


def blocks(path):
    """The fenced blocks of a Markdown file: (line of the fence, tag, code, reason it is
    not run or None, command it is the output of or None)."""
    with open(path) as f:
        text = f.read()
    found = []
    for m in re.finditer(r"^```([^\n`]*)\n(.*?)^```[ \t]*$", text, re.S | re.M):
        before = text[: m.start()].rstrip("\n").splitlines()
        reason = output = None
        if before and before[-1].startswith(NOT_RUN):
            reason = before[-1][len(NOT_RUN):].rstrip(" ->").strip() or "(no reason)"
        if before and before[-1].startswith(OUTPUT_OF):
            output = before[-1][len(OUTPUT_OF):].rstrip(" ->").strip()
        found.append((text[: m.start()].count("\n") + 1, m.group(1).strip(), m.group(2),
                      reason, output))
    fences = sum(1 for line in text.splitlines() if line.lstrip().startswith("```"))
    assert fences == 2 * len(found), f"{path}: a fence this test does not read"
    return found


PAGES = ["README.md"] + sorted(
    os.path.relpath(p, SRC) for pattern in ("*.md", os.path.join("benchmarks", "*.md"))
    for p in glob.glob(os.path.join(SRC, "docs", pattern)))
PAGES = [p for p in PAGES if blocks(os.path.join(SRC, p))]

CLAY_LINE = re.compile(r"^\s*(?:xvfb-run -a\s+)?clay(?: ((?:farm )?[a-z]+)(?=\s|$))?")


def synopsis_options(code):
    """(subcommand, option, line offset) for each --option of the `clay SUB ...` lines of a
    block and of the indented lines continuing them (up to the next line starting with
    clay)."""
    sub, found = None, []
    for n, line in enumerate(code.splitlines()):
        m = CLAY_LINE.match(line)
        if m:  # `clay --version`, `clay SUBCOMMAND`: no subcommand's options
            sub, line = m.group(1), line[m.end():]
        elif not line[:1].isspace():
            sub = None
        if sub:
            found += [(sub, o, n) for o in re.findall(r"(?<![\w-])--[a-z][a-z-]*", line)]
    return found


class Page:
    """Runs a page's blocks; failures are collected as messages."""

    def __init__(self, name, path, tmp, skip_python=False):
        self.name, self.path, self.skip_python = name, path, skip_python
        self.work = os.path.join(tmp, "checkout")
        self.scratch = os.path.join(tmp, "blocks")
        bin_dir = os.path.join(tmp, "bin")
        for d in (self.scratch, bin_dir, os.path.join(self.work, "docs", "figures")):
            os.makedirs(d)
        shutil.copytree(os.path.join(SRC, "examples"), os.path.join(self.work, "examples"))
        os.symlink(sys.prefix, os.path.join(self.work, ".venv"))
        os.symlink(CLAY, os.path.join(bin_dir, "clay"))
        self.env = dict(os.environ, PATH=os.pathsep.join(
            [bin_dir, os.path.dirname(sys.executable), os.environ.get("PATH", "")]))
        self.failures, self.helps, self.ran = [], {}, []

    def fail(self, line, tag, code, error):
        self.failures.append(f"{self.name}:{line}: the ```{tag} block\n{code}\n"
                             f"-> {error.strip()[-3000:]}")

    def run(self, line, tag, words, code, timeout=600):
        done = subprocess.run(words, capture_output=True, text=True, cwd=self.work,
                              env=self.env, timeout=timeout)
        if done.returncode != 0:
            self.fail(line, tag, code, f"exited {done.returncode}:\n{done.stderr}{done.stdout}")
        return done

    def file(self, line, suffix, code):
        path = os.path.join(self.scratch, f"block-{line}{suffix}")
        with open(path, "w") as f:
            f.write(code)
        return path

    def help(self, sub):
        if sub not in self.helps:
            done = subprocess.run([CLAY, *sub.split(), "--help"], capture_output=True,
                                  text=True, env=self.env, timeout=120)
            self.helps[sub] = done.stdout + done.stderr if done.returncode == 0 else None
        return self.helps[sub]

    def check_options(self, line, tag, code):
        for sub, option, n in synopsis_options(code):
            text = self.help(sub)
            if text is None:
                self.fail(line, tag, code, f"line {line + 1 + n}: no subcommand `clay {sub}`")
            elif not re.search(rf"(?<![\w-]){re.escape(option)}(?![\w-])", text):
                self.fail(line, tag, code, f"line {line + 1 + n}: `clay {sub} --help` "
                                           f"has no {option}")

    def script(self, line, tag, code):
        if tag == "model":
            self.run(line, tag, [CLAY, "info", self.file(line, ".model", code)], code)
            return
        name = re.search(r"^\s*object\s+(\S+)", code, re.M)
        models = [m for m in sorted(glob.glob(os.path.join(self.work, "examples", "*.model")))
                  if name and re.search(rf"^\s*object\s+{re.escape(name.group(1))}\b",
                                        open(m).read(), re.M)]
        if not models:
            self.fail(line, tag, code, "no example model holds its object")
            return
        out = os.path.join(self.scratch, f"block-{line}.motion.jsonl")
        done = self.run(line, tag, [CLAY, "animate", models[0], self.file(line, ".anim", code),
                                    "-o", out, "-q"], code)
        if done.returncode == 0 and len(open(out).read().splitlines()) < 2:
            self.fail(line, tag, code, "animated no frame")

    def data(self, line, tag, code):
        try:
            lines = [json.loads(text) for text in code.splitlines() if text.strip()]
        except json.JSONDecodeError as e:
            self.fail(line, tag, code, f"not JSON: {e}")
            return
        if lines and isinstance(lines[0], dict) and "model" in lines[0]:
            cache = self.file(line, ".motion.jsonl", code)
            self.run(line, tag, [CLAY, "bake", lines[0]["model"], "--motion", cache,
                                 "--voxel", "0.5", "-o",
                                 os.path.join(self.scratch, f"block-{line}.####.vdb")], code)

    def output(self, line, tag, code, command):
        done = subprocess.run(["bash", "-c", command], stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, cwd=self.work, env=self.env,
                              timeout=600)
        said = [s.rstrip() for s in done.stdout.splitlines()]
        want = [s.rstrip() for s in code.splitlines()]
        if not any(said[i:i + len(want)] == want for i in range(len(said) - len(want) + 1)):
            self.fail(line, tag, code, f"`{command}` printed instead:\n{done.stdout}")

    def check(self):
        for line, tag, code, reason, output in blocks(self.path):
            if tag not in KINDS:
                self.fail(line, tag or "(untagged)", code,
                          f"tag it as one of {', '.join(KINDS)}")
                continue
            if tag in ("sh", "text"):
                self.check_options(line, tag, code)
            if output is not None and reason is None:
                self.ran.append((line, "output"))
                self.output(line, tag, code, output)
            if reason is not None or tag == "text":
                continue
            self.ran.append((line, tag))
            if tag == "sh":
                self.run(line, tag, ["bash", "-euo", "pipefail", self.file(line, ".sh", code)],
                         code)
            elif tag == "python" and not self.skip_python:
                self.run(line, tag, [sys.executable, self.file(line, ".py", code)], code)
            elif tag in ("anim", "model"):
                self.script(line, tag, code)
            elif tag == "json":
                self.data(line, tag, code)
        return self


@pytest.mark.parametrize("page", PAGES)
def test_every_block_of_the_page_is_tagged_and_runs(page):
    # Not tmp_path, which pytest keeps: a page's frames come to tens of MB (baking.md: 80).
    with tempfile.TemporaryDirectory(prefix="clay-docs-") as tmp:
        result = Page(page, os.path.join(SRC, page), tmp,
                      skip_python=page == os.path.join("docs", "python.md")).check()
    assert not result.failures, "\n\n".join(result.failures)


def test_a_broken_block_fails_with_its_page_and_line(tmp_path):
    """The checks can fail: a command that fails, a misspelt option in a synopsis, a script
    naming no component of its model, an output the command does not print (one it does
    passes), an untagged block; a block not run is not run."""
    page = tmp_path / "page.md"
    page.write_text("# A page\n\n```sh\nclay info examples/dancer.model\n```\n\n"
                    "```sh\nclay info examples/nowhere.model\n```\n\n"
                    "```text\nclay bake MODEL --voxl V -o PATTERN\n```\n\n"
                    "```anim\nobject Dancer\ntimes 1 1\n  plane l_thihg (-20,0)\nend\n```\n\n"
                    "<!-- output of: echo one; echo two >&2 -->\n```text\none\ntwo\n```\n\n"
                    "<!-- output of: echo one; echo two -->\n```text\none\nthree\n```\n\n"
                    "```\nuntagged\n```\n\n"
                    "<!-- not run here: a test of the marker -->\n```sh\nfalse\n```\n")
    result = Page("page.md", str(page), str(tmp_path / "run")).check()
    assert [f.split(": the ", 1)[0] for f in result.failures] == [
        "page.md:7", "page.md:11", "page.md:15", "page.md:29", "page.md:34"], result.failures
    assert "nowhere.model" in result.failures[0]
    assert "`clay bake --help` has no --voxl" in result.failures[1]
    assert "did you mean 'l_thigh'" in result.failures[2]
    assert "`echo one; echo two` printed instead:\none\ntwo" in result.failures[3]
    assert "tag it as one of" in result.failures[4]
    assert result.ran == [(3, "sh"), (7, "sh"), (15, "anim"), (23, "output"), (29, "output")]
