"""Fuzzing every public function of ``yumi_pin`` that takes user data (``yumi_pin.__all__``).

Each function is called with its parameters drawn from typed junk: poses as (7,) or (N, 7) arrays
of every dtype (complex, bool, object, timedelta, datetime, str, bytes, float16 ...), NaN and
infinities, 1e308 and 1e-300, -0.0, wrong shapes, lists, States of another arm; tolerances,
lengths, ranks and steps that are negative, zero, NaN, huge or not numbers; reference directions
by name or as vectors from 1e-200 to 1e200 long (and zero); conventions, arms, frames and engines
by name, right and wrong. A call must either return a sane result (no infinity anywhere, a
finite array or number where the function returns one; NaN only inside a result object, where the
package uses it for "not computed" or "undefined") or raise ``ValueError`` (or a subclass, as
yumi_pin.errors defines them) with a message; never another exception, never numpy's
ComplexWarning, never changing its arguments, and within :data:`CALL_SECONDS` (a call is
interrupted then, so the suite cannot hang). Then the functions of one pose give the same answer
at q1 + 2 pi and at q7 + 2 pi as at q (apart from within-limits flags).

tests/test_fuzz_api.py fuzzes Arm.from_dh, State, classify's tol and the arm argument; this file
covers the rest of the public API.
"""

from __future__ import annotations

import dataclasses
import datetime
import enum
import importlib
import inspect
import math
import time
import warnings
from collections.abc import Mapping
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import fuzzing as fz
import yumi_pin
import yumi_pin.geometry
import yumi_pin.kinematics
import yumi_pin.kinematics.collision
import yumi_pin.redundancy
import yumi_pin.seed
import yumi_pin.singularities
import yumi_pin.vocabulary
from conftest import REPO
from yumi_pin import IIWA, YUMI, State

#: Longest one call may take; it is interrupted then and the case fails.
CALL_SECONDS = 10.0

#: Public callables that are not fuzzed, and why.
NOT_FUZZED = {
    "paper_examples": "takes no arguments",
    "dh_frames": "deprecated: yumi_pin.kinematics.frames (fuzzed)",
    "load_model": "deprecated: yumi_pin.kinematics.build_model (fuzzed, urdf= too)",
}


def public(name: str):
    """A public name: the top level's (``yumi_pin.__all__``), or one that moved to a subpackage."""
    if name in yumi_pin.MOVED:
        return getattr(importlib.import_module(yumi_pin.MOVED[name]), name)
    return getattr(yumi_pin, name)


API_FUNCTIONS = sorted(
    n
    for n in [*yumi_pin.__all__, *yumi_pin.MOVED]
    if callable(public(n)) and not isinstance(public(n), type) and n not in NOT_FUZZED
)

# ---- values -------------------------------------------------------------------------------------------

PI = math.pi
SPECIAL_FLOATS = [
    math.nan,
    math.inf,
    -math.inf,
    1e308,
    -1e308,
    1e15,
    1e7,
    1e6,
    1e6 + 1,
    1e-300,
    -1e-300,
    5e-324,
    -0.0,
    0.0,
    2 * PI,
    -2 * PI,
    4.0,
]


def _good_q(arm=YUMI) -> st.SearchStrategy[np.ndarray]:
    return st.one_of(
        fz.within_limits(arm),
        fz.within_limits(arm),
        st.lists(st.floats(-PI, PI, allow_nan=False), min_size=arm.nq, max_size=arm.nq).map(np.array),
    )


@st.composite
def _with_special(draw, base: st.SearchStrategy[np.ndarray]) -> np.ndarray:
    q = np.array(draw(base), dtype=float)
    if not q.size:  # an empty stack: nothing to spoil
        return q
    for _ in range(draw(st.integers(1, 3))):
        q.flat[draw(st.integers(0, max(q.size - 1, 0)))] = draw(st.sampled_from(SPECIAL_FLOATS))
    return q


def _dtype_variant(q: np.ndarray, kind: str):
    with np.errstate(all="ignore"):
        if kind == "complex0":
            return q.astype(complex)
        if kind == "complex":
            return q + 1j
        if kind == "bool":
            return q > 0
        if kind == "object":
            return q.astype(object)
        if kind == "object-none":
            out = q.astype(object)
            if out.size:
                out.flat[0] = None
            return out
        if kind == "str":
            return q.astype(str)
        if kind == "bytes":
            return q.astype("S8")
        if kind == "timedelta":
            return q.astype("timedelta64[s]")
        if kind == "datetime":
            return np.full(q.shape, np.datetime64("2024-01-01"))
        if kind == "list":
            return q.tolist()
        if kind == "tuple":
            return tuple(q.tolist())
        if kind == "decimal":
            return [Decimal(repr(float(v))) for v in q.flat]
        if kind == "fraction":
            return [Fraction(float(v)) for v in q.flat]
        if kind == "masked":
            return np.ma.masked_array(q, mask=np.arange(q.size).reshape(q.shape) % 2 == 0)
        if kind == "readonly":
            out = q.copy()
            out.flags.writeable = False
            return out
        if kind == "strided":
            return np.repeat(q, 2)[::2]
        if kind == "fortran":
            return np.asfortranarray(q)
        return q.astype(kind)  # float32, float16, int64, uint8, longdouble, >f8


DTYPES = [
    "float32",
    "float16",
    "int64",
    "uint8",
    "longdouble",
    ">f8",
    "complex0",
    "complex",
    "bool",
    "object",
    "object-none",
    "str",
    "bytes",
    "timedelta",
    "datetime",
    "list",
    "tuple",
    "decimal",
    "fraction",
    "masked",
    "readonly",
    "strided",
    "fortran",
]
NOT_ARRAYS = [
    None,
    "0,0,0,0,0,0,0",
    b"\x00" * 7,
    "",
    7,
    0.5,
    True,
    {},
    {"q1": 0.0},
    set(),
    [[0.0, 1.0], [2.0]],
    [0.0] * 6 + ["x"],
    [0.0] * 6 + [None],
    [0.0] * 6 + [[0.0]],
    [10**30] * 7,
    [2**64] * 7,
    range(7),
    np.zeros((7, 0)),
    datetime.timedelta(seconds=1),
    object(),
    np.float64(0.5),
    np.array(0.5),
]
SHAPES = [(6,), (8,), (0,), (7, 1), (1, 7), (2, 7), (3, 7, 1), (), (7, 7), (14,)]


def _shaped(shape: tuple[int, ...]) -> st.SearchStrategy[np.ndarray]:
    size = int(np.prod(shape)) if shape else 1
    return st.lists(st.floats(-PI, PI, allow_nan=False), min_size=size, max_size=size).map(
        lambda v: np.array(v).reshape(shape)
    )


def poses(arm=YUMI, stack: bool = False) -> st.SearchStrategy:
    """A pose argument: mostly good (within the limits or anywhere in a turn), else junk."""
    good = _good_q(arm)
    if stack:
        good = st.integers(0, 5).flatmap(
            lambda n: st.lists(_good_q(arm), min_size=n, max_size=n).map(
                lambda rows: np.array(rows).reshape(len(rows), arm.nq)
            )
        )
    return st.one_of(
        good,
        good,
        good,
        _with_special(good),
        st.tuples(good, st.sampled_from(DTYPES)).map(lambda t: _dtype_variant(t[0], t[1])),
        st.tuples(good, st.sampled_from(DTYPES)).map(lambda t: _dtype_variant(t[0], t[1])),
        st.sampled_from(NOT_ARRAYS),
        st.sampled_from(SHAPES).flatmap(_shaped),
        good.map(lambda q: State(q.reshape(-1, arm.nq)[0], arm) if q.size else None),
        _good_q(IIWA if arm is YUMI else YUMI).map(lambda q: State(q, IIWA if arm is YUMI else YUMI)),
        _good_q(arm).map(lambda q: q[None, :] if stack else np.stack([q, q])),  # the other rank
    )


def numbers(*extra) -> st.SearchStrategy:
    """A tolerance, length, step or angle: ordinary, special or not a number at all."""
    return st.one_of(
        st.floats(-10, 10, allow_nan=False),
        st.sampled_from(
            [
                *SPECIAL_FLOATS,
                1e-12,
                1e-3,
                0.1,
                0.5,
                1.0,
                10.0,
                1e10,
                1e300,
                -1.0,
                True,
                False,
                0,
                1,
                -1,
                10**400,
                "0.1",
                "",
                None,
                1j,
                complex(0.1, 0),
                np.float32(0.1),
                np.float64(math.nan),
                np.array(0.1),
                np.array([0.1]),
                np.array([]),
                Decimal("0.1"),
                Fraction(1, 10),
                [0.1],
                np.int64(3),
                np.bool_(True),
                *extra,
            ]
        ),
    )


def whole(*good: int) -> st.SearchStrategy:
    """A count, index or seed: ``good`` values often, else junk (negative, huge, fractions, text)."""
    junk = [0, -1, -10, 2**63, 10**20, True, False, 1.0, 1.5, math.nan, math.inf, "3", None, np.int64(3)]
    junk += [np.uint8(3), np.float64(2.0), [3], 3 + 0j]
    return st.one_of(st.sampled_from(list(good)), st.sampled_from(list(good)), st.sampled_from(junk))


flags = st.sampled_from([True, False, None, 0, 1, "yes", "", np.bool_(True), [], [1], 2, math.nan])
conventions = st.sampled_from(
    [*yumi_pin.Convention, "abb", "seed", "abb", "seed", "ABB", "", None, 1, "both", b"abb", "seed "]
)
references = st.one_of(
    st.sampled_from(
        [
            *yumi_pin.vocabulary.Reference,
            "z",
            "y",
            "axis1",
            "x",
            "Z",
            "",
            None,
            3,
            b"z",
            [0, 0, 1],
            [0.0, 0.0, -1.0],
            np.array([1e-200, 0, 0]),
            np.array([1e200, 1e200, 0]),
            np.array([1e308, 1e308, 1e308]),
            np.array([5e-324, 0, 0]),
            np.array([-0.0, -0.0, -0.0]),
            [0, 0, 0],
            [math.nan, 0, 1],
            [math.inf, 0, 0],
            [1, 2],
            [1, 2, 3, 4],
            [1j, 0, 0],
            [True, False, False],
            ["0", "0", "1"],
            np.array([[0, 0, 1]]),
            np.array([0, 0, 1], dtype="timedelta64[s]"),
            (0.6, 0.0, 0.8),
        ]
    ),
    st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=3, max_size=3).map(np.array),
)
arms = st.sampled_from([YUMI, YUMI, YUMI, IIWA, "yumi", "iiwa", "YUMI", None, "nope", "", 1, object()])
FRAMES = ["base", "tool0", "base_link", "F0", "F4", "F7", "seed_F4", "wcp", "link_3", "F8", "F-1", "nope", ""]
frames = st.sampled_from([*FRAMES, *FRAMES, None, 1, b"base", "BASE", "tool0 "])
configs = st.sampled_from(
    [
        None,
        None,
        (1, 1, 1),
        (-1, 1, -1),
        (1, -1, -1),
        [1, 1],
        (0, 1, 1),
        (2, 1, 1),
        "++-",
        (1.0, 1, 1),
        (True, 1, 1),
        np.array([1, 1, 1]),
        (1, 1, 1, 1),
        (math.nan, 1, 1),
        "abc",
        1,
    ]
)
engines = st.sampled_from(["auto", "numpy", "numba", "auto", "", None, "cuda", 1, "NUMPY"])
workers = st.sampled_from([None, 1, 1, 0, -1, 1.5, "2", True, 2**63, math.nan])
progress = st.sampled_from([None, None, lambda *a: None, 1, "x", print])
names = st.sampled_from([None, "jt", "", "a b", "1x", "x" * 300, "p\n", 1, "pHome", "_x", "ä"])


RAPID = [*fz.rapid_texts(), None, 1, b"[[0,0,0,0,0,0]]"]


@st.composite
def tool_poses(draw) -> np.ndarray:
    """A tool0 pose (4 x 4, metres): reachable, or junk (not a rotation, NaN, wrong shape ...)."""
    kind = draw(st.integers(0, 9))
    good = yumi_pin.fk(draw(fz.within_limits(YUMI)))
    if kind < 5:
        return good
    if kind == 5:
        bad = good.copy()
        bad.flat[draw(st.integers(0, 15))] = draw(st.sampled_from(SPECIAL_FLOATS))
        return bad
    if kind == 6:
        return _dtype_variant(good, draw(st.sampled_from(DTYPES)))
    if kind == 7:
        return draw(st.sampled_from([*SHAPES, (3, 4), (4, 3), (3, 3), (4, 4, 1)]).flatmap(_shaped))
    if kind == 8:
        bad = good.copy()
        bad[:3, :3] *= draw(st.sampled_from([2.0, -1.0, 0.0, 1e-300, 1 + 1e-6]))
        return bad
    return draw(st.sampled_from(NOT_ARRAYS))


def rotations() -> st.SearchStrategy:
    return st.one_of(
        tool_poses().map(lambda p: p[:3, :3] if isinstance(p, np.ndarray) and p.shape == (4, 4) else p),
        st.sampled_from([np.eye(3), np.diag([1.0, -1.0, -1.0]), np.zeros((3, 3)), -np.eye(3)]),
        st.sampled_from([np.eye(3) + 1j, np.eye(3).astype(complex), np.eye(3) > 0, np.eye(3).astype(object)]),
        st.sampled_from(
            [np.array([[0.0, 0, 1], [0, 1, 0], [-1, 0, 0]]), np.array([[0.0, 0, -1], [0, 1, 0], [1, 0, 0]])]
        ),
    )


def _screws_of(q: np.ndarray, kind: int):
    s = yumi_pin.kinematics.seed_screws(q)
    return [
        s,
        s[:, :3],
        s[:, :1],
        s * 1e300,
        s * 1e-300,
        np.zeros((6, 7)),
        s.T,
        s[:3],
        s + 1j,
        s.astype(object),
    ][kind]


screws = st.one_of(
    st.tuples(fz.within_limits(YUMI), st.integers(0, 9)).map(lambda t: _screws_of(*t)),
    st.sampled_from(NOT_ARRAYS),
    _with_special(st.just(np.ones((6, 4)))),
)


@st.composite
def line_sets(draw):
    """``describe``'s axes and lines: joint axes of a pose, or junk lines (bypassing validation)."""
    q = draw(fz.within_limits(YUMI))
    lines = list(yumi_pin.joint_axes(q))
    k = draw(st.integers(0, 7))
    axes = tuple(sorted(draw(st.lists(st.integers(1, 7), min_size=k, max_size=k, unique=True))))
    chosen = [lines[a - 1] for a in axes]
    mode = draw(st.integers(0, 5))
    if mode == 1:
        axes = draw(st.sampled_from([(), (0, 1), (1, 1), (1.5, 2), ("a", "b"), (1,), None, (8, 9)]))
    if mode == 2 and chosen:
        direction = draw(st.sampled_from([[0, 0, 0], [math.nan, 0, 1], [1e300, 0, 0], [1e-300, 0, 0]]))
        try:
            chosen[0] = yumi_pin.geometry.Line(np.array(direction, float), chosen[0].point)
        except ValueError as exc:  # a Line refuses a zero or non-finite direction itself
            assert "a line's direction" in str(exc)
    if mode == 3:
        chosen = draw(st.sampled_from([[], None, "lines", [1, 2], chosen[:1]]))
    return axes, chosen


PATHS = [
    "out.urdf",
    "out.srdf",
    "sub/dir/out.urdf",
    "",
    ".",
    "/proc/version",
    "/proc/nope/x",
    "a\x00b",
    None,
    1,
]
URDFS = [
    None,
    yumi_pin.kinematics.URDF_PATH,
    str(REPO / "urdf" / "iiwa14.urdf"),
    "missing.urdf",
    "",
    ".",
    "/dev/null",
    1,
]

#: Every parameter's values, by name; (function, parameter) overrides where a name means more.
PARAMS: dict[str, st.SearchStrategy] = {
    "q": poses(),
    "convention": conventions,
    "reference": references,
    "tol": numbers(),
    "tol_deg": numbers(),
    "arm": arms,
    "frame": frames,
    "point": st.one_of(st.none(), frames),
    "angular_first": flags,
    "length": numbers(),
    "rtol": numbers(0.999, 2.0),
    "max_iter": whole(1, 10, 50, 200, 400),
    "corank": whole(1, 2, 3),
    "rank": st.one_of(st.none(), whole(1, 3, 4, 5, 6, 7)),
    "joint": st.one_of(st.none(), whole(1, 2, 3, 4, 5, 6, 7, 8)),
    "delta": numbers(),
    "max_step": numbers(1e-6, 1e-200),
    "clearance": numbers(),
    "refine_below": numbers(),
    "refine": flags,
    "thorough": st.one_of(st.just(False), flags),
    "other_solutions": st.one_of(st.just(False), flags),
    "within_limits": flags,
    "config": configs,
    "step": numbers(0.6, 0.9, 2 * PI),
    "singular_distance": st.one_of(st.just(False), flags),
    "progress": progress,
    "pose": tool_poses(),
    "arm_angle": numbers(),
    "engine": engines,
    "chunk": st.one_of(st.none(), whole(1, 2, 1000)),
    "workers": workers,
    "method": st.sampled_from(["vectorised", "reference", "vectorised", "", None, "loop", 1]),
    "t": st.sampled_from(
        [
            None,
            None,
            np.arange(3.0),
            np.arange(3.0)[::-1],
            np.array([0, math.nan, 1]),
            np.arange(2.0),
            "t",
            1j,
        ]
    ),
    "jump": numbers(),
    "name": names,
    "digits": whole(0, 1, 4, 10, 17, 20, 100),
    "conf": st.sampled_from(
        [(0, 0, 0, 4), (0, -1, 0, 1), (0, 0, 0), (1.5, 0, 0, 0), ("a", 0, 0, 0), None, (0,) * 5]
    ),
    "text": st.sampled_from(RAPID),
    "case": st.sampled_from(
        [*(e.case for e in yumi_pin.seed.paper_examples()), "a2a", "fig4", "", None, 1, "A9", "x" * 999]
    ),
    "joints": st.sampled_from(
        [None, [2, 3, 4, 5], (1, 3), [1, 1], [0], [8], [], "1,2", [1.5], [True, 2], range(1, 8)]
    ),
    "starts": whole(1, 2, 3),
    "seed": whole(0, 1, 7, 2**32),
    "samples": whole(1, 10, 100),
    "path": st.sampled_from(PATHS),
    "backend": st.sampled_from(
        ["pinocchio", "mujoco", "yourdfpy", "pinocchio", "", None, 1, "PINOCCHIO", "robots"]
    ),
    "axes_1_to_6": st.one_of(
        fz.within_limits(YUMI).map(lambda q: q[:6]),
        st.sampled_from(SHAPES).flatmap(_shaped),
        _with_special(fz.within_limits(YUMI).map(lambda q: q[:6])),
        st.sampled_from(NOT_ARRAYS),
    ),
    "eax_a": st.one_of(st.none(), numbers(), st.just(np.zeros(2))),
    "screws": screws,
    "rotation": rotations(),
    "amap": st.sampled_from([None, None, "map", 1]),
    "i": whole(0, 1, 2, 3),
    "psi": numbers(),
}
STACKS = poses(stack=True)
OVERRIDES: dict[tuple[str, str], st.SearchStrategy] = {
    **{(f, "q"): STACKS for f in ("check_path", "classify_batch", "clearance", "screen")},
    ("self_collision", "q"): st.one_of(poses(), STACKS),
    ("format_jointtarget", "q"): st.one_of(poses(), STACKS),
    ("to_abb", "q"): st.one_of(poses(), STACKS),
    # slow when valid: a fine sweep, many starts or samples, a long move (kept to what runs in seconds)
    ("arm_angle_map", "step"): numbers(0.6, 0.9, 2 * PI).filter(
        lambda s: not (isinstance(s, float) and 0 < s < 0.3)
    ),
    ("best_arm_angle", "step"): numbers(0.6, 0.9, 2 * PI).filter(
        lambda s: not (isinstance(s, float) and 0 < s < 0.3)
    ),
    # tables(tol=1.0) takes over 10 s, tables(tol=1e10) over a minute
    ("tables", "tol"): numbers().filter(lambda v: not (isinstance(v, float | int) and abs(v) > 0.2)),
    ("tables", "tol_deg"): numbers().filter(lambda v: not (isinstance(v, float | int) and abs(v) > 10)),
    ("move_arm_angle", "delta"): numbers().filter(lambda v: not (isinstance(v, float) and 1 < abs(v) < 1e6)),
    ("escape", "q"): st.one_of(_good_q(), poses()),
    ("build_model", "urdf"): st.one_of(st.none(), st.sampled_from(URDFS)),
    ("load_models", "path"): st.sampled_from(URDFS),
    # the search of the other solutions takes 7 to 14 s at a pose with q2 = q6 = 0
    ("escape", "other_solutions"): st.sampled_from([False, 0, None, "", []]),
}
#: Arguments given before the drawn ones (a call would otherwise run for minutes).
FIXED: dict[str, dict] = {
    "srdf_string": {"samples": 50},
    "lowest_rank": {"starts": 2},
    "arm_angle_map": {"step": 0.6},  # the default (2 deg) takes 5 to 18 s a pose
    "best_arm_angle": {"step": 0.6},
    "escape": {"other_solutions": False},  # the default (True) takes 7 to 14 s where q2 = q6 = 0
}
#: Parameters drawn every time (others are drawn half the time, else left to their defaults).
ALWAYS: dict[str, set[str]] = {"from_abb": {"eax_a"}, "ik": {"arm_angle"}}


def _parameters(name: str) -> list[inspect.Parameter]:
    fn = public(name)
    return [
        p
        for p in inspect.signature(fn).parameters.values()
        if p.kind not in (inspect.Parameter.VAR_POSITIONAL, inspect.Parameter.VAR_KEYWORD)
    ]


#: Parameters drawn together (their values must match): (names, a strategy of a tuple of them).
TOGETHER: dict[str, tuple[tuple[str, ...], st.SearchStrategy]] = {
    "describe": (("axes", "lines"), line_sets()),
}


def _strategy(name: str, parameter: str) -> st.SearchStrategy | None:
    together = TOGETHER.get(name)
    if together is not None and parameter in together[0]:
        return together[1]
    return OVERRIDES.get((name, parameter), PARAMS.get(parameter))


@st.composite
def calls(draw, name: str) -> dict:
    """The keyword arguments of one call of ``name``: the first parameter always (the data), the
    others each half the time (else their defaults)."""
    kwargs = dict(FIXED.get(name, {}))
    together = TOGETHER.get(name, ((), None))
    if together[1] is not None:
        kwargs.update(zip(together[0], draw(together[1]), strict=True))
    for i, p in enumerate(_parameters(name)):
        if p.name in together[0]:
            continue
        required = p.default is inspect.Parameter.empty
        if required or i == 0 or p.name in ALWAYS.get(name, ()) or draw(st.booleans()):
            kwargs[p.name] = draw(_strategy(name, p.name))
    return kwargs


# ---- checking one call -------------------------------------------------------------------------------

#: Functions that may return NaN as their (whole) answer, and why.
NAN_ANSWERS = {
    "arm_angle_rate": "NaN at a kinematic singularity (documented)",
}


def _bad_numbers(value, path: str = "", depth: int = 0) -> list[tuple[str, float]]:
    """Non-finite numbers in ``value`` (a result): (path, value) pairs."""
    if depth > 8:
        return []
    if isinstance(value, bool | np.bool_ | str | bytes | enum.Enum) or value is None:
        return []
    if isinstance(value, float | np.floating | complex | np.complexfloating):
        return [] if np.isfinite(value) else [(path, value)]
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "fc" and value.size and not np.all(np.isfinite(value)):
            return [
                (
                    f"{path}[{int(np.flatnonzero(~np.isfinite(value))[0])}]",
                    value.flat[np.flatnonzero(~np.isfinite(value))[0]],
                )
            ]
        if value.dtype.kind == "O":
            return [p for i, v in enumerate(value.flat) for p in _bad_numbers(v, f"{path}[{i}]", depth + 1)]
        return []
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return [
            p
            for f in dataclasses.fields(value)
            if not f.name.startswith("_")  # private state (IKResult's search windows hold +-inf)
            for p in _bad_numbers(getattr(value, f.name), f"{path}.{f.name}", depth + 1)
        ]
    if isinstance(value, Mapping):
        return [p for k, v in value.items() for p in _bad_numbers(v, f"{path}[{k!s}]", depth + 1)]
    if isinstance(value, list | tuple):
        return [p for i, v in enumerate(value) for p in _bad_numbers(v, f"{path}[{i}]", depth + 1)]
    return []


def _ours(kind: type) -> bool:
    """ValueError itself or one of the package's (yumi_pin.errors, RapidError): not a library's
    ValueError subclass leaking out (numpy's LinAlgError and AxisError are ValueErrors too)."""
    return kind is ValueError or kind.__module__.split(".")[0] == "yumi_pin"


def _snapshot(value, depth: int = 0):
    """A copy of an argument to compare with after the call (a State by its joint values)."""
    if depth > 4:
        return value
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, State):
        return ("State", value.q.copy())
    if isinstance(value, list):
        return [_snapshot(v, depth + 1) for v in value]
    if isinstance(value, tuple):
        return tuple(_snapshot(v, depth + 1) for v in value)
    return value


def _same(a, b) -> bool:
    """Whether argument ``a`` still equals its snapshot ``b`` (arrays elementwise, NaN alike)."""
    if isinstance(a, State):
        return isinstance(b, tuple) and len(b) == 2 and _same(a.q, b[1])
    if isinstance(a, np.ndarray) and isinstance(b, np.ndarray):
        if a.shape != b.shape or a.dtype != b.dtype:
            return False
        if a.dtype.kind in "fc":
            return bool(np.array_equal(a, b, equal_nan=True))
        if a.dtype.kind == "O":
            return all(_same(x, y) for x, y in zip(a.flat, b.flat, strict=True))
        return bool(np.all(a == b))
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    try:
        return a is b or bool(a == b)
    except (ValueError, TypeError):
        return False


def _shown(kwargs: dict) -> str:
    def one(v) -> str:
        if isinstance(v, np.ndarray):
            return f"np.array({v.tolist()!r:.200}, dtype={v.dtype})"
        if isinstance(v, State):
            return f"State({v.q.tolist()!r}, {v.arm.name})"
        text = repr(v)
        return text if len(text) < 200 else text[:197] + "..."

    return ", ".join(f"{k}={one(v)}" for k, v in kwargs.items())


def _sane(name: str, result, kwargs: dict, example: str, group: str) -> None:
    """What a returned result must be: no infinity anywhere; a finite answer where the function
    returns an array or a number (NaN inside result objects marks "not computed"/"undefined")."""
    bad = _bad_numbers(result)
    infinite = [
        (p, v)
        for p, v in bad
        if not (isinstance(v, complex | np.complexfloating) or math.isnan(float(np.real(v))))
        and not str(p).endswith(".pitch")  # a pure moment's pitch is infinite by definition (Wrench)
    ]
    if infinite:
        where = ", ".join(f"{p or 'the result'}={v}" for p, v in infinite[:4])
        fz.fail(group, "infinite result", where, example, re_path(infinite))
    top = isinstance(result, np.ndarray | float | np.floating)
    if top and bad and name not in NAN_ANSWERS:
        where = ", ".join(f"{p or 'the result'}={v}" for p, v in bad[:4])
        fz.fail(group, "non-finite answer", where, example, re_path(bad))
    if isinstance(result, np.ndarray) and result.dtype.kind not in "biuf":
        fz.fail(group, "odd dtype", f"returned an array of dtype {result.dtype}", example, str(result.dtype))
    if name in ("fk", "frame_placement") and isinstance(result, np.ndarray) and np.all(np.isfinite(result)):
        r = result[..., :3, :3]
        if not np.allclose(r @ np.swapaxes(r, -1, -2), np.eye(3), atol=1e-9) or not np.allclose(
            result[..., 3, :], [0, 0, 0, 1]
        ):
            fz.fail(group, "insane result", "not a rigid transform", example, "not rigid")
    if name == "singular_values" and isinstance(result, np.ndarray) and result.size:
        if np.any(result < 0) or np.any(np.diff(result) > 1e-12 * max(1.0, float(result.max()))):
            fz.fail(group, "insane result", f"singular values {result}", example, "not sorted non-negative")


def re_path(found: list[tuple[str, object]]) -> str:
    import re

    return ", ".join(sorted({re.sub(r"\[\d+\]", "[i]", p) for p, _ in found}))[:200]


def check_call(name: str, kwargs: dict, group: str | None = None):
    """Call ``yumi_pin.<name>(**kwargs)`` under the rules of this file; return its result or None."""
    group = group or f"api {name}"
    fn = public(name)
    example = f"yumi_pin.{name}({_shown(kwargs)})"
    originals = {k: _snapshot(v) for k, v in kwargs.items()}
    start = time.perf_counter()
    result = None
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        warnings.simplefilter("error", np.exceptions.ComplexWarning)
        try:
            result = fz.within(CALL_SECONDS, fn, **kwargs)
            outcome = "returned"
        except fz.TimedOut as exc:
            fz.RECORD.case(group, "timeout", CALL_SECONDS, example)
            fz.fail(group, "timed out", str(exc), example, "timeout")
            return None
        except np.exceptions.ComplexWarning as exc:
            fz.RECORD.case(group, "ComplexWarning", time.perf_counter() - start, example)
            fz.fail(group, "ComplexWarning", str(exc), example, fz.innermost_cause(exc))
            return None
        except ValueError as exc:
            outcome = type(exc).__name__
            if not _ours(type(exc)):  # numpy's LinAlgError and AxisError, UnicodeDecodeError ...
                fz.RECORD.case(group, "traceback", time.perf_counter() - start, example)
                message = f"{type(exc).__module__}.{type(exc).__name__}: {exc}"[:400]
                fz.fail(group, "wrong exception type", message, example, fz.innermost_cause(exc))
                return None
            if not str(exc).strip():
                fz.fail(group, "empty message", f"{type(exc).__name__}()", example, fz.innermost_cause(exc))
        except Exception as exc:
            fz.RECORD.case(group, "traceback", time.perf_counter() - start, example)
            fz.fail(
                group,
                "wrong exception type",
                f"{type(exc).__name__}: {exc}"[:400],
                example,
                fz.innermost_cause(exc),
            )
            return None
    fz.RECORD.case(group, outcome, time.perf_counter() - start, example)
    for w in seen:
        fz.RECORD.form(f"warnings of {name}", f"{w.category.__name__}: {w.message}")
    if not all(_same(kwargs[k], originals[k]) for k in kwargs):
        changed = [k for k in kwargs if not _same(kwargs[k], originals[k])]
        fz.fail(group, "changed its argument", f"{', '.join(changed)} changed", example, ", ".join(changed))
    if outcome == "returned":
        _sane(name, result, kwargs, example, group)
    return result


# ---- the tests -------------------------------------------------------------------------------------------


def test_every_public_function_has_a_strategy():
    """Every public function (and each of its parameters) is fuzzed, or said not to be and why."""
    missing = []
    for name in API_FUNCTIONS:
        for p in _parameters(name):
            if _strategy(name, p.name) is None:
                missing.append(f"{name}({p.name}=...): no values in PARAMS")
    stale = [k for k in fz.API_BUDGET if k not in API_FUNCTIONS]
    stale += [f"{f}.{p}" for f, p in OVERRIDES if f not in API_FUNCTIONS]
    assert not missing and not stale, "\n".join(missing + [f"{s}: stale" for s in stale])


def test_the_ci_budget():
    """At least 2,000 generated cases per CI run, over both fuzz files."""
    total = fz.ci_total(API_FUNCTIONS, INVARIANT)
    assert total >= 2000, total


def _fuzz_function(name: str) -> None:
    group = f"api {name}"

    @fz.fuzz_settings(fz.api_budget(name))
    @given(kwargs=calls(name))
    def fuzz(kwargs):
        if name == "best_arm_angle" and kwargs.get("amap") == "map":
            try:
                kwargs["amap"] = yumi_pin.arm_angle_map(
                    yumi_pin.fk(np.radians([10, 20, 30, 40, 50, 60, 70])), step=0.6
                )
            except ValueError:
                kwargs["amap"] = None
        with _in_a_folder():
            check_call(name, kwargs)

    fuzz()
    fz.raise_collected(group)


class _in_a_folder:
    """A temporary working folder for the call (write_urdf and write_srdf write relative paths)."""

    def __enter__(self):
        import contextlib
        import tempfile

        self._tmp = tempfile.TemporaryDirectory(prefix="yumi-fuzz-api-")
        self._cd = contextlib.chdir(self._tmp.name)
        self._cd.__enter__()
        (Path(self._tmp.name) / "sub").mkdir()
        return self

    def __exit__(self, *exc):
        self._cd.__exit__(*exc)
        self._tmp.cleanup()


@pytest.mark.parametrize("name", API_FUNCTIONS)
def test_fuzz_function(name):
    _fuzz_function(name)


# ---- invariance: q1 + 2 pi, q7 + 2 pi ---------------------------------------------------------------


def _plain(value, depth: int = 0):
    """A result as dicts, lists and numbers, for :func:`fuzzing.differences`."""
    if depth > 8:
        return repr(value)
    if isinstance(value, enum.Enum):
        return str(value.value)
    if isinstance(value, np.ndarray):
        return _plain(value.tolist(), depth + 1)
    if isinstance(value, np.generic):
        return value.item()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = [f.name for f in dataclasses.fields(value) if not f.name.startswith("_")]
        return {f: _plain(getattr(value, f), depth + 1) for f in fields}
    if isinstance(value, Mapping):
        return {
            str(k.value if isinstance(k, enum.Enum) else k): _plain(v, depth + 1) for k, v in value.items()
        }
    if isinstance(value, list | tuple):
        return [_plain(v, depth + 1) for v in value]
    if isinstance(value, yumi_pin.geometry.Line | yumi_pin.geometry.Plane):
        return _plain(vars(value), depth + 1)
    return value


def _oriented_null_space(n: np.ndarray) -> np.ndarray:
    """One null vector is oriented (by the minors of J, documented): compared as it is; a basis of
    two or more is any orthonormal one, so its projector is compared."""
    return n if n.shape[1] == 1 else n @ n.T


#: The functions of one pose, compared at q and at q1 or q7 + 2 pi: how to call each (radians),
#: and what makes two answers comparable (a null space as its projector, a direction up to sign).
INVARIANCE = {
    "fk": lambda q: yumi_pin.fk(q),
    "frames": lambda q: yumi_pin.kinematics.frames(q),
    "joint_placements": lambda q: yumi_pin.kinematics.joint_placements(q),
    "frame_placement": lambda q: yumi_pin.kinematics.frame_placement(q, "F4"),
    "joint_axes": lambda q: yumi_pin.joint_axes(q),
    "jacobian": lambda q: yumi_pin.jacobian(q, "tool0", "wcp"),
    "dimensionless_jacobian": lambda q: yumi_pin.kinematics.dimensionless_jacobian(q),
    "seed_screws": lambda q: yumi_pin.kinematics.seed_screws(q),
    "singular_values": lambda q: yumi_pin.kinematics.singular_values(q),
    "singular_value_ratio": lambda q: yumi_pin.kinematics.singular_value_ratio(q),
    "null_space": lambda q: _oriented_null_space(yumi_pin.kinematics.null_space(q)),
    "jacobian_minor": lambda q: yumi_pin.singularities.jacobian_minor(q),
    "config_label": lambda q: yumi_pin.config_label(q),
    "classify": lambda q: yumi_pin.classify(q),
    "lost_motion": lambda q: yumi_pin.singularities.lost_motion(q),
    "nearest_singular": lambda q: yumi_pin.nearest_singular(q),
    "kinematic_limitation": lambda q: yumi_pin.kinematic_limitation(q),
    "algorithmic_singularities": lambda q: yumi_pin.algorithmic_singularities(q, "seed", "y"),
    "arm_angle": lambda q: {"psi": yumi_pin.arm_angle(q)},
    "arm_angle_geometry": lambda q: yumi_pin.redundancy.arm_angle_geometry(q, "axis1"),
    "arm_angle_rate": lambda q: yumi_pin.redundancy.arm_angle_rate(q),
    "arm_angle_jacobian": lambda q: yumi_pin.redundancy.arm_angle_jacobian(q),
    "augmented_jacobian": lambda q: yumi_pin.redundancy.augmented_jacobian(q),
    "representation_measure": lambda q: yumi_pin.redundancy.representation_measure(q),
    "self_motion": lambda q: yumi_pin.self_motion(q),  # oriented by the minors of J (documented)
    "move_arm_angle": lambda q: {"q": yumi_pin.move_arm_angle(q, 0.05)},
    "self_collision": lambda q: yumi_pin.kinematics.collision.self_collision(q),
    "screen": lambda q: yumi_pin.screen(q[None, :]),
    "classify_batch": lambda q: list(yumi_pin.classify_batch(q[None, :]).records()),
    "escape": lambda q: yumi_pin.escape(q, 0.02, other_solutions=False),
}
INVARIANT = sorted(INVARIANCE)
#: Result fields that hold joint values (radians): compared modulo 2 pi (an echo of q agrees so).
JOINT_FIELDS = {"q", "nearest", "boundary", "start", "psi", "arm_angle"}


#: Fields left out: within-limits flags, and a search's own bookkeeping (its auxiliary unknowns, a
#: null vector of either sign, its iteration count and residual), which depends on the start.
SOLVER_FIELDS = {"extra", "iterations", "residual"}
#: Functions that search (a pose nearest to q, a boundary, an escape): their answers from two
#: starts agree to about the search's tolerance (its steps stop at PROJECTION_STEP_TOL = 1e-7 rad;
#: answers differ by up to ~1e-6 rad), so to 1e-5; the others to 1e-9.
SEARCHES = {"classify", "classify_batch", "escape", "kinematic_limitation", "nearest_singular"}


def _dropped(key: str) -> bool:
    return "within_limits" in key or key in SOLVER_FIELDS


def _period(key: str) -> float | None:
    if key in JOINT_FIELDS:
        return 2 * PI
    if key.endswith("_deg"):
        return 360.0
    return None


@pytest.mark.parametrize("name", INVARIANT)
def test_one_turn_of_q1_or_q7_changes_nothing(name):
    group = f"api-invariance {name}"

    @fz.fuzz_settings(fz.API_INVARIANCE)
    @given(q=fz.within_limits(YUMI), joint=st.sampled_from([0, 6]))
    def fuzz(q, joint):
        turned = q.copy()
        turned[joint] += 2 * PI
        example = f"{name} at q={q.tolist()!r} vs q{joint + 1} + 2 pi"
        answers = []
        for pose in (q, turned):
            start = time.perf_counter()
            try:
                answers.append(("ok", _plain(fz.within(CALL_SECONDS, INVARIANCE[name], pose))))
            except ValueError as exc:
                answers.append(("ValueError", str(exc)))
            except fz.TimedOut:
                fz.fail(group, "timed out", "timed out", example, "timeout")
                return
            except Exception as exc:
                fz.fail(
                    group,
                    "wrong exception type",
                    f"{type(exc).__name__}: {exc}",
                    example,
                    fz.innermost_cause(exc),
                )
                return
            fz.RECORD.case(group, answers[-1][0], time.perf_counter() - start, example)
        (k0, a), (k1, b) = answers
        if k0 != k1:
            fz.fail(
                group,
                "invariance",
                f"{k0} at q, {k1} at q{joint + 1} + 2 pi: {a if k0 != 'ok' else b}",
                example,
                f"{k0}/{k1}",
            )
            return
        if k0 != "ok":
            return
        root = {"result": a}, {"result": b}
        atol = 1e-5 if name in SEARCHES else 1e-9
        diffs = fz.differences(*root, drop=_dropped, angle_key=_period, rtol=1e-9, atol=atol)
        if diffs:
            import re

            cause = ", ".join(sorted({re.sub(r"\[\d+\]", "[i]", d.split(":")[0]) for d in diffs}))[:200]
            fz.fail(group, "invariance", "; ".join(diffs[:6]), example, cause)

    fuzz()
    fz.raise_collected(group)


fz.set_ci_total(fz.ci_total(API_FUNCTIONS, INVARIANT))
