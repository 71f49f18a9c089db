# SPDX-License-Identifier: Apache-2.0
"""What clay.stage.write_stage wrote: the summary `clay usd` prints. Its own module, so the
USD author (clay.stage._usd_author) and the writer (clay.stage.write) share it without
importing each other."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class StageSummary:
    """What write_stage wrote."""

    path: str
    volume: str                     # the Volume prim's path
    frames: list[int]               # time codes of the volume frames
    fields: list[str]               # grid names, one OpenVDBAsset each
    fps: float
    mesh: str = ""                  # the Mesh prim's path, "" without meshes
    mesh_frames: list[int] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def describe(self) -> str:
        span = (f"frames {self.frames[0]}-{self.frames[-1]}" if len(self.frames) > 1
                else f"frame {self.frames[0]}")
        text = (f"wrote {self.path}: {self.volume} ({', '.join(self.fields)}) over {span} "
                f"at {self.fps:g} fps")
        if self.mesh:
            text += f"; {self.mesh} over {len(self.mesh_frames)} frames"
        return text
