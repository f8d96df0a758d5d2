"""Plots of a run: object x and y against time (the paper's figure) and the surface's shape.

Uses matplotlib's Agg backend (no display needed). Everything here reads a `Trajectory`
and the scenario it came from; nothing here simulates.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from lsan_mj import kinematics  # noqa: E402
from lsan_mj.io import atomic_open  # noqa: E402
from lsan_mj.layout import Layout  # noqa: E402
from lsan_mj.trajectory import Trajectory  # noqa: E402

__all__ = ["positions_vs_time", "surface", "active_time", "run_figure", "save"]

BAND = "#f4b183"  # the reference cell's band
EXIT = "#2e8b57"  # the exit's opening and line
SNAPSHOT_FRACTIONS = (0.0, 1 / 3, 1.0)  # of the time axis shown


def positions_vs_time(axes, traj: Trajectory, layout: Layout, reference, *, title=None):
    """Object x and y against time on two axes, the reference cell's band shaded."""
    i, j = reference
    for k, (ax, size, idx, name) in enumerate(
        ((axes[0], layout.width, i, "x"), (axes[1], layout.length, j, "y"))
    ):
        ax.axhspan(idx * size, (idx + 1) * size, color=BAND, alpha=0.5, lw=0,
                   label="reference cell")
        ax.plot(traj.time, traj.positions[..., k], lw=0.8)
        ax.set_ylabel(f"{name} (m)")
        ax.set_ylim(0, (layout.n if k == 0 else layout.m) * size)
        ax.grid(alpha=0.3)
    axes[1].set_xlabel("time (s)")
    if title:
        axes[0].set_title(title)


def surface(ax, layout: Layout, heights: np.ndarray, positions: np.ndarray, reference,
            *, title=None, exit=None):
    """The cells as flat polygons through their actuator tips, objects on top, in 3-D;
    the exit's opening (`lsan_mj.exits.Exit`, if given) as a thick green segment."""
    w, l_ = layout.cell_size
    polys, colors = [], []
    for i, j in layout.cells:
        corners = np.array([[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]])
        z = heights[corners[:, 0], corners[:, 1]]
        polys.append(np.column_stack([corners * [w, l_], z]))
        colors.append(BAND if (i, j) == tuple(reference) else "#9dc3e6")
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colors, edgecolors="#404040",
                                         linewidths=0.5, alpha=0.85))
    if exit is not None:
        ends = np.array([exit.point, exit.point], float)
        ends[:, 1 - exit.axis] = exit.span
        ref = np.array([reference, reference])
        z = kinematics.height_at(heights, ref, ends - 1e-9 * exit.outward, layout.cell_size)
        ax.plot(ends[:, 0], ends[:, 1], z + 0.02 * max(w, l_), color=EXIT, lw=3, zorder=11)
    live = np.isfinite(positions).all(-1)  # delivered objects are NaN: out of play
    ij = layout.cell_of(np.where(live[:, None], positions, -1.0))
    ok = (ij >= 0).all(-1)
    z = kinematics.height_at(heights, ij[ok], positions[ok], layout.cell_size)
    ax.scatter(positions[ok, 0], positions[ok, 1], z + 0.02 * max(w, l_), c="#c00000", s=14,
               depthshade=False, zorder=10)
    ex, ey = layout.extent
    ax.set_xlim(0, ex)
    ax.set_ylim(0, ey)
    ax.set_zlim(0, max(layout.stroke, 1e-9))
    ax.set_box_aspect((ex, ey, max(ex, ey) / 4))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.view_init(elev=35, azim=-60)
    if title:
        ax.set_title(title, fontsize=9)


def active_time(traj: Trajectory, layout: Layout, reference) -> float:
    """The last sample time at which some object is outside the reference cell (or the
    first sample's time if none ever is); inside as `Layout.in_cell` decides."""
    live = np.isfinite(traj.positions).all(-1)  # delivered through an exit: done
    inside = layout.in_cell(np.where(live[..., None], traj.positions, -1.0), reference)
    outside = ~(inside | ~live).all(-1)
    return float(traj.time[np.flatnonzero(outside)[-1]]) if outside.any() else 0.0


def run_figure(traj: Trajectory, layout: Layout, reference, *, title: str = "", exit=None):
    """x(t), y(t) on top (up to a little after the last object settles), three snapshots
    of the surface below (start, a third of the way, settled). With an exit
    (`lsan_mj.exits.Exit`): its side as a green line on the x or y axes (a delivered
    object's curve ends there) and its opening on the snapshots."""
    fig = plt.figure(figsize=(11, 8), layout="constrained")
    grid = fig.add_gridspec(3, 3, height_ratios=(1, 1, 1.3))
    ax_x = fig.add_subplot(grid[0, :])
    ax_y = fig.add_subplot(grid[1, :], sharex=ax_x)
    positions_vs_time((ax_x, ax_y), traj, layout, reference, title=title)
    if exit is not None:
        (ax_x, ax_y)[exit.axis].axhline(exit.edge, color=EXIT, lw=1.5, ls="--",
                                        label=f"exit ({exit.name})")
        (ax_x, ax_y)[exit.axis].legend(loc="upper right", fontsize=8)
    end = float(traj.time[-1])
    shown = min(end, max(1.25 * active_time(traj, layout, reference), 0.1 * end))
    ax_x.set_xlim(0, shown)
    for c, frac in enumerate(SNAPSHOT_FRACTIONS):
        k = int(np.searchsorted(traj.time, frac * shown))
        k = min(k, len(traj) - 1)
        ax = fig.add_subplot(grid[2, c], projection="3d")
        surface(ax, layout, traj.heights[k], traj.positions[k], reference,
                title=f"t = {traj.time[k]:.1f} s", exit=exit)
    return fig


def save(fig, path: str | Path, *, dpi: int = 110) -> None:
    """Write a figure as PNG, atomically (no software stamp: same figure, same bytes)."""
    with atomic_open(path, "wb") as f:
        fig.savefig(f, format="png", dpi=dpi, metadata={"Software": None})
    plt.close(fig)
