"""Figures of the paper's reproduction (``scripts/reproduce_paper.py``): S(5,6) positions,
the 10-cell track's positions and velocities, the sweeps.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from reproduce_common import (  # noqa: E402
    B_F,
    LAW_COLORS,
    LAWS,
    NC_Y,
    PAPER,
    PERIOD,
    PI_SI,
    READINGS,
    SPLIT,
    base_scenario,
)

from lsan_mj import plots  # noqa: E402


def save_figure(fig, path: Path) -> None:
    plots.save(fig, path, dpi=130)


def legend_handles(band: str = "reference cell C[3,1]") -> list:
    return [matplotlib.patches.Patch(color="gold", alpha=0.35, label=band),
            plt.Line2D([], [], color="k", ls="--", lw=1, label="converged_at")]


def fig_s56(results: dict, reading: str, seed: int, path: Path) -> None:
    """Object x and y against time per law, the reference cell's band shaded (paper's
    Fig. "Objects position with respect to time")."""
    sc = base_scenario("paper_s56")
    scale = READINGS[reading][0]
    unit = "m" if scale == 1 else "cm"
    w, l_ = sc.layout.cell_size
    ir, jr = sc.reference
    ends = [results[("s56_fig", reading, law)]["converged_at"][0] for law in LAWS]
    t_max = 1.15 * max(e for e in ends if e is not None)
    fig, axes = plt.subplots(3, 2, figsize=(10, 8.5), sharex=True, layout="constrained")
    for row, law in enumerate(LAWS):
        r = results[("s56_fig", reading, law)]
        t, p = r["time"], r["positions"] * scale
        for col, (band, extent, name) in enumerate((
                ((ir * w, (ir + 1) * w), sc.layout.n * w, "x"),
                ((jr * l_, (jr + 1) * l_), sc.layout.m * l_, "y"))):
            ax = axes[row, col]
            ax.axhspan(band[0] * scale, band[1] * scale, color="gold", alpha=0.35, lw=0)
            ax.plot(t, p[:, :, col], lw=0.7, color=LAW_COLORS[law], alpha=0.75)
            conv = r["converged_at"][0]
            if conv is not None:
                ax.axvline(conv, color="k", ls="--", lw=1)
                ax.text(conv, extent * scale * 0.97, f" {conv:.1f} s", va="top", fontsize=9)
            ax.set_ylim(0, extent * scale)
            ax.set_xlim(0, t_max)
            ax.set_ylabel(f"{name} ({unit})")
            ax.set_title(f"{law}: object {name} against time", fontsize=10)
            if row == 2:
                ax.set_xlabel("time (s)")
    fig.legend(handles=legend_handles(), loc="outside lower center", ncol=2, fontsize=9,
               frameon=False)
    fig.suptitle(f"S(5,6), 20 objects, seed {seed}, a = b = {SPLIT}, period {PERIOD} s; "
                 f"{READINGS[reading][2]}", fontsize=10)
    save_figure(fig, path)


def track_speeds(reading: str) -> dict:
    """Terminal speeds ``(g/b) cos(theta) sin(theta)`` on the track, metres/s: the wave's
    full slope ``tan(theta) = l / W`` and the funnel's ``l / ((n - 1) W)``."""
    sc = base_scenario("track10")
    scale, g, _ = READINGS[reading]
    w, stroke = sc.layout.width, sc.layout.stroke
    return {"wave_full_slope": terminal_speed(g / scale, stroke / w),
            "funnel_slope": terminal_speed(g / scale, stroke / ((sc.layout.n - 1) * w))}


def terminal_speed(gravity: float, tan_theta: float) -> float:
    """Steady slide speed ``(g/b) cos(theta) sin(theta)`` on a pitch-only slope (eq. eom)."""
    th = math.atan(tan_theta)
    return gravity / B_F * math.cos(th) * math.sin(th)


def fig_track(results: dict, reading: str, path: Path) -> None:
    """Track position and velocity against time per law (paper's Figs. "Comparison of
    position / velocity ... of the S(1,10) surface"); the track runs along x."""
    sc = base_scenario("track10")
    scale = READINGS[reading][0]
    unit = "m" if scale == 1 else "cm"
    w = sc.layout.width
    v = track_speeds(reading)
    ends = [results[("track", reading, law)]["converged_at"][0] for law in LAWS]
    t_max = 1.1 * max(e for e in ends if e is not None)
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True, layout="constrained")
    cmap = plt.get_cmap("viridis")
    nobj = len(sc.objects.positions)
    vlim = 1.1 * max(max(np.abs(results[("track", reading, law)]["velocities"][..., 0]).max()
                         for law in LAWS), v["wave_full_slope"] if reading == "cm" else 0)
    for col, law in enumerate(LAWS):
        r = results[("track", reading, law)]
        t = r["time"]
        x = r["positions"][..., 0] * scale
        vx = r["velocities"][..., 0] * scale
        for k in range(nobj):
            c = cmap(k / (nobj - 1))
            axes[0, col].plot(t, x[:, k], lw=0.9, color=c)
            axes[1, col].plot(t, vx[:, k], lw=0.9, color=c)
        axes[0, col].axhspan(0, w * scale, color="gold", alpha=0.35, lw=0)
        axes[0, col].set_ylim(0, sc.layout.n * w * scale)
        conv = r["converged_at"][0]
        for ax in axes[:, col]:
            if conv is not None:
                ax.axvline(conv, color="k", ls="--", lw=1)
            ax.set_xlim(0, t_max)
        if conv is not None:
            axes[0, col].text(conv, sc.layout.n * w * scale * 0.97, f" {conv:.1f} s",
                              va="top", fontsize=9)
        for speed, ls in ((v["wave_full_slope"], ":"), (v["funnel_slope"], "-.")):
            if speed <= vlim:
                axes[1, col].axhline(-speed * scale, color="k", ls=ls, lw=0.8)
        axes[1, col].set_ylim(-vlim * scale, vlim * scale)
        axes[0, col].set_title(f"{law}: position", fontsize=10)
        axes[1, col].set_title(f"{law}: velocity", fontsize=10)
        axes[1, col].set_xlabel("time (s)")
    axes[0, 0].set_ylabel(f"x ({unit})")
    axes[1, 0].set_ylabel(f"x velocity ({unit}/s)")
    u = "m/s" if scale == 1 else "cm/s"
    handles = legend_handles("reference cell C[1,1]")
    for name, speed, ls in (("full slope tan = l/W", v["wave_full_slope"], ":"),
                            ("funnel slope tan = l/(9W)", v["funnel_slope"], "-.")):
        off = "" if speed <= vlim else " (off the scale)"
        handles.append(plt.Line2D([], [], color="k", ls=ls, lw=0.8,
                                  label=f"-(g/b) cos sin, {name}: {speed * scale:.3g} {u}{off}"))
    fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize=9, frameon=False)
    fig.suptitle(f"10-cell track along x, reference C[1,1] at the west end, one object per "
                 f"cell (colour: start cell 1 to 10); {READINGS[reading][2]}", fontsize=10)
    save_figure(fig, path)


def fig_sweep(summary: dict, path: Path) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), layout="constrained")
    ax = axes[0]
    pis = [row["pi"] for row in summary["pi"]]
    for law in LAWS:
        med = [row["table"][law]["median"] or np.nan for row in summary["pi"]]
        lo = [row["table"][law]["min"] or np.nan for row in summary["pi"]]
        hi = [row["table"][law]["max"] or np.nan for row in summary["pi"]]
        ax.plot(pis, med, "o-", color=LAW_COLORS[law], label=law)
        ax.fill_between(pis, lo, hi, color=LAW_COLORS[law], alpha=0.15, lw=0)
        ax.axhline(PAPER[law], color=LAW_COLORS[law], ls=":", lw=1)
    for pi, name, ha in ((PI_SI, "SI as stated ", "right"), (4.905, " cm reading", "left")):
        ax.axvline(pi, color="k", ls="--", lw=0.8)
        ax.text(pi, 590, name, rotation=90, va="top", ha=ha, fontsize=8)
    ax.set_xscale("log")
    ax.set_ylim(0, 600)
    ax.set_xlabel("damping regime  Pi = g / (b^2 W)")
    ax.set_ylabel("converged_at (s): median, band min-max over seeds")
    ax.set_title("vs damping regime (b = 0.1 1/s, a = 0.5, T = 0.05 s)\n"
                 "dotted: the paper's 70 / 130 / 200 s", fontsize=10)
    ax.legend(fontsize=8)
    for ax, key, xlabel, title, logx in (
            (axes[1], "period", "control period T (s)", "vs control period (a = 0.5)", True),
            (axes[2], "split", "split a (b = 1 - a)", "vs split (T = 0.05 s)", False)):
        for reading, ls, mk in (("cm", "-", "o"), ("si", "--", "s")):
            rows = summary[key][reading]
            xs = [row["x"] for row in rows]
            for law in LAWS:
                med = np.array([row["table"][law]["median"] or np.nan for row in rows])
                ax.plot(xs, med, ls=ls, marker=mk, ms=4, color=LAW_COLORS[law],
                        label=f"{law}, {reading}")
                nc = ~np.isfinite(med)  # median run never converged: mark at the top
                if nc.any():
                    ax.plot(np.array(xs)[nc], np.full(nc.sum(), NC_Y), ls="none", marker="x",
                            ms=7, color=LAW_COLORS[law])
        for law in LAWS:
            ax.axhline(PAPER[law], color=LAW_COLORS[law], ls=":", lw=1)
        if logx:
            ax.set_xscale("log")
        ax.set_ylim(0, 600)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("median converged_at (s)")
        ax.set_title(f"{title}\nsolid: cm reading (Pi = 4.9), dashed: SI (Pi = 490)",
                     fontsize=10)
        ax.legend(fontsize=7, ncol=2, loc="center right" if key == "period" else "upper left")
    ax = axes[1]
    ax.text(0.98, NC_Y - 15, "x: median not converged in 600 s", ha="right", va="top",
            fontsize=8, transform=ax.get_yaxis_transform())
    fig.suptitle(f"S(5,6), 20 objects, {len(summary['seeds'])} seeds, 600 s", fontsize=10)
    save_figure(fig, path)


# --------------------------------------------------------------------------------------
