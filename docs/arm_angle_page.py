"""Generate the figure and the number tables of ``docs/arm-angle.md`` from the code.

Run ``.venv/bin/python docs/arm_angle_page.py`` to rewrite ``docs/arm-angle.svg`` and the tables
between the ``<!-- generated: NAME -->`` markers of ``docs/arm-angle.md``; ``--check`` only
compares (a test runs that), so the page cannot drift from the code.

The figure is the seed's Fig. 3 drawn for RobotStudio's pose 6 (docs/sources.md), where the
two conventions disagree: (a) the arm in an oblique view with the reference plane (through S and
the WCP, containing e_r) and the arm plane (normal to joint axis 4); (b) the view along SW, in which
ABB's angle is a plain planar angle and the seed's is not.
"""

from __future__ import annotations

import csv
import itertools
import math
import sys
from pathlib import Path

import numpy as np

import yumi_pin
import yumi_pin.kinematics
import yumi_pin.redundancy
import yumi_pin.seed
import yumi_pin.singularities

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

HERE = Path(__file__).resolve().parent
PAGE = HERE / "arm-angle.md"
FIGURE = HERE / "arm-angle.svg"

DATA = HERE.parent / "tests" / "data"  # the published figures the tests use, read from one place


def _rows(name: str) -> list[dict[str, str]]:
    with open(DATA / name, encoding="utf-8") as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def _joints(row: dict[str, str]) -> tuple[float, ...]:
    return tuple(float(row[f"q{i}"]) for i in range(1, 8))


#: RobotStudio figures (docs/sources.md): joints (deg), psi for e_r = z and y, seed Eq. 14.
ROBOTSTUDIO = [
    (_joints(r), float(r["psi_z_deg"]), float(r["psi_y_deg"]), float(r["psi_seed_deg"]))
    for r in _rows("robotstudio_figures.csv")
]
FIGURE_POSE = ROBOTSTUDIO[5][0]

#: An augmentation singularity (deg; docs/sources.md).
AUGMENTATION_EXAMPLE = (0, -31.12, 61.30, -65.33, -132.67, -20.55, 0)


def _num(v: float) -> str:
    return f"{v:g}"


def _small(value: float) -> str:
    # below 1e-12 the digits are rounding noise, which differs between machines
    return "0 (< 1e-12)" if value < 1e-12 else f"{value:.1e}"


def _deg(value: float, digits: int = 2) -> str:
    return f"{round(value, digits) + 0.0:.{digits}f}"


def _angles(q_deg) -> tuple[float, float, float, float, float]:
    q = np.radians(q_deg)
    g = yumi_pin.redundancy.arm_angle_geometry(q)
    return (
        math.degrees(yumi_pin.arm_angle(q, "abb", "z")),
        math.degrees(yumi_pin.arm_angle(q, "abb", "y")),
        math.degrees(yumi_pin.arm_angle(q, "seed", "axis1")),
        math.degrees(math.asin(g.e_sw @ g.h4)),
        float(g.h4 @ [0, 0, 1]),
    )


def robotstudio_table() -> str:
    lines = [
        "| # | q1..q7 (deg) | abb, z | RobotStudio, z | abb, y | RobotStudio, y | seed Eq. 14 | "
        "recorded: seed | tilt of h4 (deg) | h4 . e0 |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for i, (q_deg, rs_z, rs_y, rs_seed) in enumerate(ROBOTSTUDIO, start=1):
        abb_z, abb_y, seed, tilt, h4z = _angles(q_deg)
        joints = " ".join(map(_num, q_deg)) if len(set(q_deg)) > 1 else f"{_num(q_deg[0])} x7"
        lines.append(
            f"| {i} | {joints} | {_deg(abb_z)} | {rs_z:.2f} | {_deg(abb_y)} | {rs_y:.2f} | {_deg(seed)} | "
            f"{rs_seed:.2f} | {_deg(tilt)} | {_deg(h4z, 3)} |"
        )
    return "\n".join(lines)


def sweep_table() -> str:
    """q3 swept through pose 6: ABB's angle is continuous, the seed's jumps where h4 . e0 = 0."""
    lines = ["| q3 (deg) | abb, z (deg) | seed Eq. 14 (deg) | h4 . e0 |", "|---|---|---|---|"]
    for q3 in range(-9, 12, 2):
        q_deg = list(FIGURE_POSE)
        q_deg[2] = q3
        abb_z, _, seed, _, h4z = _angles(q_deg)
        lines.append(f"| {q3} | {_deg(abb_z)} | {_deg(seed)} | {_deg(h4z, 4)} |")
    return "\n".join(lines)


def singularity_table() -> str:
    """The algorithmic singularities at a few poses, with their measures."""
    poses = [
        ("RobotStudio pose 6", FIGURE_POSE),
        ("q2 = 0 (pose 6 otherwise)", (*FIGURE_POSE[:1], 0.0, *FIGURE_POSE[2:])),
        ("q6 = 0 (pose 6 otherwise)", (*FIGURE_POSE[:5], 0.0, *FIGURE_POSE[6:])),
        ("the augmentation example", AUGMENTATION_EXAMPLE),
        ("the seed's Fig. 4", yumi_pin.seed.paper_example("Fig4").q_deg),
    ]
    lines = [
        "| pose | reported | abs(q2) (deg) | abs(q6) (deg) | abs(dpsi/dq . n) | representation sine | "
        "label | to the third boundary (deg) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, q_deg in poses:
        q = np.radians(q_deg)
        found = yumi_pin.algorithmic_singularities(q)
        m = found.measures
        lim = yumi_pin.kinematic_limitation(q)
        lines.append(
            f"| {name} | {', '.join(found) or 'none'} | {_deg(math.degrees(m['shoulder']))} | "
            f"{_deg(math.degrees(m['wrist']))} | {_small(m['augmentation'])} | {m['representation']:.3f} | "
            f"{yumi_pin.config_label(q)} | {_deg(math.degrees(lim.distance))} |"
        )
    return "\n".join(lines)


#: The published IK solutions (deg) of one pose at one arm angle (docs/sources.md).
IK_SOLUTIONS = [_joints(r) for r in _rows("ik_solutions.csv")]


def ik_table() -> str:
    lines = [
        "| q1..q7 (deg) | within limits | abb, z (deg) | label (q2, q6, det J_-3) | to 3rd boundary (deg) |",
        "|---|---|---|---|---|",
    ]
    for q_deg in IK_SOLUTIONS:
        q = np.radians(q_deg)
        lim = yumi_pin.kinematic_limitation(q)
        lines.append(
            f"| {' '.join(map(_num, q_deg))} | {'yes' if yumi_pin.within_limits(q) else 'no'} | "
            f"{math.degrees(yumi_pin.arm_angle(q)):.4f} | {yumi_pin.config_label(q)} | "
            f"{_deg(math.degrees(lim.distance))} |"
        )
    return "\n".join(lines)


def cli_example() -> str:
    from contextlib import redirect_stdout
    from io import StringIO

    from yumi_pin.cli import main

    argv = ["arm-angle", *map(_num, FIGURE_POSE)]
    out = StringIO()
    with redirect_stdout(out):
        main(argv)
    return "```text\n$ yumi-pin " + " ".join(argv) + "\n" + out.getvalue().rstrip() + "\n```"


def fig4_table() -> str:
    """Following the self-motion from Fig. 4 to raise the arm angle: it stops at an extremum."""
    q = yumi_pin.seed.paper_example("Fig4").q
    head = "| arm angle turned (deg) | d psi/dq . n (rad/rad) | joint 3 in n | det J_-3 |"
    lines = [head + " to the third boundary (deg) |", "|---|---|---|---|---|"]
    for turned in (0.0, 0.1, 0.15, 0.156):
        x = yumi_pin.move_arm_angle(q, math.radians(turned), max_step=math.radians(0.01)) if turned else q
        boundary = _deg(math.degrees(yumi_pin.kinematic_limitation(x).distance), 3)
        lines.append(
            f"| {turned:g} | {yumi_pin.redundancy.arm_angle_rate(x):.4f} | "
            f"{yumi_pin.kinematics.null_space(x)[2, 0]:.4f} | "
            f"{yumi_pin.singularities.jacobian_minor(x, 3):.4f} | {boundary} |"
        )
    try:
        yumi_pin.move_arm_angle(q, math.radians(10))
        up = "reached"
    except yumi_pin.ArmAngleError as exc:
        up = str(exc).split(" (d psi")[0]  # the measure's last digits depend on where the search stopped
    down = yumi_pin.move_arm_angle(q, math.radians(-10))
    lines.append("")
    lines.append(f"`move_arm_angle(fig4, +10 deg)`: {up}.")
    lines.append("")
    lines.append(
        f"`move_arm_angle(fig4, -10 deg)`: reached, q = ({', '.join(_deg(v) for v in np.degrees(down))}) deg."
    )
    return "\n".join(lines)


TABLES = {
    "robotstudio": robotstudio_table,
    "sweep": sweep_table,
    "singularities": singularity_table,
    "ik": ik_table,
    "cli": cli_example,
    "fig4": fig4_table,
}


# --- the figure ------------------------------------------------------------------------------------


def _off(point: np.ndarray, dx: float, dy: float) -> tuple[float, float]:
    """A point of the drawing moved by (dx, dy) pixels."""
    return float(point[0] + dx), float(point[1] + dy)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


class _Svg:
    def __init__(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self.items: list[str] = []

    def add(self, item: str) -> None:
        self.items.append(item)

    def text(self, x, y, s, size=13, anchor="start", color="#222", style="") -> None:
        self.add(
            f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" text-anchor="{anchor}" fill="{color}" '
            f'font-family="Helvetica, Arial, sans-serif"{style}>{s}</text>'
        )

    def line(self, a, b, color="#222", width=2.0, dash="", marker=False) -> None:
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        if marker:
            extra += f' marker-end="url(#arrow-{color.strip("#")})"'
        self.add(
            f'<line x1="{a[0]:.1f}" y1="{a[1]:.1f}" x2="{b[0]:.1f}" y2="{b[1]:.1f}" stroke="{color}" '
            f'stroke-width="{width}" stroke-linecap="round"{extra}/>'
        )

    def polygon(self, points, fill, opacity=0.25, stroke="none") -> None:
        pts = " ".join(f"{p[0]:.1f},{p[1]:.1f}" for p in points)
        self.add(f'<polygon points="{pts}" fill="{fill}" fill-opacity="{opacity}" stroke="{stroke}"/>')

    def dot(self, p, r=4.0, color="#222") -> None:
        self.add(f'<circle cx="{p[0]:.1f}" cy="{p[1]:.1f}" r="{r}" fill="{color}"/>')

    def render(self, colors: list[str]) -> str:
        markers = "".join(
            f'<marker id="arrow-{c.strip("#")}" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
            f'markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="{c}"/></marker>'
            for c in colors
        )
        body = "\n".join(self.items)
        return (
            f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{self.height}" '
            f'viewBox="0 0 {self.width} {self.height}">\n<defs>{markers}</defs>\n'
            f'<rect width="100%" height="100%" fill="white"/>\n{body}\n</svg>\n'
        )


BLUE, ORANGE, RED, GREEN, GREY, PURPLE = "#1f77b4", "#ff7f0e", "#d62728", "#2ca02c", "#555555", "#9467bd"


def figure() -> str:
    """The SVG of the two-panel figure (deterministic text)."""
    q = np.radians(FIGURE_POSE)
    g = yumi_pin.redundancy.arm_angle_geometry(q)
    dh = yumi_pin.kinematics.frames(q)
    joints = yumi_pin.kinematics.joint_placements(q)
    psi = yumi_pin.arm_angle(q, "abb", "z")
    phi = yumi_pin.arm_angle(q, "seed", "axis1")
    svg = _Svg(1000, 560)

    # (a) oblique orthographic view, fitted to the left half
    s, w, e_sw, e_r = g.shoulder, g.wcp, g.e_sw, g.reference
    length = np.linalg.norm(w - s)
    n = _unit(np.cross(e_r, e_sw))
    across = np.cross(e_sw, n)  # in the reference plane, normal to SW
    view = _unit(0.8 * n + 0.6 * across + 0.15 * e_sw)  # towards the viewer: both planes at an angle
    right = _unit(np.cross([0.0, 0.0, 1.0], view))
    up = np.cross(view, right)
    ref_quad = [s - 0.05 * e_sw - 0.1 * across, s + 1.15 * length * e_sw - 0.1 * across]
    ref_quad += [ref_quad[1] + 0.2 * across, ref_quad[0] + 0.2 * across]
    elbow = dh[3][:3, 3]  # on joint axis 4
    in_plane = _unit(np.cross(g.h4, e_sw))
    along = _unit(e_sw - (e_sw @ g.h4) * g.h4)
    arm_quad = [
        elbow + a * along + b * in_plane
        for a, b in [(-0.16, -0.07), (0.16, -0.07), (0.16, 0.07), (-0.16, 0.07)]
    ]
    chain = [dh[0][:3, 3]]
    for i in range(7):
        chain += [joints[i][:3, 3], dh[i + 1][:3, 3]]
    flat = np.array([[v @ right, -(v @ up)] for v in [*ref_quad, *arm_quad, *chain]])
    low, high = flat.min(axis=0), flat.max(axis=0)
    scale = min(440 / (high[0] - low[0]), 470 / (high[1] - low[1]))
    offset = np.array([30.0, 60.0]) - scale * low + (np.array([440, 470]) - scale * (high - low)) / 2

    def p(v: np.ndarray) -> np.ndarray:
        return offset + scale * np.array([v @ right, -(v @ up)])

    svg.polygon([p(v) for v in ref_quad], BLUE, 0.15, BLUE)
    svg.polygon([p(v) for v in arm_quad], ORANGE, 0.22, ORANGE)
    svg.line(p(chain[0]), p(s), GREY, 7)  # the base column up to the shoulder
    for a, b in itertools.pairwise(chain[1:]):
        svg.line(p(a), p(b), "#333", 4)
    svg.line(p(s - 0.05 * e_sw), p(s + 1.2 * length * e_sw), GREEN, 1.5, "6,4")
    svg.line(p(s), p(s + 0.17 * e_r), BLUE, 2.5, marker=True)
    svg.line(p(elbow), p(elbow + 0.16 * g.h4), RED, 2.5, marker=True)
    for point, label, dx, dy in [(s, "S", -20, 5), (w, "W (WCP)", 10, 18)]:
        svg.dot(p(point))
        svg.text(*_off(p(point), dx, dy), label, 14)
    svg.dot(p(elbow), 3, RED)
    svg.text(*_off(p(s + 0.17 * e_r), -8, -6), "e_r = z (axis 1)", 13, "end", BLUE)
    svg.text(*_off(p(elbow), 40, 34), "h4 (joint axis 4, at the elbow)", 13, color=RED)
    svg.text(*_off(p(ref_quad[0]), -6, 16), "reference plane (S, W, e_r)", 13, "end", BLUE)
    svg.text(*_off(p(arm_quad[1]), 6, 14), "arm plane (normal h4)", 13, color=ORANGE)
    svg.text(*_off(p(s + 1.2 * length * e_sw), -8, 4), "SW", 13, "end", GREEN)
    title = f"(a) RobotStudio pose 6: q = ({', '.join(map(_num, FIGURE_POSE))}) deg"
    svg.text(20, 28, title, 15, style=' font-weight="bold"')

    # (b) the view along SW, from S towards W
    x = n  # reference-plane normal: x of ABB's convention, n of the seed's
    y = np.cross(e_sw, x)
    c, radius = np.array([760.0, 230.0]), 140.0

    def q2d(v: np.ndarray) -> np.ndarray:
        return c + radius * np.array([v @ x, -(v @ y)])

    svg.add(f'<circle cx="{c[0]}" cy="{c[1]}" r="{radius}" fill="none" stroke="#bbb" stroke-width="1"/>')
    svg.line(_off(c, 0, radius + 20), _off(c, 0, -radius - 20), BLUE, 2)
    svg.text(c[0] - 8, c[1] + radius + 18, "reference plane, edge-on", 13, "end", BLUE)
    svg.line(c, q2d(x * 1.2), GREY, 1.5, marker=True)
    svg.text(*_off(q2d(x * 1.2), 6, 4), "x = n", 13, color=GREY)
    svg.line(c, q2d(y * 1.2), GREY, 1.5, marker=True)
    svg.text(*_off(q2d(y * 1.2), 8, 4), "y = e_SW x x", 13, color=GREY)
    h4p = g.h4 - (g.h4 @ e_sw) * e_sw
    svg.line(c, q2d(_unit(h4p)), RED, 2.5, marker=True)
    svg.text(*_off(q2d(_unit(h4p)), 8, -4), "h4, projected", 13, color=RED)

    def arc(angle: float, r: float, color: str, label: str) -> None:
        end = c + r * np.array([math.cos(angle), -math.sin(angle)])
        sweep = 0 if angle > 0 else 1
        svg.add(
            f'<path d="M{c[0] + r:.1f},{c[1]:.1f} A{r},{r} 0 0,{sweep} {end[0]:.1f},{end[1]:.1f}" '
            f'fill="none" stroke="{color}" stroke-width="2"/>'
        )
        svg.text(
            c[0] + (r + 6) * math.cos(angle / 2) + 2,
            c[1] - (r + 6) * math.sin(angle / 2) + 5,
            label,
            14,
            color=color,
        )

    arc(psi, 80, RED, "psi")
    seed_ray = c + radius * np.array([math.cos(phi), -math.sin(phi)])
    svg.line(c, seed_ray, PURPLE, 2, "6,4")
    arc(phi, 105, PURPLE, "phi")
    svg.text(c[0], c[1] + radius + 50, f"psi (RobotStudio) = {math.degrees(psi):+.2f} deg", 14, "middle", RED)
    svg.text(
        c[0], c[1] + radius + 70, f"phi (seed, Eq. 14) = {math.degrees(phi):+.2f} deg", 14, "middle", PURPLE
    )
    tilt = math.degrees(math.asin(g.e_sw @ g.h4))
    svg.text(
        c[0],
        c[1] + radius + 98,
        f"h4 leans {abs(tilt):.1f} deg out of this plane and h4 . e0 = {g.h4[2]:.3f} &lt; 0,",
        13,
        "middle",
    )
    svg.text(c[0], c[1] + radius + 116, "so the seed's sign factor turns phi the other way.", 13, "middle")
    svg.text(
        540,
        28,
        "(b) looking along SW, from S towards W (e_SW into the page)",
        15,
        style=' font-weight="bold"',
    )
    return svg.render([BLUE, RED, GREY])


def outputs() -> dict[Path, str]:
    """The page and the figure as the code makes them now."""
    return {PAGE: pages.render(PAGE, TABLES), FIGURE: figure()}


def stale() -> list[str]:
    """Files of the page that differ from what the code generates now."""
    return pages.stale(outputs())


if __name__ == "__main__":
    raise SystemExit(pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name))
