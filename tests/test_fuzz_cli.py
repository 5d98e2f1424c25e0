"""Fuzzing every command of ``yumi-pin``, in process (:func:`conftest.run_main`, in a temporary folder).

The commands and their options are read from the parser (:func:`yumi_pin.cli.app.build_parser`): an
option's values are drawn from its choices, or by its metavar (joint values, paths, arm and link
names, reference directions, RAPID text ...) and mixed with junk (signed zeros, 1e308, 1e-300, NaN,
empty strings, control characters, unicode, very long words). A command or option added later is
fuzzed as soon as it has a budget (tests/fuzzing.py) and a strategy here; until then
``test_every_command_and_option_has_a_strategy`` fails, so nothing that could serve forever is run
unread.

Every case: nothing but SystemExit leaves ``main``; the exit code is 0 or 2 (or 1 where the command's
help says it exits 1); exit 2 prints one stderr line ``yumi-pin CMD: error: ...`` naming the
problem, no traceback; exit 0 prints only warnings (``yumi-pin CMD: warning: ...``), ``wrote ...``
or progress on stderr, strict JSON with ``--json`` (no NaN or Infinity), and no negative zero
(``-0.0000``) in text. The commands of one pose give the same answer at q1 + 360 deg and at
q7 + 360 deg as at q, apart from the fields echoing the input and the joint-limit flags.

Servers and slow paths: ``show`` always gets ``--timeout 0`` first (a later ``--timeout`` is drawn
from values that stop at once or are refused), so its meshcat server, in this process, is stopped
as soon as the scene is drawn; ``--html`` writes into the temporary folder. ``gallery`` always gets
``--no-thumbnails --only fig3`` first (``--thumbnails`` would photograph each page with Chromium;
a later ``--only`` may name others). ``atlas --dask`` is not fuzzed (it connects to a scheduler or
starts a local cluster of processes); ``atlas`` gets ``--samples 2`` first, ``lowest-rank``
``--starts 2``, ``arm-angles`` ``--step 45``, half the ``escape`` cases ``--no-jump`` (its search
of the other solutions takes 7 to 20 s at a singular pose); worker counts above 2,
``tables --tol-deg`` above 30, ``arm-angles --step`` below 30 and ``escape --clearance`` from 30 to
90 are left out: they are valid but take seconds to minutes a case. Each case has
:data:`CASE_SECONDS` before it fails as hung.

Findings are deduplicated by cause and counted in :data:`fuzzing.RECORD` (``YUMI_PIN_FUZZ_REPORT``).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import re
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st
from hypothesis.control import currently_in_test_context

import fuzzing as fz
import yumi_pin
import yumi_pin.geometry
import yumi_pin.inverse.rapid
import yumi_pin.seed
from conftest import REPO, run_main
from yumi_pin import IIWA, YUMI
from yumi_pin.cli.app import build_parser

#: Longest a command may take before the case fails as hung (the suite must not hang).
CASE_SECONDS = 60.0

PARSER = build_parser()


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    actions = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(actions[0].choices) if actions else {}


SUBPARSERS = _subparsers(PARSER)
COMMANDS = list(SUBPARSERS)

# ---- values, by metavar and by option --------------------------------------------------------------

IIWA_URDF = str(REPO / "urdf" / "iiwa14.urdf")
YUMI_URDF = str(REPO / "urdf" / "yumi_single_arm.urdf")
CASES = [e.case for e in yumi_pin.seed.paper_examples()]
FIGURES = ["fig2a", "fig2b", "fig2i", "fig3", "fig4", "unlisted"]


def _mix(good: list[str] | st.SearchStrategy, junk_weight: int = 1) -> st.SearchStrategy[str]:
    """Mostly ``good`` values, sometimes junk."""
    good = st.sampled_from(good) if isinstance(good, list) else good
    return st.one_of(*([good] * 3), *([fz.junk_text] * junk_weight))


WHOLE = ["1", "2", "3", "0", "-1", "1e10", "1e-300", "nan", "", "x", "2.5", "1.0", "9" * 400, "٣"]
ARM_NAMES = ["yumi", "iiwa", "YUMI", "yumi,iiwa", "iiwa,yumi", "yumi,yumi", "yumi,", ",", "kuka", ""]
LINKS = ["base_link", "link_1", "link_2", "link_4", "link_7", "tool0", "wcp", "nope", "", "base_link "]
URDFS = [IIWA_URDF, YUMI_URDF, "missing.urdf", "bad.urdf", "empty.urdf", ".", "", " ", "p.csv", "/dev/null"]
REFERENCES = [
    "z",
    "y",
    "axis1",
    "x",
    "Z",
    "",
    "0,0,1",
    "-0.8,0.1,0.5",
    "1e-200,0,0",
    "1e200,1e200,0",
    "1e308,1e308,1e308",
    "5e-324,0,0",
    "0,0,0",
    "-0,-0,-0",
    "nan,0,1",
    "inf,0,0",
    "1,2",
    "1,2,3,4",
    " 0, 0, 1",
    "0,0,1,",
]
JOINT_LISTS = ["2,3,4,5", "1,3", "1", "1,1", "7,1", "0,8", "1,2,3,4,5,6,7", "", ",", "1,,2", "-1", "1.5", "٢"]
SIGNS = ["+", "-", "1", "-1", "+1", "0", "2", "x", "", "--"]


RAPID = fz.rapid_texts()

#: Values of an option by its metavar (for options without choices).
BY_METAVAR: dict[str, st.SearchStrategy[str]] = {
    "Q": fz.number_text,
    "DEG": fz.number_text,
    "MM": fz.number_text,
    "N": _mix(WHOLE),
    "S": _mix(SIGNS),
    "PATH": fz.path_text,
    "FILE": fz.path_text,
    "DIR": fz.path_text,
    "NAME": _mix(ARM_NAMES),
    "LINK": _mix(LINKS),
    "REF": _mix(REFERENCES),
    "TEXT": _mix(RAPID),
    "LIST": _mix(JOINT_LISTS),
    "CASE": _mix(CASES + FIGURES + ["a2a", "fig2z", "A9"]),
    "FIGURE": _mix([*FIGURES, "FIG3", "fig2z", "index"]),
}


@dataclass(frozen=True)
class Excluded:
    """An option left out of the fuzzing, and why."""

    reason: str


SLOW_VALUES_LEFT_OUT = "valid values take seconds to minutes a case"
#: Per-option values that replace the metavar's, for safety (no server left serving, no cluster,
#: no Chromium) and speed; the valid values left out are named in the module's docstring.
OVERRIDES: dict[tuple[str, str], st.SearchStrategy[str] | Excluded] = {
    ("show", "--timeout"): st.sampled_from(
        ["0", "0.01", "-0", "1e-300", "-1", "nan", "inf", "-inf", "", "x"]
    ),
    ("show", "--port"): _mix(["0", "1", "80", "7000", "65535", "65536", "-1", "1e10", "8e3", "", "x"]),
    ("atlas", "--dask"): Excluded("connects to a scheduler (10 s timeout) or starts a local cluster"),
    ("atlas", "--samples"): _mix(["1", "2", "3", "0", "-1", "1000001", "1e10", "nan", "", "2.5"]),
    ("atlas", "--seed"): _mix(["0", "1", "7", "9223372036854775807", "9223372036854775808", "-1", ""]),
    ("atlas", "--slice-steps"): _mix(["3", "4", "2", "722", "0", "-1", "1e10", "x"]),
    ("atlas", "--workers"): _mix(["1", "2", "0", "-1", "1025", "1e10", "", "1.5"]),
    ("classify", "--workers"): _mix(["1", "2", "0", "-1", "1025", "1e10", "", "1.5"]),
    ("check-path", "--workers"): _mix(["1", "2", "0", "-1", "1025", "1e10", "", "1.5"]),
    ("lowest-rank", "--starts"): _mix(["1", "2", "3", "0", "4097", "-1", "1e3", "1.0", "", "x"]),
    ("lowest-rank", "--seed"): _mix(["0", "1", "-1", "18446744073709551616", "1e3", "", "x"]),
    ("arm-angles", "--step"): _mix(["45", "30", "40", "0.04", "45.0001", "46", "0", "-1", "nan", "inf"]),
    ("escape", "--clearance"): _mix(["5", "1", "0.5", "0.01", "30", "0", "-0", "-1", "90.001", "91", "nan"]),
    ("tables", "--tol-deg"): _mix(["0", "0.3", "1", "30", "-1", "-0", "nan", "inf", "1e-300", "5e-324"]),
    ("gallery", "--thumbnails"): Excluded("photographs every page with headless Chromium (seconds each)"),
}
#: Arguments every case of a command starts with (see the docstring): later options override them.
PREFIX: dict[str, list[str]] = {
    "show": ["--timeout", "0"],
    "gallery": ["--no-thumbnails", "--only", "fig3"],
    "atlas": ["--samples", "2"],
    "lowest-rank": ["--starts", "2"],
    "arm-angles": ["--step", "45"],
}
#: Prefixes given to a share of a command's cases only: (prefix, one case in how many).
SOMETIMES: dict[str, tuple[list[str], int]] = {
    # the search of the other solutions takes 7 to 18 s at a singular pose (q2 = q6 = 0 and so on)
    "escape": (["--no-jump"], 2),
}
#: How many values an option of nargs "+" takes.
COUNTS = {"--xyz": 3, "--rpy": 3, "--quat": 4, "--config": 3, "--deg": 7, "--only": 2}


@dataclass(frozen=True)
class Option:
    """One optional argument of a command: its spellings, what follows it, and how to draw it."""

    flags: tuple[str, ...]
    strategy: st.SearchStrategy[list[str]] | None
    excluded: str | None = None
    weight: int = 4


def _values(command: str, action: argparse.Action, flag: str) -> st.SearchStrategy[str] | Excluded | None:
    override = OVERRIDES.get((command, flag))
    if override is not None:
        return override
    if action.choices is not None:
        return _mix([str(c) for c in action.choices])
    return BY_METAVAR.get(str(action.metavar)) if action.metavar is not None else None


def _option(command: str, action: argparse.Action) -> Option:
    flags = tuple(action.option_strings)
    if isinstance(action, argparse._HelpAction):
        return Option(flags, st.sampled_from(flags).map(lambda f: [f]), weight=1)
    if action.nargs == 0:  # a flag: store_true, BooleanOptionalAction's two spellings
        override = OVERRIDES.get((command, flags[0]))
        if isinstance(override, Excluded):
            kept = [f for f in flags if f.startswith("--no-")]
            if not kept:
                return Option(flags, None, excluded=override.reason)
            return Option(tuple(kept), st.sampled_from(kept).map(lambda f: [f]))
        return Option(flags, st.sampled_from(flags).map(lambda f: [f]))
    values = _values(command, action, flags[-1])
    if isinstance(values, Excluded):
        return Option(flags, None, excluded=values.reason)
    if values is None:
        return Option(flags, None)
    flag = st.sampled_from(flags)
    if action.nargs in (None, "?", 1):
        return Option(flags, st.tuples(flag, values).map(list))
    n = COUNTS.get(flags[-1], 2)
    many = st.one_of(
        st.lists(values, min_size=n, max_size=n),
        st.lists(values, min_size=n, max_size=n),
        st.lists(values, max_size=8),
    )
    return Option(flags, st.tuples(flag, many).map(lambda t: [t[0], *t[1]]))


def options_of(command: str) -> list[Option]:
    return [_option(command, a) for a in SUBPARSERS[command]._actions if a.option_strings]


def positionals_of(command: str) -> list[argparse.Action]:
    return [a for a in SUBPARSERS[command]._actions if not a.option_strings]


#: The positionals a strategy exists for: joint values (nargs *), a pose file, a case name.
KNOWN_POSITIONALS = {("q", "*"), ("file", None), ("name", "?")}


def option_tail(command: str, max_clauses: int = 4) -> st.SearchStrategy[list[str]]:
    """Up to ``max_clauses`` options of ``command`` (weighted; help rarely) or lone junk words."""
    usable = [o for o in options_of(command) if o.strategy is not None]
    pool = [o for o in usable for _ in range(o.weight)]
    option = st.sampled_from(pool).flatmap(lambda o: o.strategy)
    clause = st.one_of(*[option] * 5, fz.junk_text.map(lambda w: [w]))
    clauses = st.one_of(st.lists(clause, max_size=max_clauses), st.lists(clause, max_size=max_clauses))
    return clauses.map(lambda cs: [t for c in cs for t in c])


# ---- pose files --------------------------------------------------------------------------------------

SEED_NAMES = [f"q{i}" for i in range(1, 8)]
ABB_NAMES = ["rax_1", "rax_2", "rax_3", "rax_4", "rax_5", "rax_6", "eax_a"]
CELL = st.one_of(
    st.floats(-180, 180, allow_nan=False).map(repr),
    st.floats(-180, 180, allow_nan=False).map(repr),
    fz.number_text,
)


@st.composite
def csv_text(draw) -> str:
    if draw(st.booleans()):  # a good file: a header the reader takes, finite degrees
        header = draw(st.sampled_from([SEED_NAMES, ["t", *SEED_NAMES], ABB_NAMES, [*ABB_NAMES, "t"]]))
        n = draw(st.integers(1, 8))
        rows = [
            [repr(0.1 * k) if h == "t" else draw(st.floats(-180, 180).map(repr)) for h in header]
            for k in range(n)
        ]
        return "\n".join([",".join(header), *(",".join(r) for r in rows)]) + "\n"
    header = draw(
        st.one_of(
            st.just(SEED_NAMES),
            st.just(["t", *SEED_NAMES]),
            st.permutations(ABB_NAMES),
            st.just([n.upper() for n in SEED_NAMES]),
            st.lists(st.sampled_from([*SEED_NAMES, *ABB_NAMES, "t", "x", "", " q1 "]), max_size=9),
        )
    )
    width = len(header)
    rows = draw(
        st.lists(
            st.one_of(
                st.lists(CELL, min_size=width, max_size=width),
                st.lists(CELL, min_size=width, max_size=width),
                st.lists(
                    st.one_of(CELL, fz.junk_text.filter(lambda s: "\n" not in s and "\r" not in s)),
                    max_size=9,
                ),
            ),
            max_size=8,
        )
    )
    if "t" in header:  # mostly increasing times
        i = header.index("t")
        for k, row in enumerate(rows):
            if len(row) == width and draw(st.integers(0, 4)):
                row[i] = repr(0.1 * k)
    lines = [",".join(header), *(",".join(r) for r in rows)]
    text = "\n".join(lines) + draw(st.sampled_from(["\n", "", "\r\n", "\n\n# end\n"]))
    return draw(st.sampled_from(["", "\ufeff", "# poses\n", "\n"])) + text


FLOATS = st.one_of(
    st.floats(-3.0, 3.0, allow_nan=False),
    st.floats(-3.0, 3.0, allow_nan=False),
    st.sampled_from([0.0, -0.0, 1e308, -1e308, 1e-300, 5e-324, math.nan, math.inf, -math.inf, 1e6, 1e7]),
)


@st.composite
def npy_array(draw) -> np.ndarray:
    kind = draw(st.sampled_from(["clean", "clean", "clean", "plain", "shape", "dtype", "structured"]))
    n = draw(st.integers(0, 8))
    if kind == "clean":
        return np.array(draw(st.lists(st.floats(-3, 3), min_size=7 * n + 7, max_size=7 * n + 7))).reshape(
            -1, 7
        )
    values = np.array(draw(st.lists(FLOATS, min_size=n * 7, max_size=n * 7)), dtype=float).reshape(n, 7)
    if kind == "plain":
        return values
    if kind == "shape":
        shape = draw(st.sampled_from([(7,), (n, 6), (n, 8), (), (n, 7, 1), (1, 1, 7), (0,)]))
        size = int(np.prod(shape))
        return np.resize(values if values.size else np.zeros(7), shape) if size else np.zeros(shape)
    if kind == "dtype":
        dtype = draw(
            st.sampled_from(
                ["float32", "float16", "int64", "uint8", "bool", "complex128", ">f8", "timedelta64[s]", "U3"]
            )
        )
        with np.errstate(all="ignore"):
            if dtype.startswith(("int", "uint", "timedelta")):
                return np.nan_to_num(values, nan=0, posinf=0, neginf=0).astype(dtype)
            return values.astype(dtype)
    names = draw(
        st.one_of(
            st.just(SEED_NAMES), st.just(ABB_NAMES), st.just(["t", *SEED_NAMES]), st.permutations(SEED_NAMES)
        )
    )
    ftype = draw(st.sampled_from(["f8", "f4", "i4", "c16", "U2", "2f8"]))
    rec = np.zeros(n, dtype=[(f, ftype) for f in names])
    with np.errstate(all="ignore"):  # 1e308 as float32 is inf
        for j, f in enumerate(names):
            if ftype in ("f8", "f4"):
                rec[f] = values[:, j % 7]
    return rec


@dataclass(frozen=True)
class PoseFile:
    """A file of poses to write into the case's folder: its name and contents."""

    name: str
    text: str | None = None
    array: np.ndarray | None = None
    raw: bytes | None = None

    def write(self, folder: Path) -> str:
        path = folder / self.name
        with contextlib.suppress(OSError, ValueError):
            if self.text is not None:
                path.write_text(self.text, encoding="utf-8")
            elif self.array is not None:
                np.save(path, self.array, allow_pickle=False)
            elif self.raw is not None:
                path.write_bytes(self.raw)
        return self.name

    def __repr__(self) -> str:
        body = self.text if self.text is not None else self.array if self.array is not None else self.raw
        return f"PoseFile({self.name!r}, {body!r:.300})"


pose_files = st.one_of(
    csv_text().map(lambda t: PoseFile("poses.csv", text=t)),
    csv_text().map(lambda t: PoseFile("poses.CSV", text=t)),
    npy_array().map(lambda a: PoseFile("poses.npy", array=a)),
    npy_array().map(lambda a: PoseFile("poses.npy", array=a)),
    st.binary(max_size=64).map(lambda b: PoseFile("raw.npy", raw=b)),
    st.binary(max_size=64).map(lambda b: PoseFile("bin.csv", raw=b)),
    st.sampled_from(["missing.csv", "", ".", "sub", "p.csv", "/dev/null", "x" * 300]).map(
        lambda n: PoseFile(n)
    ),
)


def _fixtures(folder: Path) -> None:
    """The files every case's folder holds: a good pose file, a bad URDF, an empty one, a folder."""
    q = np.array([e.q_deg for e in yumi_pin.seed.paper_examples()[:3]] + [[10, -60, 40, -70, 40, 50, 0]])
    (folder / "p.csv").write_text(
        "t,q1,q2,q3,q4,q5,q6,q7\n" + "".join(f"{i},{','.join(map(str, r))}\n" for i, r in enumerate(q))
    )
    (folder / "bad.urdf").write_text("<robot name='x'><link name='a'/>\n<joint name='j' type='revolute'>")
    (folder / "empty.urdf").write_text("")
    (folder / "sub").mkdir()


# ---- the argv of a case --------------------------------------------------------------------------------


def _ik_pose(q: np.ndarray, form: str, psi_deg: float, reach: float = 1.0) -> list[str]:
    """tool0 at ``q`` as typed (--xyz with --rpy or --quat, or a robtarget); ``reach`` scales the
    position (3: out of reach)."""
    pose = yumi_pin.fk(q)
    pose[:3, 3] *= reach
    xyz = [repr(float(v)) for v in pose[:3, 3] * 1000]
    if form == "rpy":
        return [
            "--xyz",
            *xyz,
            "--rpy",
            *(repr(float(v)) for v in np.degrees(yumi_pin.geometry.matrix_to_rpy(pose[:3, :3]))),
        ]
    if form == "quat":
        import pinocchio as pin

        w = pin.Quaternion(pose[:3, :3]).coeffs()  # x y z w
        return ["--xyz", *xyz, "--quat", *(repr(float(v)) for v in (w[3], w[0], w[1], w[2]))]
    return ["--robtarget", yumi_pin.inverse.rapid.format_robtarget(pose, math.radians(psi_deg), (0, 0, 0, 4))]


@st.composite
def argv_of(draw, command: str) -> tuple[list[str], PoseFile | None]:
    """The arguments of one case of ``command`` (after the command name), and the pose file it reads."""
    tail = draw(option_tail(command))
    head = list(PREFIX.get(command, []))
    if command in SOMETIMES and not draw(st.integers(0, SOMETIMES[command][1] - 1)):
        head += SOMETIMES[command][0]
    file = None
    positionals = positionals_of(command)
    names = {a.dest for a in positionals}
    if command in ("ik", "arm-angles") and draw(st.integers(0, 5)):
        q = draw(fz.within_limits(YUMI))
        form = draw(st.sampled_from(["rpy", "quat", "robtarget"]))
        head += _ik_pose(q, form, draw(st.floats(-180, 180)), draw(st.sampled_from([1.0] * 5 + [3.0])))
        if command == "ik" and form != "robtarget" and draw(st.integers(0, 3)):
            head += ["--arm-angle", draw(st.one_of(st.floats(-180, 180).map(repr), fz.number_text))]
    target = command == "escape" and not draw(st.integers(0, 5))
    if target:
        head += ["--jointtarget", draw(st.sampled_from(RAPID))]
    if command == "classify" and not draw(st.integers(0, 2)):
        file = draw(pose_files)
        head += ["--file", file.name]
    pos: list[str] = []
    if "q" in names and not ((file is not None or target) and draw(st.integers(0, 4))):
        pos = draw(fz.pose_text(7))
    if "file" in names:
        file = draw(pose_files)
        pos = [file.name]
    if "name" in names and draw(st.integers(0, 3)):
        if draw(st.booleans()):
            pos = [draw(BY_METAVAR["CASE"])]
        else:
            head += ["--deg", *draw(fz.pose_text(7))]
    where = draw(st.sampled_from(["first", "last", "after --"] if pos else ["last"]))
    if where == "first":
        argv = [*pos, *head, *tail]
    elif where == "last":
        argv = [*head, *tail, *pos]
    else:
        argv = [*head, *tail, "--", *pos]
    return [command, *argv], file


# ---- checking one case -------------------------------------------------------------------------------


def exits_1(command: str) -> bool:
    """Whether the command's help or description says it exits 1 (a finding, not a mistake)."""
    if command not in SUBPARSERS:
        return False
    sub = next(a for a in PARSER._actions if isinstance(a, argparse._SubParsersAction))
    helps = [c.help for c in sub._choices_actions if c.dest == command]
    text = " ".join(filter(None, [*helps, SUBPARSERS[command].description]))
    return re.search(r"\bexit(s| code)? 1\b", text, re.IGNORECASE) is not None


def parsed(argv: list[str]) -> argparse.Namespace | None:
    """``argv`` as the parser reads it, or None if it refuses it."""
    with (
        contextlib.redirect_stderr(io.StringIO()),
        contextlib.redirect_stdout(io.StringIO()),
        contextlib.suppress(SystemExit),
    ):
        return PARSER.parse_args(argv)
    return None


def stderr_ok(command: str) -> re.Pattern:
    """Lines a successful ``command`` may print on stderr: its warning, a file written, progress."""
    prog = f"yumi-pin {command}" if command else "yumi-pin"
    return re.compile(rf"^({re.escape(prog)}: warning: \S|wrote \S|.*\d+it \[|\s*\d+%\|)")


def _json_paths(value, path: str = "") -> list[str]:
    """Where ``value`` (parsed leniently) holds NaN or an infinity."""
    if isinstance(value, dict):
        return [p for k, v in value.items() for p in _json_paths(v, f"{path}.{k}" if path else str(k))]
    if isinstance(value, list):
        return [p for i, v in enumerate(value) for p in _json_paths(v, f"{path}[{i}]")]
    if isinstance(value, float) and not math.isfinite(value):
        return [f"{path}={value}"]
    return []


def _check_json(group: str, shown: str, out: str, lines: bool = False) -> None:
    try:
        fz.strict_json_lines(out) if lines else fz.strict_json(out)
    except ValueError as exc:
        try:
            loose = [json.loads(x) for x in out.splitlines() if x.strip()] if lines else json.loads(out)
            where = _json_paths(loose)
        except ValueError:
            where = []
        cause = re.sub(r"\[\d+\]", "[i]", ", ".join(p.split("=")[0] for p in where[:4])) or str(exc)[:80]
        fz.fail(
            group,
            "not strict JSON",
            f"{exc} at {', '.join(where[:6]) or '?'}; stdout {out[:300]!r}",
            shown,
            cause,
        )


def check_case(group: str, command: str, argv: list[str], folder: Path) -> tuple[int | None, str, str]:
    """Run ``argv`` in ``folder`` and check what it did (see the module's docstring)."""
    shown = "yumi-pin " + " ".join(
        repr(a) if (not a or re.search(r"\s|[^\x21-\x7e]", a)) else a for a in argv
    )
    start = time.perf_counter()
    try:
        code, out, err = fz.within(CASE_SECONDS, run_main, argv, folder)
    except SystemExit as exc:  # allowed to propagate; its code is the exit code
        code, out, err = (exc.code if isinstance(exc.code, int) else 2), "", ""
    except fz.TimedOut as exc:
        fz.RECORD.case(group, "timeout", CASE_SECONDS, shown)
        fz.fail(group, "timed out", str(exc), shown, "timeout")
        return None, "", ""
    except Exception as exc:
        fz.RECORD.case(group, "traceback", time.perf_counter() - start, shown)
        fz.fail(
            group, "uncaught exception", f"{type(exc).__name__}: {exc}"[:500], shown, fz.innermost_cause(exc)
        )
        return None, "", ""
    seconds = time.perf_counter() - start
    fz.RECORD.case(group, f"exit{code}", seconds, shown)
    if currently_in_test_context():
        event(f"exit {code}")
    allowed = {0, 2} | ({1} if exits_1(command) else set())
    if code not in allowed:
        fz.fail(
            group,
            "exit code",
            f"exit {code} (allowed {sorted(allowed)}); stderr {err[:300]!r}",
            shown,
            f"exit {code}",
        )
    lines = err.splitlines()
    if "Traceback" in err:
        fz.fail(group, "traceback on stderr", err[-500:], shown, err.strip().splitlines()[-1][:80])
    if code == 2:
        line = lines[0] if len(lines) == 1 else ""
        said = line.split("error:", 1)[1].strip() if "error:" in line else ""
        if len(lines) != 1 or not line.startswith("yumi-pin") or not said:
            fz.fail(group, "usage error form", f"exit 2 with stderr {err[:400]!r}", shown, fz._mask(err)[:60])
        else:
            fz.RECORD.form("usage errors", re.sub(r":.*", ":", line.split("error:", 1)[1].strip())[:40])
            prefix = line.split(" error:", 1)[0]
            fz.RECORD.form("usage error prefixes", prefix.replace(command, "CMD") if command else prefix)
        return code, out, err
    allowed_line = stderr_ok(command)
    for line in lines:
        if allowed_line.match(line):
            fz.RECORD.form("stderr on success", line[:60])
        else:
            fz.fail(
                group,
                "stderr on success",
                f"exit {code} printed {line[:300]!r} on stderr",
                shown,
                fz._mask(line)[:60],
            )
    ns = parsed(argv)
    as_json = ns is not None and getattr(ns, "json", False)
    fmt = getattr(ns, "format", None) if ns is not None else None
    to_stdout = ns is None or getattr(ns, "output", None) in (None, "-")
    if as_json and out.strip():
        _check_json(group, shown, out)
    elif fmt == "json" and to_stdout and out.strip():
        _check_json(group, shown, out)
    elif fmt == "jsonl" and to_stdout and out.strip():
        _check_json(group, shown, out, lines=True)
    else:
        for line in fz.negative_zeros(out):
            zero = fz.NEGATIVE_ZERO.search(line).group(0)
            cause = f"{zero} in: " + fz._mask(line.strip())[:60]
            fz.fail(group, "negative zero", f"{zero!r} in the line {line.strip()[:200]!r}", shown, cause)
    return code, out, err


def run_case(group: str, command: str, argv: list[str], file: PoseFile | None) -> tuple[int | None, str, str]:
    with tempfile.TemporaryDirectory(prefix="yumi-fuzz-") as tmp:
        folder = Path(tmp)
        _fixtures(folder)
        if file is not None:
            file.write(folder)
        return check_case(group, command, argv, folder)


# ---- the tests -------------------------------------------------------------------------------------------


def test_every_command_and_option_has_a_strategy():
    """A command or option added to the parser is fuzzed only once someone has read what it does
    (whether it serves, writes big files or takes minutes) and given it a budget and values."""
    missing = [
        f"cli {c}: no budget in tests/fuzzing.py BUDGET" for c in COMMANDS if f"cli {c}" not in fz.BUDGET
    ]
    for c in COMMANDS:
        for o in options_of(c):
            if o.strategy is None and o.excluded is None:
                missing.append(f"{c} {'/'.join(o.flags)}: no values for its metavar or choices")
        for a in positionals_of(c):
            if (a.dest, a.nargs) not in KNOWN_POSITIONALS:
                missing.append(f"{c} {a.dest}: a positional without a strategy")
    stale = [k for k in fz.BUDGET if k.split(" ", 1)[0] == "cli" and k[4:] not in [*COMMANDS, "(no command)"]]
    stale += [f"{k}: no such command" for k, _ in OVERRIDES if k not in COMMANDS]
    assert not missing and not stale, "\n".join(missing + [f"{s}: stale" for s in stale])


def _fuzz_command(command: str) -> None:
    group = f"cli {command}"

    @fz.fuzz_settings(fz.BUDGET[group])
    @given(case=argv_of(command))
    def fuzz(case):
        argv, file = case
        run_case(group, command, argv, file)

    fuzz()
    fz.raise_collected(group)


@pytest.mark.parametrize("command", COMMANDS)
def test_fuzz_command(command):
    assert f"cli {command}" in fz.BUDGET, (
        f"{command}: no budget (see test_every_command_and_option_has_a_strategy)"
    )
    _fuzz_command(command)


TOP = st.one_of(
    st.just([]),
    st.sampled_from([["--version"], ["--help"], ["-h"], ["--"], ["-"], ["help"], ["FK"], ["--json"]]),
    st.lists(fz.junk_text, min_size=1, max_size=3),
    st.tuples(st.sampled_from(COMMANDS), st.sampled_from(["--help", "-h"])).map(list),
)


def test_fuzz_without_a_command():
    group = "cli (no command)"

    @fz.fuzz_settings(fz.BUDGET[group])
    @given(argv=TOP)
    def fuzz(argv):
        with tempfile.TemporaryDirectory(prefix="yumi-fuzz-") as tmp:
            check_case(group, argv[0] if argv and argv[0] in COMMANDS else "", argv, Path(tmp))

    fuzz()
    fz.raise_collected(group)


# ---- invariance: q1 + 360 deg, q7 + 360 deg ----------------------------------------------------------

#: Fields that echo the input (joint values as typed, the start of an escape) or measure the joint
#: limits (flags, margins, warnings); left out of the comparison.
ECHOED = {"q", "q_deg", "q_abb_deg", "start_deg", "start_abb_deg", "jointtarget", "warnings"}


def _dropped(key: str) -> bool:
    return key in ECHOED or "within_limits" in key or "margin" in key


def _period(key: str) -> float | None:
    if key.endswith("_deg") or key.endswith("_abb_deg"):
        return 360.0
    if key in ("nearest", "boundary", "q"):
        return 2 * math.pi
    return None


#: The options each single-pose command is compared under (valid values only).
INVARIANCE_OPTIONS = {
    "fk": [["--reference", st.sampled_from(["z", "y", "axis1", "-0.8,0.1,0.5", "1e-200,0,1e-200"])]],
    "arm-angle": [
        ["--reference", st.sampled_from(["z", "y", "axis1", "0,1,1"])],
        ["--convention", st.sampled_from(["abb", "seed", "both"])],
    ],
    "classify": [["--tol-deg", st.sampled_from(["0", "0.3", "2"])], ["--arm", st.just("iiwa")]],
    "collisions": [["--arm", st.just("iiwa")]],
    "escape": [
        ["--clearance", st.sampled_from(["1", "5"])],
        ["--no-jump"],
        ["--convention", st.sampled_from(["abb", "seed"])],
        ["--reference", st.sampled_from(["z", "y"])],
    ],
    # the batch engine, on a file of one pose (classify --file) or of a short path (check-path)
    "classify --file": [["--tol-deg", st.sampled_from(["0", "0.3", "2"])], ["--engine", st.just("numpy")]],
    "check-path": [
        ["--tol-deg", st.sampled_from(["0.3", "2"])],
        ["--jump-deg", st.sampled_from(["1", "10"])],
        ["--engine", st.just("numpy")],
    ],
}


@st.composite
def invariance_case(draw, command: str):
    flags = draw(st.lists(st.sampled_from(INVARIANCE_OPTIONS[command]), max_size=3, unique_by=lambda o: o[0]))
    options = [t for o in flags for t in [o[0], *[draw(v) for v in o[1:]]]]
    arm = IIWA if "iiwa" in options else YUMI
    q = draw(fz.within_limits(arm))
    if command == "escape" and "--no-jump" not in options:
        options.append("--no-jump")  # the jump search at a doubly singular pose takes seconds
    joint = draw(st.sampled_from([0, arm.nq - 1]))
    rad = arm is YUMI and draw(st.booleans())
    abb = arm is YUMI and draw(st.booleans()) and command not in FILE_COMMANDS  # headers say q1..q7
    path = None
    if command == "check-path":  # a few samples near q, in time
        steps = draw(
            st.lists(st.lists(st.floats(-0.05, 0.05), min_size=7, max_size=7), min_size=1, max_size=4)
        )
        path = np.cumsum(np.vstack([np.zeros(7), steps]), axis=0)
    return options, q, joint, rad, abb, path


FILE_COMMANDS = ("classify --file", "check-path")


def _pose_file(rows: np.ndarray, rad: bool, timed: bool) -> PoseFile:
    values = rows if rad else np.degrees(rows)
    head = ["t", *SEED_NAMES] if timed else SEED_NAMES
    lines = [",".join(head)]
    for i, row in enumerate(values):
        lines.append(",".join([*([repr(0.1 * i)] if timed else []), *(repr(float(v)) for v in row)]))
    return PoseFile("pose.csv", text="\n".join(lines) + "\n")


def _typed(q: np.ndarray, rad: bool, abb: bool) -> list[str]:
    values = q[list(YUMI.vendor_order)] if abb else q
    return [repr(float(v)) for v in (values if rad else np.degrees(values))]


INVARIANT = ["fk", "arm-angle", "classify", "collisions", "escape", "classify --file", "check-path"]
#: How far two answers may differ (rad, m; scaled for *_deg and *_mm fields): 1e-9 for what is
#: computed in closed form; 1e-5 for what a search finds (the nearest singular pose, the distance
#: to det J_-3 = 0, an escape), whose steps stop at PROJECTION_STEP_TOL = 1e-7 rad but whose
#: answers from two starts differ by up to ~1e-6 rad (0.3 deg = 5e-3 rad decides singularity).
EXACT_ATOL = 1e-9
SEARCHED_ATOL = 1e-5
SEARCHES = {"classify", "arm-angle", "escape", "classify --file", "check-path"}


@pytest.mark.parametrize("command", INVARIANT)
def test_one_turn_of_q1_or_q7_changes_nothing(command):
    group = f"cli-invariance {command}"
    name = command.split()[0]
    assert name in COMMANDS

    @fz.fuzz_settings(fz.BUDGET[group])
    @given(case=invariance_case(command))
    def fuzz(case):
        options, q, joint, rad, abb, path = case
        turned = q.copy()
        turned[joint] += 2 * math.pi
        flags = [*options, "--json", *(["--rad"] if rad else []), *(["--abb"] if abb else [])]
        results = []
        for pose in (q, turned):
            if command == "classify --file":
                file = _pose_file(pose[None, :], rad, timed=False)
                argv = ["classify", "--file", file.name, *flags]
            elif command == "check-path":
                file = _pose_file(pose + path, rad, timed=True)
                argv = ["check-path", file.name, *flags]
            else:
                file, argv = None, [command, *flags, "--", *_typed(pose, rad, abb)]
            code, out, _ = run_case(group, name, argv, file)
            results.append((code, out, argv))
        (c0, out0, argv0), (c1, out1, _argv1) = results
        if c0 is None or c1 is None:
            return
        shown = f"{' '.join(argv0)}  vs  q{joint + 1} + 360 deg"
        if c0 != c1:
            fz.fail(
                group, "invariance", f"exit {c0} at q but {c1} at q{joint + 1} + 360 deg", shown, "exit code"
            )
            return
        if c0 == 2:
            return
        try:
            a, b = fz.strict_json(out0), fz.strict_json(out1)
        except ValueError:
            return  # reported by check_case
        atol = SEARCHED_ATOL if command in SEARCHES else EXACT_ATOL
        diffs = fz.differences(a, b, drop=_dropped, angle_key=_period, rtol=1e-9, atol=atol)
        if diffs:
            cause = ", ".join(sorted({re.sub(r"\[\d+\]", "[i]", d.split(":")[0]) for d in diffs}))[:200]
            fz.fail(group, "invariance", "; ".join(diffs[:6]), shown, cause)

    fuzz()
    fz.raise_collected(group)
