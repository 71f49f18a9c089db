# SPDX-License-Identifier: Apache-2.0
"""The clay command line's subcommands described for Python, from the CLI's own option
table (``clay._core.commands()``, read from CLI11): how keyword arguments become a command
line, each function's signature and docstring, and its stub. One source of truth: a new
option of the CLI is a new keyword argument here, with nothing to edit.

Pure Python with no import of the package, so the stub generator (_command_stubs.py) can
use it at build time beside a freshly built ``_core``.
"""

from __future__ import annotations

import inspect
import keyword
import os
import re
import textwrap
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

# The keyword arguments every command function takes besides the CLI's options.
PROGRESS_DOC = (
    "progress: where progress and diagnostic lines go: 'log' (default) the logging module's "
    "'clay' logger (warnings at WARNING, the rest at INFO); a callable taking a "
    "clay.ProgressLine; or None for stderr, as the command line writes them.")


# Plural spellings accepted as well, as clay.Animation takes them.
ALIASES = {"sets": "set", "knobs": "knob"}


@dataclass
class Option:
    name: str            # the Python name: max_voxels
    flags: list[str]     # --max-voxels, -o
    positional: bool
    flag: bool
    multiple: bool
    required: bool
    type_name: str
    default: str
    description: str

    @property
    def cli_name(self) -> str:
        return self.flags[0] if self.flags else self.name

    def annotation(self) -> str:
        """The stub's type for this option's value."""
        if self.flag:
            return "bool"
        if self.name == "knob":
            return "collections.abc.Mapping[str, float | str] | collections.abc.Sequence[str]"
        if self.name == "frames":
            return "str | int | tuple[int, int]"
        kind = self.type_name.split(":")[0].split()[0] if self.type_name else "TEXT"
        scalar = {"FLOAT": "float", "INT": "int", "UINT": "int"}.get(kind, "str | os.PathLike[str]")
        if "," in kind:  # X,Y,Z: a point
            scalar = "collections.abc.Sequence[float] | str"
        if self.multiple:
            return f"{scalar} | collections.abc.Sequence[{scalar}]"
        return scalar


@dataclass
class Command:
    name: str
    description: str
    options: list[Option] = field(default_factory=list)

    @property
    def positionals(self) -> list[Option]:
        return [o for o in self.options if o.positional]

    @property
    def keywords(self) -> dict[str, Option]:
        return {o.name: o for o in self.options if not o.positional}

    def argv(self, args: Sequence[Any], kwargs: Mapping[str, Any]) -> list[str]:
        """The command line for a call: positional values in order, then each keyword's
        option. Raises TypeError as Python does for a wrong call."""
        positionals = self.positionals
        if len(args) > len(positionals):
            raise TypeError(f"{self.name}() takes {len(positionals)} positional argument"
                            f"{'' if len(positionals) == 1 else 's'} but {len(args)} were given")
        missing = [p.name for p in positionals[len(args):] if p.required]
        if missing:
            raise TypeError(f"{self.name}() missing required argument: {', '.join(missing)}")
        argv = [self.name] + [_text(a) for a in args]
        known = self.keywords
        for key, value in kwargs.items():
            option = known.get(ALIASES.get(key, key))
            if option is None:
                raise TypeError(f"{self.name}() got an unexpected keyword argument '{key}'"
                                + _suggestion(key, known))
            argv += _option_words(option, value)
        return argv

    def signature(self) -> inspect.Signature:
        params = [inspect.Parameter(p.name, inspect.Parameter.POSITIONAL_ONLY)
                  for p in self.positionals]
        for o in self.keywords.values():
            default = inspect.Parameter.empty if o.required else (False if o.flag else None)
            params.append(inspect.Parameter(o.name, inspect.Parameter.KEYWORD_ONLY,
                                            default=default))
        params.append(inspect.Parameter("progress", inspect.Parameter.KEYWORD_ONLY,
                                        default="log"))
        return inspect.Signature(params)

    def doc(self) -> str:
        lines = [f"`clay {self.name}` in-process: {self.description}", "",
                 "Returns what the command writes on stdout (text). Raises the clay.Error "
                 "subclass of its exit status, with the command line's message.", ""]
        for o in self.options:
            text = o.description + (f" (default {o.default})" if o.default else "")
            head = f"{o.name}" + ("" if o.positional else f" ({', '.join(o.flags)})")
            lines.append(textwrap.fill(f"{head}: {text}", 88, subsequent_indent="    "))
        lines.append(textwrap.fill(PROGRESS_DOC, 88, subsequent_indent="    "))
        return "\n".join(lines)

    def stub(self) -> str:
        params = [f"{p.name}: {p.annotation()}" for p in self.positionals]
        if params:
            params.append("/")
        params.append("*")
        for o in self.keywords.values():
            default = "" if o.required else (" = False" if o.flag else " = None")
            ann = o.annotation() + ("" if o.required or o.flag else " | None")
            params.append(f"{o.name}: {ann}{default}")
        params.append("progress: Progress = 'log'")
        doc = textwrap.indent(self.doc().replace('"""', "'''"), "    ")
        return (f"def {self.name}({', '.join(params)}) -> str:\n"
                f'    """\n{doc}\n    """\n')


def python_name(text: str) -> str:
    name = re.sub(r"[^0-9a-zA-Z_]", "_", text.lstrip("-")).lower()
    return name + "_" if keyword.iskeyword(name) else name


def load(specs: Sequence[Mapping[str, Any]]) -> dict[str, Command]:
    """Commands by name from clay._core.commands()."""
    commands = {}
    for spec in specs:
        command = Command(spec["name"], spec["description"])
        for o in spec["options"]:
            flags = [f"--{n}" for n in o["long"]] + [f"-{n}" for n in o["short"]]
            name = python_name(o["long"][0] if o["long"] else o["name"])
            command.options.append(Option(name, flags, o["positional"], o["flag"],
                                          o["multiple"], o["required"], o["type_name"],
                                          o["default"], o["description"]))
        commands[command.name] = command
    return commands


def _text(value: Any) -> str:
    if isinstance(value, os.PathLike):
        return cast(str, os.fspath(value))
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back as the same double
    return str(value)


def _joined(value: Any, separator: str = ",") -> str:
    if isinstance(value, (tuple, list)):
        return separator.join(_text(v) for v in value)
    return _text(value)


def _option_words(option: Option, value: Any) -> list[str]:
    flag = option.cli_name
    if option.flag:
        return [flag] if value else []
    if value is None:
        return []
    if option.name == "knob" and isinstance(value, Mapping):
        value = [f"{k}={_text(v)}" for k, v in value.items()]
    if option.multiple:
        items = value if isinstance(value, (list, tuple)) and not _is_point(value) else [value]
        words = []
        for item in items:
            words += [flag, _joined(item)]
        return words
    if option.name == "frames":
        return [flag, _joined(value, "-")]
    if option.name == "size":
        return [flag, _joined(value, "x")]
    return [flag, _joined(value)]


def _is_point(value: Sequence[Any]) -> bool:
    return len(value) == 3 and all(isinstance(v, (int, float)) for v in value)


def _suggestion(key: str, known: Mapping[str, Option]) -> str:
    import difflib
    close = difflib.get_close_matches(key, list(known), n=1)
    return f"; did you mean '{close[0]}'?" if close else ""
