"""Writing the batch engine's results as they come: a table, CSV, JSON or JSON Lines (``--format``).

Degrees, like the rest of the command line; joint values in the seed's order, or ABB's with
``--abb`` (a :class:`yumi_pin.cli.joint_order.JointOrder`: CSV columns ``rax_1_deg``..
``eax_a_deg``, JSON keys ``q_abb_deg``/``nearest_abb_deg`` beside the seed's). Each writer writes
a chunk's rows at once and flushes, so a run stopped by a bad row (or by the user) leaves every row
before it on disk, complete; the JSON writer closes its array on the way out.
"""

from __future__ import annotations

import csv
import math
from typing import TextIO

import numpy as np

from yumi_pin.batch import BatchClassification
from yumi_pin.cli.args import fixed
from yumi_pin.cli.joint_order import JointOrder
from yumi_pin.cli.json_output import dumps

__all__ = ["FORMATS", "make_writer"]

FORMATS = ("table", "csv", "json", "jsonl")


def pose_record(label: str, r: BatchClassification, i: int, order: JointOrder | None = None) -> dict:
    """One pose's result as a JSON object: :meth:`BatchClassification.record` in degrees, labelled;
    with an ABB ``order``, ``q_abb_deg`` and ``nearest_abb_deg`` too."""
    rec = r.record(i)
    deg = {k: None if rec[k] is None else np.degrees(rec[k]).tolist() for k in ("q", "nearest")}
    out = {"pose": label, "q_deg": deg["q"], "within_limits": rec["within_limits"]}
    out |= {k: rec[k] for k in ("flagged", "singular", "rank", "cases", "listed", "circuits")}
    for key in ("distance", "singular_distance"):
        out[f"{key}_deg"] = None if rec[key] is None else math.degrees(rec[key])
    out |= {"nearest_deg": deg["nearest"], "clearance_deg": math.degrees(rec["clearance"])}
    if order is None:
        return out
    return order.annotate(out, {"q_deg": r.q[i], "nearest_deg": rec["nearest"]})


class _Writer:
    def __init__(self, out: TextIO, nq: int, order: JointOrder | None = None) -> None:
        self.out, self.nq, self.order = out, nq, order

    def write(self, labels: list[str], r: BatchClassification) -> None:
        raise NotImplementedError

    def close(self) -> None:
        self.out.flush()


class _Table(_Writer):
    def __init__(self, out: TextIO, nq: int, order: JointOrder | None = None) -> None:
        super().__init__(out, nq, order)
        out.write(f"{'pose':<12} {'singular':<8} {'rank':>4} {'cases':<36} {'dist (deg)':>10}\n")

    def write(self, labels: list[str], r: BatchClassification) -> None:
        lines = []
        for i, label in enumerate(labels):
            cases = ", ".join(r.case_labels(i)) if r.listed[i] else ("unlisted" if r.singular[i] else "-")
            dist = "-" if math.isnan(r.distance[i]) else fixed(math.degrees(r.distance[i]), 4)
            yes = "yes" if r.singular[i] else "no"
            lines.append(f"{label:<12} {yes:<8} {int(r.rank[i]):>4} {cases:<36} {dist:>10}\n")
        self.out.write("".join(lines))
        self.out.flush()


class _Csv(_Writer):
    def __init__(self, out: TextIO, nq: int, order: JointOrder | None = None) -> None:
        super().__init__(out, nq, order)
        self.csv = csv.writer(out, lineterminator="\n")
        q = order.columns() if order is not None else [f"q{k}_deg" for k in range(1, nq + 1)]
        self.csv.writerow(
            [
                "pose",
                *q,
                "within_limits",
                "flagged",
                "singular",
                "rank",
                "cases",
                "listed",
                "circuits",
                "distance_deg",
                "singular_distance_deg",
                "clearance_deg",
                *[f"nearest_{c}" for c in q],
            ]
        )

    def write(self, labels: list[str], r: BatchClassification) -> None:
        shown = self.order.shown if self.order is not None else np.asarray
        flag = {True: "true", False: "false"}
        # column by column: each distinct case set and circuit set is spelled once
        cases = _spelled(r.cases[:, None], lambda i: " ".join(r.case_labels(i)))
        circuits = _spelled(
            r.circuits, lambda i: " ".join("{" + ",".join(map(str, c)) + "}" for c in r.circuit_sets(i))
        )
        # listed: empty where there is no claim (a regular pose, or an arm without a case catalogue)
        claim = r.singular & r.has_catalogue
        listed = [flag[x] if c else "" for x, c in zip(r.listed.tolist(), claim.tolist(), strict=True)]
        columns = [
            labels,
            *_degrees(shown(r.q).T),
            [flag[x] for x in r.within_limits.tolist()],
            [flag[x] for x in r.flagged.tolist()],
            [flag[x] for x in r.singular.tolist()],
            r.rank.tolist(),
            cases,
            listed,
            circuits,
            *_degrees(np.stack([r.distance, r.singular_distance, r.clearance])),
            *_degrees(shown(r.nearest).T),
        ]
        self.csv.writerows(zip(*columns, strict=True))
        self.out.flush()


def _degrees(rows: np.ndarray) -> list[list[str]]:
    """Each row of radians as text in degrees (``repr``: the shortest that reads back the same), ""
    for NaN."""
    return [["" if v != v else repr(v) for v in np.degrees(row).tolist()] for row in rows]


def _spelled(rows: np.ndarray, spell) -> list[str]:
    """``spell(i)`` for each row of ``rows`` (i: the first row with the same values), computed once
    per distinct row."""
    if rows.shape[1] == 0:
        return [spell(0)] * len(rows) if len(rows) else []
    _, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
    text = [spell(int(i)) for i in first]
    return [text[k] for k in inverse.ravel().tolist()]


class _Json(_Writer):
    def __init__(self, out: TextIO, nq: int, order: JointOrder | None = None) -> None:
        super().__init__(out, nq, order)
        self.first = True
        out.write("[")

    def write(self, labels: list[str], r: BatchClassification) -> None:
        parts = []
        for i, label in enumerate(labels):
            parts.append(("\n" if self.first else ",\n") + dumps(pose_record(label, r, i, self.order)))
            self.first = False
        self.out.write("".join(parts))
        self.out.flush()

    def close(self) -> None:
        self.out.write("\n]\n" if not self.first else "]\n")
        self.out.flush()


class _JsonLines(_Writer):
    def write(self, labels: list[str], r: BatchClassification) -> None:
        records = (pose_record(label, r, i, self.order) for i, label in enumerate(labels))
        self.out.write("".join(dumps(rec) + "\n" for rec in records))
        self.out.flush()


def make_writer(kind: str, out: TextIO, nq: int, order: JointOrder | None = None) -> _Writer:
    """The writer of format ``kind`` (one of :data:`FORMATS`) on ``out``; joint values in ``order``
    (default the seed's)."""
    return {"table": _Table, "csv": _Csv, "json": _Json, "jsonl": _JsonLines}[kind](out, nq, order)


def _when(report, i: int) -> str:
    return f"t = {fixed(report.t[i], 3)} s" if report.timed else f"sample {i}"


def path_summary(report, name: str, order: JointOrder | None = None) -> list[str]:
    """The text ``check-path`` prints: what was checked, then each kind of segment (degrees); a
    joint named in the seed's terms, and in ABB's too with an ABB ``order``."""
    n = len(report)
    span = f", {fixed(report.t[0], 3)} .. {fixed(report.t[-1], 3)} s" if report.timed and n else ""
    lines = [
        f"{name}: {n} samples{span}; singular within {math.degrees(report.tol):g} deg (joint-space norm)"
    ]
    c = report.classification
    if report.singular_segments:
        lines.append(f"MEETS A SINGULARITY: {len(report.singular_segments)} segment(s) within the tolerance")
        for s in report.singular_segments:
            case = ", ".join(s.cases) if s.cases else "singular, unlisted"
            lines.append(
                f"  samples {s.start}..{s.stop} ({_when(report, s.start)} .. {_when(report, s.stop)}): "
                f"{case}, rank {s.rank}; closest at sample {s.closest}, "
                f"{fixed(math.degrees(s.distance), 4)} deg away"
            )
    else:
        finite = c.clearance[np.isfinite(c.clearance)]
        least = fixed(math.degrees(float(np.min(finite))), 3) if finite.size else "-"
        lines.append(
            f"no sample within the tolerance of a singular pose (least certified clearance {least} deg)"
        )
    if report.config_changes:
        lines.append(f"configuration changes (sign q2, sign q6, sign det J_-3): {len(report.config_changes)}")
        for s in report.config_changes[:20]:
            lines.append(
                f"  samples {s.start} -> {s.stop} ({_when(report, s.stop)}): "
                f"{_label(s.before)} -> {_label(s.after)}"
            )
        if len(report.config_changes) > 20:
            lines.append(f"  ... {len(report.config_changes) - 20} more (--json lists them all)")
    elif not report.arm.has_config_labels:
        lines.append(f"configuration: the arm {report.arm.name!r} has no configuration labels")
    else:
        label = _label(tuple(report.config[0].tolist())) if n else "-"
        lines.append(f"configuration: {label} throughout")
    if report.arm_angle_jumps:
        lines.append(f"arm-angle jumps over {math.degrees(report.jump):g} deg: {len(report.arm_angle_jumps)}")
        for s in report.arm_angle_jumps[:20]:
            lines.append(f"  samples {s.start} -> {s.stop}: {_fmt(s.before)} -> {_fmt(s.after)} deg")
    else:
        lines.append(f"arm angle: no jump over {math.degrees(report.jump):g} deg")
    if n:
        worst = np.unravel_index(int(np.argmin(report.margins)), report.margins.shape)
        lines.append(
            f"least joint-limit margin: {fixed(math.degrees(float(report.margins[worst])), 3)} deg "
            f"({(order or JointOrder(report.arm)).joint(int(worst[1]))}, sample {worst[0]})"
        )
    if report.uncertified:
        lines.append(
            f"note: {len(report.uncertified)} step(s) are longer than their ends' clearance certifies; "
            "sample the path more finely to rule out a singular pose between samples"
        )
    return lines


def _label(label) -> str:
    sym = {1: "+", -1: "-", 0: "0"}
    return "(" + ", ".join(sym[int(v)] for v in label) + ")"


def _fmt(x: float) -> str:
    return "undefined" if x is None or math.isnan(x) else fixed(math.degrees(x), 3)


def write_samples(report, out: TextIO, order: JointOrder | None = None) -> None:
    """The sample-by-sample CSV of ``check-path --samples`` (degrees); joint columns (values and
    margins) in ``order`` (default the seed's: ``q1_deg``.., ``margin_q1_deg``..)."""
    names = list(report.algorithmic)
    order = order or JointOrder(report.arm)
    w = csv.writer(out, lineterminator="\n")
    w.writerow(
        [
            "sample",
            "t",
            *order.columns(),
            "singular",
            "cases",
            "rank",
            "distance_deg",
            "clearance_deg",
            *names,
            "config",
            "arm_angle_deg",
            *order.columns("margin_"),
        ]
    )
    c = report.classification

    def num(x: float, deg: bool = True) -> str:
        return "" if math.isnan(x) else repr(math.degrees(x) if deg else float(x))

    for i in range(len(report)):
        w.writerow(
            [
                i,
                repr(float(report.t[i])),
                *map(repr, np.degrees(order.shown(c.q[i])).tolist()),
                str(bool(c.singular[i])).lower(),
                " ".join(c.case_labels(i)),
                int(c.rank[i]),
                num(c.distance[i]),
                num(c.clearance[i]),
                *[num(report.algorithmic[k][i], False) for k in names],
                _label(report.config[i]),
                num(report.arm_angle[i]),
                *[repr(v) for v in np.degrees(order.shown(report.margins[i])).tolist()],
            ]
        )
    out.flush()


def plot_path_report(report, path: str) -> None:
    """Distance to singularity and arm angle against time, the singular segments shaded, the
    configuration changes and arm-angle jumps marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = report.classification
    t = report.t
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(9, 5.5))
    top.plot(
        t, np.degrees(c.clearance), color="0.45", lw=1, ls="--", label="certified clearance (lower bound)"
    )
    exact = np.isfinite(c.distance)
    top.plot(
        t[exact],
        np.degrees(c.distance[exact]),
        "o",
        ms=3,
        color="C3",
        label="distance to the singular pose classified",
    )
    top.axhline(
        math.degrees(report.tol),
        color="C3",
        lw=0.8,
        ls=":",
        label=f"tolerance {math.degrees(report.tol):g} deg",
    )
    top.set_yscale("symlog", linthresh=max(math.degrees(report.tol), 1e-3))
    top.set_ylabel("distance to singularity (deg)")
    bottom.plot(t, np.degrees(report.arm_angle), color="C0", lw=1.2)
    bottom.set_ylabel("arm angle (deg)")
    bottom.set_xlabel("time (s)" if report.timed else "sample")
    for s in report.singular_segments:
        for ax in (top, bottom):
            ax.axvspan(
                t[s.start], t[s.stop] if s.stop > s.start else t[s.start] + 1e-9, color="C3", alpha=0.2
            )
        top.annotate(
            ", ".join(s.cases) or "unlisted",
            (t[s.closest], math.degrees(report.tol)),
            textcoords="offset points",
            xytext=(4, 8),
            fontsize=8,
            color="C3",
        )
    for s in report.config_changes:
        for ax in (top, bottom):
            ax.axvline((t[s.start] + t[s.stop]) / 2, color="C2", lw=0.8)
    for s in report.arm_angle_jumps:
        bottom.axvline((t[s.start] + t[s.stop]) / 2, color="C1", lw=0.8, ls="--")
    handles = [
        matplotlib.patches.Patch(color="C3", alpha=0.2, label="within the tolerance of a singular pose"),
        matplotlib.lines.Line2D([], [], color="C2", lw=0.8, label="configuration change"),
        matplotlib.lines.Line2D([], [], color="C1", lw=0.8, ls="--", label="arm-angle jump"),
    ]
    top.legend(fontsize=7, loc="upper right")
    bottom.legend(handles=handles, fontsize=7, loc="upper right")
    fig.suptitle("yumi-pin check-path")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
