# SPDX-License-Identifier: Apache-2.0
"""The frames of a .vdb sequence, for clay.blender: the files a pattern names and the
`frame` and `fps` metadata `clay bake` writes into each file's header. Standard library
only, and no import outside clay.blender: the add-on zip carries this package alone, into a
Blender whose Python has no clay._core."""

from __future__ import annotations

import glob
import os
import re
import struct
from dataclasses import dataclass
from typing import BinaryIO

#: OpenVDB's file magic, and the first format version with the layout read here (3.0).
MAGIC = 0x56444220
FIRST_VERSION = 222
#: A number of digits before the extension: d.0007.vdb, d_12.vdb, d7.vdb.
_NUMBERED = re.compile(r"^(.*?)(-?\d+)(\.vdb)$", re.IGNORECASE)
#: A frame token right before .vdb: #### (padded to the count), # or %04d.
_TOKEN = re.compile(r"(#+|%0?(\d*)d)(\.vdb)$", re.IGNORECASE)


class FramesError(Exception):
    """A pattern that names no frames, or a file that is no readable .vdb: a user's error,
    reported as one line (no traceback) by `python -m clay.blender`."""


@dataclass
class Frame:
    number: int        #: the file name's number (what Blender substitutes per scene frame)
    path: str
    grids: list[str]   #: the names of its grids
    frame: int | None  #: the file's `frame` metadata (its scene frame), if it has one
    fps: float | None  #: its `fps` metadata


def _read_string(f: BinaryIO, path: str, limit: int) -> bytes:
    (n,) = _unpack(f, path, "<I")
    if n > limit:
        raise FramesError(f"{path}: truncated or corrupt .vdb header (a {n}-byte string)")
    data = f.read(n)
    if len(data) != n:
        raise FramesError(f"{path}: truncated .vdb header")
    return data


def _unpack(f: BinaryIO, path: str, fmt: str) -> tuple[int, ...]:
    size = struct.calcsize(fmt)
    data = f.read(size)
    if len(data) != size:
        raise FramesError(f"{path}: truncated .vdb header")
    return struct.unpack(fmt, data)


def read_header(path: str) -> tuple[dict[str, object], list[str]]:
    """The file-level metadata of a .vdb file (OpenVDB format 222 and later: numbers and
    strings; values of other types are left out) and the names of its grids."""
    try:
        f = open(path, "rb")  # noqa: SIM115 - closed below
    except OSError as e:
        raise FramesError(f"{path}: cannot read: {e.strerror or e}") from None
    with f:
        size = os.fstat(f.fileno()).st_size
        (magic,) = _unpack(f, path, "<q")
        if magic != MAGIC:
            raise FramesError(f"{path}: not a .vdb file")
        (version,) = _unpack(f, path, "<I")
        if version < FIRST_VERSION:
            raise FramesError(f"{path}: .vdb file format {version} is older than "
                              f"{FIRST_VERSION} (OpenVDB 3)")
        f.read(8 + 1 + 36)  # library version, has-grid-offsets flag, UUID
        (count,) = _unpack(f, path, "<i")
        if not 0 <= count <= 100_000:
            raise FramesError(f"{path}: truncated or corrupt .vdb header ({count} metadata)")
        meta: dict[str, object] = {}
        fixed = {"int32": "<i", "int64": "<q", "float": "<f", "double": "<d", "bool": "<?"}
        for _ in range(count):
            name = _read_string(f, path, size).decode("utf-8", "replace")
            type_name = _read_string(f, path, size).decode("utf-8", "replace")
            value = _read_string(f, path, size)
            if type_name in fixed and struct.calcsize(fixed[type_name]) == len(value):
                meta[name] = struct.unpack(fixed[type_name], value)[0]
            elif type_name == "string":
                meta[name] = value.decode("utf-8", "replace")
        (grid_count,) = _unpack(f, path, "<i")
        if not 0 <= grid_count <= 1_000_000:
            raise FramesError(f"{path}: truncated or corrupt .vdb header ({grid_count} grids)")
        grids = []
        for _ in range(grid_count):
            unique = _read_string(f, path, size).decode("utf-8", "replace")
            _read_string(f, path, size)  # the grid's type
            _read_string(f, path, size)  # its instance parent
            _grid_pos, _blocks, end = _unpack(f, path, "<3q")
            if not 0 < end <= size:
                raise FramesError(f"{path}: truncated or corrupt .vdb header (a grid ends "
                                  f"at byte {end})")
            grids.append(unique.split("\x1e", 1)[0])  # a duplicate name's suffix
            f.seek(end)
        return meta, grids


def _number(value: object) -> float | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return None
    return None


def files_of(pattern: str) -> list[tuple[int | None, str]]:
    """(file number, path) of the files of a sequence, ascending: PATTERN with a frame token
    (d.####.vdb, d.#.vdb, d.%04d.vdb) names every file present that matches; a numbered file
    (d.0007.vdb) names the sequence it is part of, its siblings with the same stem and
    padding; a file without a number, that file alone (number None). Raises FramesError if
    there is none."""
    pattern = os.fspath(pattern)
    token = _TOKEN.search(pattern)
    if token:
        head = pattern[:token.start()]
        if token.group(1).startswith("#"):
            width = len(token.group(1)) if len(token.group(1)) > 1 else 0
        else:
            width = int(token.group(2) or 0)
        found: list[tuple[int | None, str]] = []
        for path in glob.glob(glob.escape(head) + "*" + token.group(3)):
            digits = path[len(head):-len(token.group(3))]
            plain = digits.removeprefix("-")
            # Padded to the width, or wider without a leading zero (frame 10000 of ####).
            if plain.isdigit() and plain.isascii() and (
                    len(plain) == width or (len(plain) > width and
                                            (plain[0] != "0" or len(plain) == 1))):
                found.append((int(digits), path))
        if not found:
            raise FramesError(f"{pattern}: no frame files found")
        return sorted(found, key=lambda f: f[0] or 0)
    if not os.path.isfile(pattern):
        raise FramesError(f"{pattern}: no such file (a sequence is d.####.vdb, or one of its "
                          "files)")
    m = _NUMBERED.match(os.path.basename(pattern))
    if not m:  # one file, a still: numbered by its `frame` metadata, else 1 (frames_of)
        return [(None, pattern)]
    stem, width = m.group(1), len(m.group(2).lstrip("-"))
    head = os.path.join(os.path.dirname(pattern), stem)
    token_pattern = head + "#" * width + m.group(3)
    return files_of(token_pattern)


def frames_of(pattern: str) -> list[Frame]:
    """The sequence's frames with the metadata of each file."""
    frames = []
    for number, path in files_of(pattern):
        meta, grids = read_header(path)
        frame = _number(meta.get("frame"))
        fps = _number(meta.get("fps"))
        scene_frame = int(frame) if frame is not None and frame.is_integer() else None
        if number is None:
            number = scene_frame if scene_frame is not None else 1
        frames.append(Frame(number, path, grids, scene_frame,
                            fps if fps is not None and fps > 0 else None))
    return frames
