"""Generate ``docs/seed-audit.md`` (the audit of the seed's claims), the README's comparison of YuMi
with the iiwa, and the atlas figures in ``docs/images/``.

Every figure comes from running a ``yumi-pin`` command (its ``--json`` output, parsed here); the
document shows each command, what it printed and the verdict that follows from those numbers. Run
``.venv/bin/python docs/audit_page.py`` to rewrite the page, the README block and the plots;
``--check`` only compares the text (a test runs that, so the audit cannot go stale).
"""

from __future__ import annotations

import json
import math
import shlex
import sys
from contextlib import redirect_stdout
from io import StringIO
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pages  # docs/pages.py, beside this script

import yumi_pin
from yumi_pin.cli import main as cli
from yumi_pin.cli.args import fixed
from yumi_pin.kinematics import as_state
from yumi_pin.seed import paper_example
from yumi_pin.singularities import nearest_with_circuits

HERE = Path(__file__).resolve().parent
PAGE = HERE / "seed-audit.md"
README = HERE.parent / "README.md"
IMAGES = HERE / "images"
ATLAS = ("--samples", "300", "--seed", "0")
LOWEST = ("--starts", "64", "--seed", "0")
#: Table 4 as printed: joint -> the angle (deg) that makes its sine or cosine vanish; free joints 30 deg
TABLE4 = {
    "A": ("sin q2 = 0, cos q3 = 0", {2: 0, 3: 90}, 5),
    "B": ("sin q4 = 0", {4: 0}, 5),
    "C": ("cos q5 = 0, sin q6 = 0", {5: 90, 6: 0}, 5),
    "D": ("sin q2 = 0, sin q6 = 0", {2: 0, 6: 0}, 5),
    "AB": ("sin q2 = 0, cos q3 = 0; sin q4 = 0", {2: 0, 3: 90, 4: 0}, 4),
    "AD": ("sin q2 = 0, cos q3 = 0; cos q5 = 0, sin q6 = 0", {2: 0, 3: 90, 5: 90, 6: 0}, 4),
    "BC": ("sin q4 = 0, sin q6 = 0; sin q4 = 0", {4: 0, 6: 0}, 4),
    "ABCD": (
        "sin q2 = 0, cos q3 = 0, sin q4 = 0; cos q5 = 0, sin q6 = 0",
        {2: 0, 3: 90, 4: 0, 5: 90, 6: 0},
        3,
    ),
}
_MEMO: dict[tuple[str, ...], object] = {}


def run(*argv: str):
    """``yumi-pin ARGV`` with ``--json``: its exit code and parsed output (memoised)."""
    key = tuple(argv)
    if key not in _MEMO:
        out = StringIO()
        with redirect_stdout(out):
            code = cli([*argv, "--json"])
        _MEMO[key] = (code, json.loads(out.getvalue()))
    return _MEMO[key]


def command(*argv: str) -> str:
    return "yumi-pin " + " ".join(shlex.quote(a) for a in argv)


def deg(values, digits: int = 2) -> str:
    return "(" + ", ".join(fixed(v, digits) for v in values) + ")"


def pose_args(q_deg) -> list[str]:
    return [fixed(v, 2) for v in q_deg]


def fig(x: float, digits: int = 3) -> str:
    return f"{x:.{digits}g}"


class Claim:
    """One row of the audit: where the seed says it, what it says, the commands, the figures and the "
    "verdict."""

    def __init__(self, where: str, says: str) -> None:
        self.where, self.says = where, says
        self.commands: list[str] = []
        self.figures: list[str] = []
        self.verdict = ""
        self.correction = ""

    def run(self, *argv: str, note: str = ""):
        """``yumi-pin ARGV --json`` (:func:`run`), its command line recorded with ``note``."""
        self.commands.append(command(*argv, "--json") + (f"   # {note}" if note else ""))
        return run(*argv)

    def markdown(self, number: int) -> str:
        lines = [f"### {number}. {self.says}", "", f"*{self.where}.*", "", "```"]
        lines += self.commands
        lines += ["```", ""]
        lines += [f if f.startswith("  - ") else f"- {f}" for f in self.figures]
        lines += [
            "",
            f"**Verdict: {self.verdict}.**" + (f" {self.correction}" if self.correction else ""),
            "",
        ]
        return "\n".join(lines)


# ---- YuMi ---------------------------------------------------------------------------------------


def examples() -> Claim:
    c = Claim(
        "Tables 2 and 3, Section 3.3 and Fig. 4", "Each example pose is in its case (and Fig. 4 in none)"
    )
    code, rows = c.run("tables")
    agree = sum(r["agrees"] for r in rows)
    worst = max(r["distance_deg"] for r in rows if r["case"] != "Fig4")
    c.figures.append(f"{agree} of {len(rows)} printed poses agree with the seed (exit code {code}).")
    c.figures.append(
        f"The printed poses lie at most {worst:.4f} deg from the exactly singular pose of their case "
        "(the seed prints joints to 0.01 deg)."
    )
    c.verdict = "holds" if agree == len(rows) and code == 0 else "does not hold"
    return c


def category_c() -> Claim:
    c = Claim("Section 3.3", "Category C: an example has q3 = q5 = 0 and q4 = -71.42 deg")
    ex = paper_example("C")
    argv = ["classify", *pose_args(ex.q_deg)]
    _, d = c.run(*argv)
    q4 = d["nearest_deg"][3]
    c.figures.append(
        f"Rank {d['rank']}, cases {', '.join(d['cases'])}; the exactly singular pose is "
        f"{d['distance_deg']:.4f} deg away, with q3 = {d['nearest_deg'][2]:.4f}, q4 = {q4:.4f}, "
        f"q5 = {d['nearest_deg'][4]:.4f} deg."
    )
    ok = d["rank"] == 5 and d["cases"] == ["C"] and abs(q4 + 71.42) < 0.005
    c.verdict = "holds" if ok else "does not hold"
    if ok:
        c.correction = f"To four decimals q4 = {q4:.4f} deg."
    return c


def _c_plus_17() -> tuple[np.ndarray, int]:
    """The pose nearest the seed's C example where C's circuits and L1 = L7 all hold, and its rank."""
    x = np.array(yumi_pin.classify(paper_example("C").q).nearest)
    sets = tuple(sorted({*yumi_pin.YUMI.cases.get("C").circuits, (1, 7)}))
    sol = nearest_with_circuits(as_state(x), sets)
    return np.degrees(sol.q), sol.converged


def combinations() -> Claim:
    c = Claim(
        "Section 3.4",
        "The combinations {A1a, A1b}, {A1b, A4a}, {A1b, A3a}, and C with L1 = L7, lose two DOFs (rank 4)",
    )
    poses = {
        "{A1a, A1b}": (30, 0, 30, -90, 30, 0, 30),
        "{A1b, A4a}": (30, 0, 110.57, -107.81, 69.27, 0, 30),
        "{A1b, A3a}": (30, 0, 99.09, 34.29, -80.53, 0, 30),
    }
    ranks = {}
    for name, q in poses.items():
        argv = ["classify", *pose_args(q)]
        _, d = c.run(*argv, note=name)
        ranks[name] = d["rank"]
        c.figures.append(f"{name} at {deg(q)} deg: rank {d['rank']}, cases {', '.join(d['cases'])}.")
    q17, converged = _c_plus_17()
    # to 10 decimals (rad): the last digits of the solve are rounding, other on another machine
    argv = ["classify", "--rad", "--tol-deg", "1e-6", *[fixed(v, 10) for v in np.radians(q17)]]
    _, d = c.run(*argv, note="C with L1 = L7")
    c.figures.append(
        f"C with L1 = L7: the nearest pose to the seed's C example where both hold is {deg(q17)} deg "
        f"(solve converged: {converged}); there J has rank {d['rank']}, with circuits "
        + ", ".join("{" + ",".join(map(str, s)) + "}" for s in d["circuits"])
        + ": L1 = L7 makes C's four coplanar axes no longer a minimal dependent set, so the pose is in the "
        "closure of C but not labelled C (`listed: false`)."
    )
    held = [n for n, r in ranks.items() if r == 4]
    c17 = d["rank"] == 4
    c.verdict = "holds" if len(held) == 3 and c17 else "holds with a correction"
    if len(held) == 3 and not c17:
        c.correction = (
            f"The three pairs have rank 4 as the seed says. Adding L1 = L7 to C gives rank {d['rank']}, "
            "not 4: "
            "once L1 and L7 coincide, L1, L3, L5 are three lines in one plane (independent) and L2, L4, L6 "
            "three parallel lines in another, so the six distinct axes span five dimensions."
        )
    return c


def lowest_rank_yumi() -> tuple[Claim, Claim]:
    argv = ["lowest-rank", "--arm", "yumi", *LOWEST]
    _, d = run(*argv)
    best = {s["k"]: s for s in d["searches"]}
    rank4 = best[2]
    rank3 = best[3]
    a = Claim("Section 6.1", "The rank of YuMi's Jacobian is always greater than four")
    a.commands.append(command(*argv, "--json"))
    a.figures.append(
        f"From {d['starts']} random starts the search reaches rank {d['rank']} "
        f"({rank4['reached']} starts reach rank 4; e.g. {deg(rank4['q_deg'])} deg)."
    )
    a.figures.append("The seed's own combinations of Section 3.4 (claim 3) have rank 4.")
    a.verdict = "does not hold as worded" if d["rank"] <= 4 else "holds"
    a.correction = (
        "The rank is never below four: 'greater than four' should read 'at least four', which is what "
        "the sentence goes on to say (YuMi loses at most two DOFs)."
    )
    b = Claim("Sections 3.4, 6.1 and 7", "YuMi never loses three DOFs (rank 3 is impossible)")
    b.commands.append(command(*argv, "--json"))
    b.figures.append(
        f"Minimising the sum of the three smallest singular values of the balanced screws from "
        f"{d['starts']} starts, no start reaches rank 3: the smallest sum found is {fig(rank3['best'])} "
        f"(the rank-4 search reaches {fig(rank4['best'])})."
    )
    b.verdict = "holds (the search finds no rank-3 pose)" if rank3["reached"] == 0 else "does not hold"
    return a, b


def s2_to_s5() -> Claim:
    c = Claim("Section 3.4", "Joint screws S2, S3, S4 and S5 can never be linearly dependent")
    argv = ["lowest-rank", "--arm", "yumi", "--joints", "2,3,4,5", *LOWEST]
    _, d = c.run(*argv)
    best = {s["k"]: s for s in d["searches"]}[1]
    if d["rank"] < d["full_rank"]:
        c.figures.append(
            f"From {d['starts']} starts, {best['reached']} reach rank {d['rank']} of {d['full_rank']}; "
            "e.g. at "
            f"{deg(d['q_deg'])} deg the circuits are "
            + " ".join("{" + ",".join(map(str, x)) + "}" for x in d["circuits"])
            + "."
        )
    else:
        c.figures.append(
            f"From {d['starts']} starts the smallest singular value of the four balanced screws never falls "
            f"below {fig(best['best'])}; lowest rank {d['rank']} of {d['full_rank']}."
        )
    c.verdict = "holds" if d["rank"] == d["full_rank"] else "does not hold"
    if d["rank"] < d["full_rank"]:
        c.correction = (
            "At q4 = -90 deg axes 3 and 5 coincide (the seed's own A1a and B1a), so S3 = S5 and the four "
            "are dependent. The seed uses this to argue that YuMi never loses three DOFs; that conclusion "
            "still holds by the search of claim 5, only not by this argument."
        )
    return c


#: The atlases the audit quotes, by the name they are kept under in docs/data (:func:`pages.stored`).
ATLASES = {
    f"atlas-{arm}": (lambda arm=arm: run("atlas", "--arm", arm, *ATLAS)[1]) for arm in ("yumi", "iiwa")
}


def _atlas(arm: str):
    """``yumi-pin atlas --arm ARM`` (300 starts, seed 0), as kept in docs/data."""
    return pages.stored(f"atlas-{arm}", ATLASES[f"atlas-{arm}"])


def q2_q6() -> Claim:
    c = Claim(
        "Section 5",
        "All but one of the actual kinematic singularities require q2 = 0 (category A) or q6 = 0 (B)",
    )
    argv = ["atlas", "--arm", "yumi", *ATLAS]
    d = _atlas("yumi")
    c.commands.append(command(*argv, "--json"))
    total = d["singular"]
    needs = 0
    lines = []
    for f in d["unlisted_families"]:
        circuits = [tuple(x) for x in f["circuits"]]
        shoulder, wrist = (1, 3) in circuits, (5, 7) in circuits
        needs += f["count"] if (shoulder or wrist) else 0
        if shoulder:
            where = "q2 = 0 (L1 = L3)"
        elif wrist:
            where = "q6 = 0 (L5 = L7)"
        elif (3, 5) in circuits:
            where = "neither: L3 = L5 (q4 = -90 deg)"
        else:
            where = "neither: no five axes dependent, all seven in one linear complex"
        lines.append(
            f"{f['count']} ({100 * f['fraction']:.1f}%): rank {f['rank']}, circuits "
            + " ".join("{" + ",".join(map(str, x)) + "}" for x in f["circuits"])
            + f"; {where}; e.g. {deg(f['example_deg'])} deg"
        )
    listed = {k: v["count"] for k, v in d["cases"].items() if v["count"]}
    in_ab = sum(v["count"] for k, v in d["cases"].items() if k[0] in "AB")
    # a listed landing is in A or B (q2 = 0 or q6 = 0), or in C (neither)
    a_or_b = total - d["unlisted"] - d["cases"]["C"]["count"]
    neither = total - a_or_b - needs
    c.figures.append(
        f"{total} singular landings of {d['samples']} random starts; "
        f"{total - d['unlisted']} in the seed's cases ({', '.join(f'{k} {v}' for k, v in listed.items())}; "
        f"a landing in A1b is in B1b too, {in_ab} case labels in all), "
        f"{d['unlisted']} ({100 * d['unlisted_fraction']:.1f}%) in none of them:"
    )
    c.figures += [f"  - {x}" for x in lines]
    c.figures.append(
        f"So {neither} of {total} singular landings ({100 * neither / total:.1f}%) need neither q2 = 0 "
        "nor q6 = 0."
    )
    c.verdict = "does not hold"
    c.correction = (
        "The seed's cases are dependencies of at most five screws (categories A and B add one to L1 = L3 "
        "or L5 = L7). A 7R arm is also singular wherever all seven axes belong to one linear complex with "
        "no five of them dependent (every six of them dependent), and for YuMi that needs "
        "neither q2 = 0 nor q6 = 0; with L1 = L3, L5 = L7 or L3 = L5 it is enough that the other six axes "
        "belong to a linear complex. Corrected: the singular poses with q2 = 0 or q6 = 0 are categories A "
        "and B and the two families {L1 = L3 or L5 = L7, six axes in a linear complex}; most singular poses "
        "(above) require neither."
    )
    return c


def avoidability() -> Claim:
    c = Claim(
        "Section 4.3",
        "The only poses that cannot be reached at a non-singular joint position are those with two of "
        "q2 = 0, q4 = -90 deg, q6 = 0",
    )
    rows = []
    for case in ("A1a", "A1b", "B1a", "A2a", "B3b"):
        argv = ["escape", *pose_args(paper_example(case).q_deg)]
        _, d = c.run(*argv, note=case)
        rows.append((case, d))
        c.figures.append(
            f"{case}: "
            + (f"escaped by {d['motion']}" if d["escaped"] else "not escaped")
            + f", {d['singular_distance_deg']:.2f} deg from the nearest singular pose after "
            f"{d['joint_motion_deg']:.2f} deg of joint motion."
        )
    two = [d for case, d in rows if case in ("A1a", "A1b", "B1a")]
    jumped = all(d["escaped"] and d["motion"] == "another solution" for d in two)
    c.verdict = "does not hold as worded" if jumped else "holds"
    if jumped:
        c.correction = (
            "With two of the three conditions no self-motion leaves the singular set (the seed is right "
            "about the self-motion), but each of these poses has another inverse-kinematics solution that "
            "is not singular: the pose can be reached at a non-singular joint position, only not by a "
            "self-motion from the singular one."
        )
    return c


def category_c_arm_angle() -> Claim:
    c = Claim(
        "Section 4.3",
        "In category C it is generally possible to rotate the arm angle and leave the singularity",
    )
    x = np.degrees(np.array(yumi_pin.classify(paper_example("C").q).nearest))
    rng = np.random.default_rng(0)
    poses = [x]
    for _ in range(3):
        q = x.copy()
        for j in (0, 1, 5, 6):
            q[j] = rng.uniform(math.degrees(yumi_pin.YUMI.lower[j]), math.degrees(yumi_pin.YUMI.upper[j]))
        poses.append(q)
    left = 0
    for q in poses:
        argv = ["escape", "--no-jump", "--clearance", "0.1", *[f"{v:.6f}" for v in q]]
        _, d = c.run(*argv)
        left += bool(d["escaped"])
        c.figures.append(
            f"C at {deg(q)} deg: "
            + ("the arm angle leaves" if d["escaped"] else "no self-motion gets")
            + " 0.1 deg from the singular set."
        )
    argv = ["escape", *[f"{v:.6f}" for v in x]]
    _, d = c.run(*argv)
    c.figures.append(
        f"With other solutions allowed, the seed's C pose escapes by {d['motion']} to "
        f"{d['singular_distance_deg']:.2f} deg from the nearest singular pose."
    )
    c.verdict = "does not hold" if left == 0 else "holds"
    if left == 0:
        c.correction = (
            "At the exact C poses tried (q3 = q5 = 0, q4 = C's, the other joints random) no arm-angle "
            "self-motion moves the arm even 0.1 deg off the singular set: the pose's inverse kinematics "
            "has no "
            "solution near it at a slightly different arm angle. C is left by another solution of the pose."
        )
    return c


def figure_4() -> Claim:
    c = Claim("Section 5 and Fig. 4", "The 'kinematic limitation' of Fig. 4 is not a singularity")
    ex = paper_example("Fig4")
    argv = ["classify", *pose_args(ex.q_deg)]
    _, d = c.run(*argv)
    c.figures.append(
        f"Rank {d['rank']}, singular {d['singular']}; the nearest singular pose found is "
        f"{d['singular_distance_deg']:.2f} deg away."
    )
    c.verdict = "holds" if not d["singular"] else "does not hold"
    return c


# ---- the iiwa ------------------------------------------------------------------------------------


def table4() -> list[Claim]:
    out = []
    for case, (conditions, values, rank) in TABLE4.items():
        q = [30.0] * 7
        for j, v in values.items():
            q[j - 1] = float(v)
        c = Claim("Section 6, Table 4", f"iiwa case {case} ({conditions}) has rank {rank}")
        argv = ["classify", "--arm", "iiwa", *pose_args(q)]
        _, d = c.run(*argv)
        c.figures.append(
            f"At {deg(q, 0)} deg (free joints 30 deg, as in Fig. 5): rank {d['rank']}, cases "
            f"{', '.join(d['cases'])}, circuits "
            + " ".join("{" + ",".join(map(str, s)) + "}" for s in d["circuits"])
        )
        if d["rank"] == rank:
            c.verdict = "holds"
            if case == "AD":
                c.verdict = "holds with a correction"
                c.correction = (
                    "The conditions printed are A's and C's (which imply D's): the row is A and C together, "
                    "rank 4 as printed."
                )
        else:
            c.verdict = "does not hold"
            fixes = {
                "AB": "q2 = q4 = 0 puts axes 1, 3 and 5 on one line (the arm straight through the shoulder): "
                "rank 5, whatever q3. B's rank-4 combination is B with D (q2 = q4 = q6 = 0: axes 1, 3, 5, 7 "
                "on one line), the catalogue's BD.",
                "BC": "q4 = q6 = 0 puts axes 3, 5 and 7 on one line: rank 5 (cos q5 = 0 changes nothing). "
                "The rank-4 combination of B is BD (q2 = q4 = q6 = 0).",
                "ABCD": "With every condition as printed, axes 1, 3, 5, 7 coincide and axis 4 is normal "
                "to the "
                "plane of 2 and 6: rank 4 (a BD pose). Rank 3 needs sin q3 = sin q5 = 0 instead of cos: "
                "axes 2, 4, 6 parallel in the plane of the common line (KUKA's zero position); checked "
                "below.",
            }
            c.correction = f"Rank {d['rank']}, not {rank}: " + fixes.get(case, "")
        out.append(c)
    fixed_q = [30.0, 0.0, 0.0, 0.0, 0.0, 0.0, 30.0]
    c = Claim("Section 6, Table 4 (corrected)", "iiwa case ABCD with sin q3 = sin q5 = 0 has rank 3")
    argv = ["classify", "--arm", "iiwa", *pose_args(fixed_q)]
    _, d = c.run(*argv)
    c.figures.append(f"At {deg(fixed_q, 0)} deg: rank {d['rank']}, cases {', '.join(d['cases'])}.")
    c.verdict = "holds" if d["rank"] == 3 else "does not hold"
    out.append(c)
    return out


def iiwa_dofs() -> Claim:
    c = Claim("Section 6.1", "The iiwa can lose one, two or three DOFs")
    argv = ["lowest-rank", "--arm", "iiwa", *LOWEST]
    _, d = c.run(*argv)
    c.commands.append(command("atlas", "--arm", "iiwa", *ATLAS, "--json"))
    a = _atlas("iiwa")
    c.figures.append(
        f"The search reaches rank {d['rank']} (lost {6 - d['rank']} DOFs) at {deg(d['q_deg'])} deg; "
        f"the atlas's landings: " + ", ".join(f"rank {r}: {n}" for r, n in a["ranks"].items()) + "."
    )
    c.verdict = "holds" if d["rank"] == 3 else "does not hold"
    return c


def iiwa_avoidability() -> Claim:
    c = Claim(
        "Section 6.2", "In the iiwa too, the self-motion that escapes cases A and C is not the arm angle"
    )
    escaped = []
    for case, q in (("A", (30, 0, 90, 30, 30, 30, 30)), ("C", (30, 30, 30, 30, 90, 0, 30))):
        argv = ["escape", "--arm", "iiwa", *pose_args(q)]
        _, d = c.run(*argv, note=case)
        tried = ", ".join(f"{k} {'-' if v is None else f'{v:.2f} deg'}" for k, v in d["attempts_deg"].items())
        c.figures.append(f"{case}: escaped by {d['motion']}; joint motion to 5 deg clear: {tried}.")
        escaped.append(d)
    counter = all(d["motion"].endswith("self-motion") for d in escaped)
    both = all(all(v is not None for v in d["attempts_deg"].values()) for d in escaped)
    c.verdict = "holds with a correction" if counter and both else ("holds" if counter else "does not hold")
    if counter and both:
        c.correction = (
            "The counter-rotation of the coincident axes (1-3 for A, 5-7 for C) escapes with the least joint "
            "motion, as the seed says, but changing the arm angle escapes too."
        )
    return c


def comparison() -> Claim:
    c = Claim("Section 6", "The iiwa has fewer kinematic singularities than YuMi, and simpler ones")
    y, k = _atlas("yumi"), _atlas("iiwa")
    c.commands += [
        command("atlas", "--arm", "yumi", *ATLAS, "--json"),
        command("atlas", "--arm", "iiwa", *ATLAS, "--json"),
    ]
    c.figures.append(
        f"YuMi: {y['unlisted']} of {y['singular']} singular landings "
        f"({100 * y['unlisted_fraction']:.1f}%) are in "
        f"none of the seed's 22 cases, in {len(y['unlisted_families'])} families."
    )
    c.figures.append(
        f"iiwa: {k['unlisted']} of {k['singular']} ({100 * k['unlisted_fraction']:.1f}%) outside Table 4's "
        "cases as corrected here."
    )
    c.verdict = "holds" if k["unlisted"] == 0 and y["unlisted"] > 0 else "does not hold"
    return c


def claims() -> list[Claim]:
    a, b = lowest_rank_yumi()
    return [
        examples(),
        category_c(),
        combinations(),
        a,
        b,
        s2_to_s5(),
        q2_q6(),
        avoidability(),
        category_c_arm_angle(),
        figure_4(),
        *table4(),
        iiwa_dofs(),
        iiwa_avoidability(),
        comparison(),
    ]


def audit() -> str:
    found = claims()
    rows = ["| # | Where | Claim | Verdict |", "|---|---|---|---|"]
    rows += [f"| {i} | {c.where} | {c.says} | {c.verdict} |" for i, c in enumerate(found, start=1)]
    body = [c.markdown(i) for i, c in enumerate(found, start=1)]
    return "\n".join(rows) + "\n\n" + "\n".join(body).rstrip()


def comparison_table() -> str:
    """The README's YuMi-iiwa comparison, from the two atlases and the two rank searches."""
    y, k = _atlas("yumi"), _atlas("iiwa")
    ry = run("lowest-rank", "--arm", "yumi", *LOWEST)[1]
    rk = run("lowest-rank", "--arm", "iiwa", *LOWEST)[1]

    def top(d: dict) -> str:
        counts = sorted(((v["count"], n) for n, v in d["cases"].items() if v["count"]), reverse=True)[:4]
        return ", ".join(f"{n} {100 * m / d['singular']:.0f}%" for m, n in counts)

    def ranks(d: dict) -> str:
        return ", ".join(f"{n} at rank {r}" for r, n in sorted(d["ranks"].items(), reverse=True))

    lines = [
        f"| From `yumi-pin atlas --samples {ATLAS[1]} --seed {ATLAS[3]}` and `yumi-pin lowest-rank` | "
        "YuMi (IRB 14050) | KUKA iiwa 14 R820 |",
        "|---|---|---|",
        f"| cases in the catalogue | {len(y['cases'])} (the seed's Tables 2-3, C) | {len(k['cases'])} "
        "(Table 4, corrected) |",
        f"| singular landings | {y['singular']} of {y['samples']} | {k['singular']} of {k['samples']} |",
        f"| most frequent cases | {top(y)} | {top(k)} |",
        f"| `unlisted_fraction` (in none of the cases) | {100 * y['unlisted_fraction']:.1f}% | "
        f"{100 * k['unlisted_fraction']:.1f}% |",
        f"| ranks of the landings | {ranks(y)} | {ranks(k)} |",
        f"| lowest rank (search) / most DOFs lost | {ry['rank']} / {6 - ry['rank']} | {rk['rank']} / "
        f"{6 - rk['rank']} |",
    ]
    return "\n".join(lines)


def plots() -> None:
    """The atlas figures of docs/images (not compared by --check: PNG bytes vary with matplotlib)."""
    out = StringIO()
    with redirect_stdout(out):
        cli(["atlas", "--arm", "yumi,iiwa", *ATLAS, "--out", str(IMAGES), "--quiet"])
    for name in ("atlas-yumi.json", "atlas-iiwa.json"):
        (IMAGES / name).unlink()


BLOCKS = {"audit": audit}


def outputs() -> dict[Path, str]:
    return {PAGE: pages.render(PAGE, BLOCKS), README: pages.render(README, {"comparison": comparison_table})}


def stale() -> list[str]:
    return pages.stale(outputs())


if __name__ == "__main__":
    code = pages.main(None, outputs, __doc__.splitlines()[0], Path(__file__).name)
    if code == 0 and "--check" not in sys.argv:
        plots()
    raise SystemExit(code)
