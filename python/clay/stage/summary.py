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
    volume: str                     # the Volume prim's path, "" for a stage of meshes alone
    frames: list[int]               # time codes of the volume frames
    fields: list[str]               # grid names, one OpenVDBAsset each
    fps: float
    mesh: str = ""                  # the Mesh sequence's Xform's path, "" without meshes
    mesh_frames: list[int] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def describe(self) -> str:
        if not self.volume:  # a stage of meshes alone
            return (f"wrote {self.path}: {self.mesh}, a Mesh a frame over "
                    f"{_span(self.mesh_frames)} at {self.fps:g} fps")
        text = (f"wrote {self.path}: {self.volume} ({', '.join(self.fields)}) over "
                f"{_span(self.frames)} at {self.fps:g} fps")
        if self.mesh:
            text += f"; {self.mesh} over {len(self.mesh_frames)} frames"
        return text


def _span(frames: list[int]) -> str:
    return (f"frames {frames[0]}-{frames[-1]}" if len(frames) > 1
            else f"frame {frames[0]}")
