# SPDX-License-Identifier: Apache-2.0
"""Plots of ``clay volume``'s CSV with matplotlib: each object's volume per frame.

- ``read_volume_csv(path)`` -> ``VolumeTable``: the CSV's objects, each with its frames and
  its voxel and tet volumes (whichever columns the file has).
- ``volume_figure(table, ...)`` -> a matplotlib ``Figure``: x "frame", y "volume (world
  units³)" or, with ``relative=True``, the change from the first frame in %; one colour
  per object (legend: the objects' names), tet volumes solid and voxel volumes dashed (a
  second legend says which); with ``tolerance`` (``preserve volume``'s fraction), the
  ±tolerance band around each object's first-frame volume.
- ``write_volume_plot(csv, output, ...)``: the figure of a CSV written to ``output`` (.png,
  .svg or .pdf) whole or not at all. ``clay volume --plot`` runs it through ``clay-plot``.

Figures are made without pyplot (no global state, no display): any thread, any backend.
"""

from __future__ import annotations

from .volume import (
    PLOT_EXTENSIONS,
    ObjectVolumes,
    VolumeTable,
    read_volume_csv,
    volume_figure,
    write_volume_plot,
)

__all__ = ["PLOT_EXTENSIONS", "ObjectVolumes", "VolumeTable", "read_volume_csv",
           "volume_figure", "write_volume_plot"]
