# SPDX-License-Identifier: Apache-2.0
"""A .vdb file's header read in Python: the file's metadata and each grid's descriptor,
metadata and transform, as clay._core.read_vdb_header gives them, for the frames that call
cannot hand to Python: names or string metadata that are not UTF-8 (a bake of a model named
in Latin-1 carries its name in the frame). Strings are decoded with ``surrogateescape``, so
an invalid byte survives as a lone surrogate (U+DC80-U+DCFF) and the stage writer can tell
a name no UTF-8 reader can look up from one it can.

Only for files clay._core.read_vdb_header has already passed through clay's structure check
(it raises after the check, when it converts the names): the sizes read here are checked
against the file all the same, and a surprise is a clay.InputError, never a large
allocation. Format versions 222 and later (OpenVDB 3 onwards) only."""

from __future__ import annotations

import math
import os
import struct
from typing import Any, BinaryIO

from ..errors import InputError, IoError

MAGIC = 0x56444220
#: OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION: a grid starts with its compression flags.
FIRST_VERSION = 222
#: OPENVDB_FILE_VERSION_GRID_INSTANCING: descriptors name an instance parent.
GRID_INSTANCING = 216


class _Reader:
    def __init__(self, f: BinaryIO, path: str, size: int) -> None:
        self.f, self.path, self.size = f, path, size

    def bad(self, what: str) -> InputError:
        return InputError(f"{self.path}: truncated or corrupt: {what} at byte "
                          f"{self.f.tell()}")

    def take(self, n: int) -> bytes:
        if n < 0 or self.f.tell() + n > self.size:
            raise self.bad(f"{n} bytes past the end of the file")
        data = self.f.read(n)
        if len(data) != n:
            raise self.bad("a short read")
        return data

    def unpack(self, fmt: str) -> Any:
        values = struct.unpack("<" + fmt, self.take(struct.calcsize("<" + fmt)))
        return values[0] if len(values) == 1 else values

    def string(self) -> str:
        return self.take(self.unpack("I")).decode("utf-8", "surrogateescape")

    def seek(self, pos: int) -> None:
        if not 0 <= pos <= self.size:
            raise self.bad(f"a grid offset {pos} outside the file")
        self.f.seek(pos)


def _metadata_value(r: _Reader, type_name: str, size: int) -> Any:
    data = r.take(size)
    fixed = {"int32": "i", "int64": "q", "float": "f", "double": "d", "bool": "?",
             "vec3i": "3i", "vec3d": "3d"}
    if type_name in fixed:
        fmt = "<" + fixed[type_name]
        if struct.calcsize(fmt) != size:
            raise r.bad(f"a {type_name} metadata value of {size} bytes")
        values = struct.unpack(fmt, data)
        return values[0] if len(values) == 1 else tuple(values)
    if type_name == "string":
        return data.decode("utf-8", "surrogateescape")
    if type_name in ("vec3s", "vec2s", "vec2i", "vec2d", "mat4s", "mat4d"):
        fmt = {"vec3s": "3f", "vec2s": "2f", "vec2i": "2i", "vec2d": "2d", "mat4s": "16f",
               "mat4d": "16d"}[type_name]
        if struct.calcsize("<" + fmt) == size:
            return str(list(struct.unpack("<" + fmt, data)))
    return f"<{type_name}: {size} bytes>"


def _metadata(r: _Reader) -> dict[str, Any]:
    count = r.unpack("i")
    if count < 0:
        raise r.bad(f"a metadata count of {count}")
    out: dict[str, Any] = {}
    for _ in range(count):
        name = r.string()
        type_name = r.string()
        value = _metadata_value(r, type_name, r.unpack("I"))
        if type_name != "__delayedload":  # OpenVDB's own, which it drops on reading
            out[name] = value
    return out


def _vec3(r: _Reader) -> tuple[float, float, float]:
    x, y, z = r.unpack("3d")
    return x, y, z


def _transform(r: _Reader) -> tuple[bool, tuple[tuple[float, ...], ...] | None]:
    """(linear, the 4x4 row-vector index-to-world matrix, None for a map not read here)."""
    kind = r.string()
    if kind in ("AffineMap", "UnitaryMap"):
        m = r.unpack("16d")
        return True, tuple(tuple(m[4 * i:4 * i + 4]) for i in range(4))
    scale, translation = (1.0, 1.0, 1.0), (0.0, 0.0, 0.0)
    if kind in ("ScaleTranslateMap", "UniformScaleTranslateMap"):
        translation = _vec3(r)
        scale = _vec3(r)
        r.take(4 * 24)  # voxel size, inverse scale, inverse square, inverse twice
    elif kind in ("ScaleMap", "UniformScaleMap"):
        scale = _vec3(r)
        r.take(4 * 24)
    elif kind == "TranslationMap":
        translation = _vec3(r)
    else:  # a frustum: not linear; its bounds are not given
        return False, None
    return True, ((scale[0], 0.0, 0.0, 0.0), (0.0, scale[1], 0.0, 0.0),
                  (0.0, 0.0, scale[2], 0.0), (*translation, 1.0))


def _value_type(grid_type: str) -> str:
    """Tree_float_5_4_3 -> float, Tree_vec3s_5_4_3_HalfFloat -> vec3s, ValueMask -> mask."""
    t = grid_type.removesuffix("_HalfFloat").removeprefix("Tree_")
    parts = t.split("_")
    while len(parts) > 1 and parts[-1].isdigit():
        parts.pop()
    t = "_".join(parts)
    return "mask" if t == "ValueMask" else t


def read_header(path: str) -> dict[str, Any]:
    """What clay._core.read_vdb_header returns, strings decoded with surrogateescape."""
    try:
        f = open(path, "rb")  # noqa: SIM115 - closed below
    except OSError as e:
        raise IoError(f"{path}: cannot read: {e.strerror or e}") from None
    with f:
        r = _Reader(f, path, os.fstat(f.fileno()).st_size)
        if r.unpack("q") != MAGIC:
            raise r.bad("not a VDB file")
        version = r.unpack("I")
        if version < FIRST_VERSION:
            raise InputError(f"{path}: VDB file format {version} predates {FIRST_VERSION}; "
                             "rewrite it with a current OpenVDB")
        r.take(8)  # library major and minor
        has_offsets = r.unpack("B")
        r.take(36)  # the file's UUID
        file_meta = _metadata(r)
        grids: list[dict[str, Any]] = []
        if not has_offsets:
            raise InputError(f"{path}: a VDB file without grid offsets is not supported")
        count = r.unpack("i")
        if count < 0:
            raise r.bad(f"a grid count of {count}")
        for _ in range(count):
            unique_name = r.string()
            grid_type = r.string()
            if version >= GRID_INSTANCING:
                r.string()  # the instance parent's name
            grid_pos, _block_pos, end_pos = r.unpack("3q")
            r.seek(grid_pos)
            r.unpack("I")  # compression flags
            meta = _metadata(r)
            linear, matrix = _transform(r)
            name = meta.get("name")
            if not isinstance(name, str):
                name = unique_name.split("\x1e", 1)[0]  # a duplicate name's suffix
            grids.append({
                "name": name, "type": _value_type(grid_type),
                "class": meta.get("class", "unknown") if isinstance(meta.get("class"), str)
                else "unknown",
                "vector_type": meta.get("vector_type", "invariant")
                if isinstance(meta.get("vector_type"), str) else "invariant",
                "linear": linear, "index_to_world": matrix, "metadata": meta})
            r.seek(end_pos)
    # In OpenVDB's order: its descriptors are a map by name.
    grids.sort(key=lambda g: str(g["name"]).encode("utf-8", "surrogateescape"))
    return {"path": path, "metadata": file_meta, "grids": grids}


def is_text(s: str) -> bool:
    """Whether `s` is valid Unicode text (no lone surrogate from an undecodable byte)."""
    try:
        s.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def printable(s: str) -> str:
    r"""`s` for a message: undecodable bytes as \xNN."""
    if is_text(s):
        return s
    return s.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")


def finite(*values: object) -> bool:
    """Whether every value is an int or float (not a bool) and finite."""
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
               for v in values)
