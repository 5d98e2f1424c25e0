"""What ``yumi-pin atlas`` prints and draws: the text report (degrees), and with ``--out`` the case
histograms of the arms side by side and each arm's joint-space slices (matplotlib)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TextIO

import numpy as np

from yumi_pin.atlas import UNLISTED, Atlas, JointSlice
from yumi_pin.cli.args import fixed

__all__ = ["plot_cases", "plot_slices", "write_report"]


#: Case colours: matplotlib's cycle without its red, which marks the unlisted.
_PALETTE = ("C1", "C2", "C0", "C4", "C5", "C6", "C8", "C9")


def _pose(q: np.ndarray | None) -> str:
    return "-" if q is None else "(" + ", ".join(fixed(v, 2) for v in np.degrees(q)) + ")"


def write_report(a: Atlas, out: TextIO) -> None:
    """The atlas as text: joint values in degrees."""
    where = "within the joint limits" if a.within_limits else "uniform in [-180, 180) deg"
    out.write(
        f"{a.arm.title}: {a.samples} random starts ({where}, seed {a.seed}) projected onto the singular set\n"
    )
    fallback = int(((a.solves == 2) & a.kept).sum())
    note = f" ({fallback} of them on the rank-4 set, where the rank-5 solve failed)" if fallback else ""
    out.write(f"  landed {a.landed}{note}, singular {a.singular}; wall time {fixed(a.wall_time, 1)} s\n")
    ranks = ", ".join(f"rank {r}: {n} (loses {6 - r} DOF)" for r, n in sorted(a.ranks.items(), reverse=True))
    out.write(f"  {ranks or 'no singular landing'}; lowest rank seen {a.lowest_rank}\n")
    if a.cases:
        out.write("  case     count  fraction  example (deg)\n")
        for c in a.cases:
            out.write(f"  {c.name:<7}{c.count:>6}  {c.fraction:8.1%}  {_pose(c.example)}\n")
    label = "in none of the arm's cases" if a.arm.cases is not None else "(the arm has no case catalogue)"
    out.write(f"  unlisted {a.unlisted} ({a.unlisted_fraction:.1%}) {label}\n")
    for f in a.families:
        circuits = " ".join("{" + ",".join(map(str, c)) + "}" for c in f.circuits)
        share = f"{f.count:>5} ({f.fraction:.1%})"
        out.write(f"    {share} rank {f.rank}, circuits {circuits}; e.g. {_pose(f.example)}\n")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_cases(atlases: Sequence[Atlas], path: Path) -> None:
    """One bar chart per arm, side by side: the fraction of singular landings in each case, and
    the unlisted fraction in red."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(atlases), figsize=(5.5 * len(atlases), 3.8), squeeze=False)
    for ax, a in zip(axes[0], atlases, strict=True):
        names = [c.name for c in a.cases if c.count] + [UNLISTED]
        values = [c.fraction for c in a.cases if c.count] + [a.unlisted_fraction]
        colours = ["C0"] * (len(names) - 1) + ["C3"]
        ax.bar(range(len(names)), [100 * v for v in values], color=colours)
        ax.set_xticks(range(len(names)), names, rotation=60, fontsize=8)
        ax.set_ylabel("% of singular landings")
        ax.set_title(
            f"{a.arm.title}\n{a.singular} singular landings of {a.samples} starts, seed {a.seed}", fontsize=9
        )
        for k, v in enumerate(values):
            ax.text(k, 100 * v, fixed(100 * v, 0), ha="center", va="bottom", fontsize=7)
    fig.suptitle(
        "yumi-pin atlas: where random poses meet the singular set (a landing may hold several cases)",
        fontsize=9,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_slices(slices: Sequence[JointSlice], path: Path) -> None:
    """Each slice: the distance (deg) to the nearest singular pose over the swept joints, and the
    grid poses on singular curves marked by case."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(slices), figsize=(6 * len(slices), 5), squeeze=False)
    for ax, s in zip(axes[0], slices, strict=True):
        mesh = ax.pcolormesh(
            np.degrees(s.x), np.degrees(s.y), np.degrees(s.distance), shading="nearest", cmap="viridis"
        )
        fig.colorbar(mesh, ax=ax, label="distance to the nearest singular pose (deg)")
        for k, (name, points) in enumerate(sorted(s.labels.items(), key=lambda kv: -len(kv[1]))):
            colour = "red" if name == UNLISTED else _PALETTE[k % len(_PALETTE)]
            ax.scatter(
                *np.degrees(points).T, s=9, color=colour, label=f"{name} ({len(points)})", edgecolors="none"
            )
        ax.set_xlabel(f"q{s.joints[0]} (deg)")
        ax.set_ylabel(f"q{s.joints[1]} (deg)")
        ax.set_xlim(-180, 180)
        ax.set_ylim(-180, 180)
        missing = int(np.isnan(s.distance).sum())
        blank = f"; white: no landing ({missing} poses)" if missing else ""
        ax.set_title(f"{s.arm.title}: {s.title}{blank}", fontsize=9)
        if s.labels:
            ax.legend(
                fontsize=7, loc="upper right", title="singular curves", title_fontsize=7, framealpha=0.8
            )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
