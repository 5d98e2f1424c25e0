"""What the fuzz suites share (tests/test_fuzz_cli.py, tests/test_fuzz_api_all.py, benchmarks/fuzz.py):
the hypothesis settings of each test, a call guarded by a time limit, the checks of an answer
(strict JSON, no negative zero, one result the same as another up to echoed fields), the strategies
of typed junk, and a record of every case run and every problem met.

Profiles, chosen by the environment (only these tests use them; nothing is loaded globally):

- ``YUMI_PIN_FUZZ=ci`` (the default): each test's :data:`BUDGET` of examples, derandomized (the
  same cases every run), no example database, no deadline.
- ``YUMI_PIN_FUZZ=long``: not derandomized, every budget scaled so that the suite runs about
  ``YUMI_PIN_FUZZ_N`` cases in all (default ten times the CI total).

``YUMI_PIN_FUZZ_COLLECT=1`` records each problem and carries on (a test then fails at its end,
listing every distinct problem it met, instead of at the first one, shrunk); ``benchmarks/fuzz.py``
sets it. ``YUMI_PIN_FUZZ_REPORT=PATH`` writes the record (cases and outcomes per command or function,
the problems, deduplicated, the stderr and warning forms seen, the slowest cases) there as JSON when
the tests end.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import math
import os
import re
import signal
import threading
import time
from collections import Counter, defaultdict
from collections.abc import Callable
from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, Phase, settings
from hypothesis import strategies as st

# ---- profiles and budgets --------------------------------------------------------------------------

PROFILES = ("ci", "long")
PROFILE = os.environ.get("YUMI_PIN_FUZZ", "").strip().lower() or "ci"
if PROFILE not in PROFILES:
    raise RuntimeError(f"YUMI_PIN_FUZZ={PROFILE!r}: use one of {', '.join(PROFILES)} (default ci)")
COLLECT = os.environ.get("YUMI_PIN_FUZZ_COLLECT", "").strip() not in ("", "0")
REPORT_PATH = os.environ.get("YUMI_PIN_FUZZ_REPORT", "").strip() or None

#: Examples per CI run of each fuzz test ("cli COMMAND", "cli-invariance COMMAND", "api FUNCTION",
#: "api-invariance FUNCTION"): what each command or function costs decides its share. The API's
#: functions not named here get :data:`API_DEFAULT`; a test checks that every entry is used.
BUDGET: dict[str, int] = {
    # the command line: fast commands get many cases, the slow ones (a sweep, a search) few
    "cli (no command)": 30,
    "cli tables": 8,
    "cli fk": 200,
    "cli arm-angle": 180,
    "cli classify": 220,
    "cli check-path": 120,
    "cli atlas": 30,
    "cli ik": 150,
    "cli arm-angles": 20,
    "cli escape": 80,
    "cli show": 50,
    "cli gallery": 20,
    "cli urdf": 50,
    "cli srdf": 40,
    "cli mjcf": 40,
    "cli joints": 50,
    "cli collisions": 150,
    "cli lowest-rank": 50,
    "cli-invariance fk": 60,
    "cli-invariance arm-angle": 50,
    "cli-invariance classify": 50,
    "cli-invariance collisions": 40,
    "cli-invariance escape": 25,
    "cli-invariance classify --file": 30,
    "cli-invariance check-path": 30,
}
#: Examples per CI run of each public function of yumi_pin that takes user data.
API_DEFAULT = 25
API_BUDGET: dict[str, int] = {
    "arm_angle_map": 8,
    "best_arm_angle": 8,
    "escape": 15,
    "tables": 4,
    "lowest_rank": 10,
    "srdf_string": 8,
    "write_srdf": 5,
    "load_robot": 10,
    "load_models": 10,
    "kinematic_limitation": 20,
    "classify": 40,
    "move_arm_angle": 30,
    "check_path": 30,
    "classify_batch": 30,
}
#: Examples per CI run of the API's invariance test (q1 or q7 plus 2 pi), one per function.
API_INVARIANCE = 12


def api_budget(name: str) -> int:
    return API_BUDGET.get(name, API_DEFAULT)


def ci_total(api_functions: list[str], invariance_functions: list[str]) -> int:
    """Examples of one CI run of both files: the CLI's budgets and the API's."""
    return (
        sum(BUDGET.values())
        + sum(api_budget(n) for n in api_functions)
        + API_INVARIANCE * len(invariance_functions)
    )


def long_total(default: int) -> int:
    """``YUMI_PIN_FUZZ_N``: the cases the long profile aims at in all (``default`` if unset)."""
    text = os.environ.get("YUMI_PIN_FUZZ_N", "").strip()
    if not text:
        return default
    if not text.isdigit() or int(text) < 1:
        raise RuntimeError(f"YUMI_PIN_FUZZ_N={text!r}: give a positive whole number of cases")
    return int(text)


#: Set by the test files once they know the API's functions: the CI total both files make.
_TOTAL: dict[str, int] = {}


def set_ci_total(total: int) -> None:
    _TOTAL["ci"] = total


def examples(ci_examples: int) -> int:
    """``ci_examples`` in the CI profile; scaled to the long run's total in the long one."""
    if PROFILE == "ci":
        return ci_examples
    total = _TOTAL.get("ci", sum(BUDGET.values()))
    return max(1, round(ci_examples * long_total(10 * total) / total))


def fuzz_settings(ci_examples: int) -> settings:
    """The settings of one fuzz test: ``ci_examples`` examples in CI (derandomized), scaled in the
    long profile (random); no deadline, no database, the slow-data health checks off. A failure is
    shrunk to a minimal case; CI skips hypothesis' "explain" phase (it reruns a failing case many
    times over to say which parts matter, minutes for the slower commands)."""
    phases = list(Phase) if PROFILE == "long" else [p for p in Phase if p.name != "explain"]
    return settings(
        max_examples=examples(ci_examples),
        phases=phases,
        derandomize=PROFILE == "ci",
        deadline=None,
        database=None,
        print_blob=PROFILE == "long",
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.data_too_large,
            HealthCheck.filter_too_much,
            HealthCheck.function_scoped_fixture,
        ],
    )


# ---- a call with a time limit ----------------------------------------------------------------------


class _Alarm(BaseException):  # BaseException: an ``except Exception`` in the code under test lets it by
    pass


class TimedOut(Exception):
    """The guarded call did not return in time."""


def within(seconds: float, fn: Callable, *args, **kwargs):
    """``fn(*args, **kwargs)``, or :class:`TimedOut` after ``seconds``: by SIGALRM in the main thread
    (the call is interrupted, nothing keeps running), else by a daemon thread left behind."""
    if threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer"):

        def ring(signum, frame):
            raise _Alarm

        previous = signal.signal(signal.SIGALRM, ring)
        signal.setitimer(signal.ITIMER_REAL, seconds)
        try:
            return fn(*args, **kwargs)
        except _Alarm:
            raise TimedOut(f"did not return within {seconds:g} s") from None
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
    box: dict = {}

    def run() -> None:
        try:
            box["value"] = fn(*args, **kwargs)
        except BaseException as exc:
            box["error"] = exc

    worker = threading.Thread(target=run, daemon=True)
    worker.start()
    worker.join(seconds)
    if worker.is_alive():
        raise TimedOut(f"did not return within {seconds:g} s (left running in a thread)")
    if "error" in box:
        raise box["error"]
    return box["value"]


# ---- checks of an answer ---------------------------------------------------------------------------


def _reject_constant(name: str):
    raise ValueError(f"non-standard JSON constant {name}")


def strict_json(text: str):
    """``text`` parsed as JSON, refusing NaN, Infinity and -Infinity (which strict JSON lacks)."""
    return json.loads(text, parse_constant=_reject_constant)


def strict_json_lines(text: str) -> list:
    return [strict_json(line) for line in text.splitlines() if line.strip()]


#: A number printed as a negative zero: -0.0, -0.0000, -0.00e+00, -0e+00, -0 (a RAPID list); not
#: -0.001, 10-0.0 or x-0.
NEGATIVE_ZERO = re.compile(
    r"(?<![\d.])-0\.0+(?!\d)"  # -0.0, -0.0000, and the mantissa of -0.00e+00
    r"|(?<![\d.])-0[eE][+-]?0+(?!\d)"  # -0e+00
    r"|(?<![\w.])-0(?![\w.])"  # -0
)


def negative_zeros(text: str) -> list[str]:
    """The lines of ``text`` that print a negative zero (``-0.0000``, ``-0.00``, ``-0.00e+00``)."""
    return [line for line in text.splitlines() if NEGATIVE_ZERO.search(line)]


def _circular(a: float, b: float, period: float) -> float:
    return abs((a - b + period / 2) % period - period / 2)


def differences(
    a,
    b,
    *,
    drop: Callable[[str], bool] = lambda key: False,
    angle_key: Callable[[str], float | None] = lambda key: None,
    rtol: float = 1e-9,
    atol: float = 1e-9,
    path: str = "",
    period: float | None = None,
) -> list[str]:
    """Where the plain values ``a`` and ``b`` (dicts, lists, numbers, strings, None) differ: a list
    of ``"path: a != b"``. Keys for which ``drop(key)`` is true are left out (fields echoing the
    input, within-limits flags); under a key with ``angle_key(key)`` a period (360 for ``*_deg``,
    2 pi for radians), numbers are compared modulo it. Numbers agree within ``atol + rtol * |a|``
    (NaN agrees with NaN), ``atol`` in radians, metres or no unit: scaled to degrees under a key
    ending ``_deg`` and to millimetres under one ending ``_mm``."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        keys = [k for k in dict.fromkeys([*a, *b]) if not drop(str(k))]
        for k in keys:
            where = f"{path}.{k}" if path else str(k)
            if k not in a or k not in b:
                out.append(f"{where}: only in {'the first' if k in a else 'the second'}")
                continue
            sub = angle_key(str(k))
            scale = 180 / math.pi if str(k).endswith("_deg") else 1000.0 if str(k).endswith("_mm") else 1.0
            out += differences(
                a[k],
                b[k],
                drop=drop,
                angle_key=angle_key,
                rtol=rtol,
                atol=atol * scale,
                path=where,
                period=sub if sub is not None else period,
            )
        return out
    if isinstance(a, list | tuple) and isinstance(b, list | tuple):
        if len(a) != len(b):
            return [f"{path}: {len(a)} items != {len(b)} items"]
        out = []
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            out += differences(
                x, y, drop=drop, angle_key=angle_key, rtol=rtol, atol=atol, path=f"{path}[{i}]", period=period
            )
        return out
    numbers = (int, float)
    if (
        isinstance(a, numbers)
        and isinstance(b, numbers)
        and not isinstance(a, bool)
        and not isinstance(b, bool)
    ):
        x, y = float(a), float(b)
        if math.isnan(x) and math.isnan(y):
            return []
        gap = _circular(x, y, period) if period is not None and math.isfinite(x - y) else abs(x - y)
        if not gap <= atol + rtol * max(abs(x), abs(y)):
            return [f"{path}: {a!r} != {b!r}"]
        return []
    if a != b or type(a) is not type(b):
        return [f"{path}: {a!r:.200} != {b!r:.200}"]
    return []


# ---- strategies --------------------------------------------------------------------------------------

#: Numbers as typed: the specials the brief lists (huge, tiny, signed zeros, NaN and infinities in
#: every spelling float() takes), near misses, and text float() takes but a user may not mean.
SPECIAL_NUMBERS = [
    "0",
    "-0",
    "-0.0",
    "+0",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "1e15",
    "-1e15",
    "1e10",
    "400",
    "-400",
    "360",
    "-360",
    "180",
    "-180",
    "1e-300",
    "-1e-300",
    "5e-324",
    "nan",
    "-nan",
    "NaN",
    "inf",
    "-inf",
    "Infinity",
    "-Infinity",
    "1e999",
    "1_000",
    "0x10",
    " 5",
    "5 ",
    "\u0663",  # ARABIC-INDIC DIGIT THREE: float() takes it
    "\uff15",  # FULLWIDTH DIGIT FIVE
    "1,5",
    "1.5.5",
    "",
]
#: Junk that is not a number: empty, dashes, control characters, unicode, very long text.
JUNK_WORDS = [
    "",
    " ",
    "-",
    "--",
    ",",
    "x",
    "none",
    "null",
    "true",
    "\x00",
    "\n",
    "a\nb",
    "\t",
    "\x1b[31m",
    "\u202e",
    "\U0001f916",
    "é",
    "\u00a0",
    "9" * 400,
    "x" * 5000,
]


def _finite_text(x: float) -> st.SearchStrategy[str]:
    return st.sampled_from([repr(x), f"{x:g}", f"{x:.3f}", f"{x:.2e}"])


_ordinary = st.floats(-400, 400, allow_nan=False).flatmap(_finite_text)
number_text = st.one_of(
    _ordinary,
    _ordinary,
    _ordinary,
    _ordinary,
    st.integers(-400, 400).map(str),
    st.sampled_from(SPECIAL_NUMBERS),
)
#: Any word a user could type in place of a value: numbers (ordinary and special), junk, text.
junk_text = st.one_of(
    st.sampled_from(SPECIAL_NUMBERS + JUNK_WORDS),
    st.text(max_size=8),
    st.integers(-(10**12), 10**12).map(str),
)


def _safe_path(text: str) -> bool:
    """Nothing outside the test's folder: no absolute path, no way up, no home folder."""
    return not text.startswith(("/", "~", "\\")) and ".." not in text


#: Output and input names: ordinary ones, awkward ones, ones that cannot be written; always inside
#: the test's temporary folder, except a few fixed absolute names that cannot be harmed.
FIXED_PATHS = [
    "out.csv",
    "out.json",
    "out.png",
    "out.svg",
    "out.pdf",
    "out.html",
    "out.txt",
    "out",
    "sub/dir/out.png",
    "missing/",
    "-",
    ".",
    "",
    " ",
    "a\x00b",
    "é\U0001f916.png",
    "x" * 300 + ".png",
    "p.csv",
    "/proc/version",
    "/proc/nope/x.png",
    "/dev/null",
]
path_text = st.one_of(st.sampled_from(FIXED_PATHS), junk_text.filter(_safe_path))


def pose_text(n: int = 7) -> st.SearchStrategy[list[str]]:
    """Joint values as typed: mostly ``n`` numbers (ordinary or special), sometimes another count or
    junk in place of one."""
    plain = st.lists(st.floats(-180, 180, allow_nan=False).map(lambda x: f"{x:.4f}"), min_size=n, max_size=n)
    return st.one_of(
        plain,
        plain,
        st.lists(number_text, min_size=n, max_size=n),
        st.lists(number_text, min_size=n, max_size=n),
        st.lists(number_text, max_size=n + 2),
        st.lists(st.one_of(number_text, junk_text), min_size=n, max_size=n),
    )


def within_limits(arm, margin: float = 1e-6) -> st.SearchStrategy[np.ndarray]:
    """A pose (radians) inside ``arm``'s joint limits (by ``margin``)."""
    lo, hi = np.asarray(arm.lower) + margin, np.asarray(arm.upper) - margin
    return st.tuples(
        *[st.floats(float(a), float(b), allow_nan=False) for a, b in zip(lo, hi, strict=True)]
    ).map(np.array)


# ---- the record ----------------------------------------------------------------------------------------


def _mask(text: str) -> str:
    """``text`` with its numbers masked: messages that differ only in values are one problem."""
    return re.sub(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", "#", text)[:300]


class Record:
    """Cases run and their outcomes per group (a command, a function), the problems met (by group,
    kind and cause, with the shortest example), the forms of stderr lines and warnings seen, and the
    slowest cases."""

    def __init__(self) -> None:
        self.started = time.perf_counter()
        self.outcomes: dict[str, Counter] = defaultdict(Counter)
        self.problems: dict[tuple[str, str, str], dict] = {}
        self.forms: dict[str, Counter] = defaultdict(Counter)
        self.slowest: dict[str, tuple[float, str]] = {}

    def case(self, group: str, outcome: str, seconds: float = 0.0, example: str = "") -> None:
        self.outcomes[group]["cases"] += 1
        self.outcomes[group][outcome] += 1
        if seconds > self.slowest.get(group, (-1.0, ""))[0]:
            self.slowest[group] = (seconds, example[:500])

    def form(self, kind: str, text: str) -> None:
        self.forms[kind][_mask(text)[:120]] += 1

    def problem(self, group: str, kind: str, message: str, example: str, cause: str | None = None) -> None:
        key = (group, kind, cause if cause is not None else _mask(message))
        self.outcomes[group]["failures"] += 1
        found = self.problems.get(key)
        if found is None:
            self.problems[key] = {
                "group": group,
                "kind": kind,
                "cause": key[2],
                "message": message[:2000],
                "example": example[:2000],
                "count": 1,
            }
            return
        found["count"] += 1
        if len(example) < len(found["example"]):
            found["example"], found["message"] = example[:2000], message[:2000]

    def problems_of(self, group: str) -> list[dict]:
        return [p for p in self.problems.values() if p["group"] == group]

    def summary(self) -> dict:
        groups = {}
        for g in sorted(self.outcomes):
            c = self.outcomes[g]
            groups[g] = {
                "cases": c["cases"],
                **{k: v for k, v in sorted(c.items()) if k not in ("cases", "failures")},
                "tracebacks": c["traceback"],
                "failures": c["failures"],
                "slowest_s": round(self.slowest.get(g, (0.0, ""))[0], 3),
                "slowest_case": self.slowest.get(g, (0.0, ""))[1],
            }
        return {
            "profile": PROFILE,
            "collect": COLLECT,
            "cases": sum(c["cases"] for c in self.outcomes.values()),
            "tracebacks": sum(c["traceback"] for c in self.outcomes.values()),
            "failures": sum(c["failures"] for c in self.outcomes.values()),
            "distinct_problems": len(self.problems),
            "seconds": round(time.perf_counter() - self.started, 1),
            "groups": groups,
            "problems": sorted(self.problems.values(), key=lambda p: (p["group"], p["kind"], p["cause"])),
            "forms": {k: dict(v.most_common(40)) for k, v in sorted(self.forms.items())},
        }

    def write(self, path: str | Path) -> None:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.summary(), indent=2, default=str) + "\n", encoding="utf-8")


RECORD = Record()
if REPORT_PATH is not None:
    atexit.register(RECORD.write, REPORT_PATH)

_KINDS: dict[str, type[AssertionError]] = {}


def failure(kind: str) -> type[AssertionError]:
    """An AssertionError subclass per kind of problem, so hypothesis reports each kind as its own bug
    (it tells bugs apart by exception type and place)."""
    if kind not in _KINDS:
        name = "".join(w.capitalize() for w in re.split(r"\W+", kind) if w) or "Problem"
        _KINDS[kind] = type(name, (AssertionError,), {"__module__": __name__})
    return _KINDS[kind]


def fail(group: str, kind: str, message: str, example: str, cause: str | None = None) -> None:
    """Record a problem; raise it (one kind, one exception type), unless collecting."""
    RECORD.problem(group, kind, message, example, cause)
    if not COLLECT:
        raise failure(kind)(f"{kind}: {message}\n    case: {example}")


def raise_collected(group: str) -> None:
    """When collecting: fail now if ``group`` met any problem, listing each distinct one."""
    found = RECORD.problems_of(group)
    if COLLECT and found:
        lines = [f"{len(found)} distinct problem(s) in {group}:"]
        lines += [
            f"  [{p['kind']}] x{p['count']} {p['message'][:300]}\n      case: {p['example'][:300]}"
            for p in found
        ]
        raise AssertionError("\n".join(lines))


def innermost_cause(exc: BaseException, root: str = "yumi_pin") -> str:
    """Where ``exc`` was raised: its type and the innermost frame in the package (file:line)."""
    tb, where = exc.__traceback__, None
    while tb is not None:
        name = tb.tb_frame.f_code.co_filename
        if f"{os.sep}{root}{os.sep}" in name:
            where = f"{name.split(os.sep + root + os.sep)[-1]}:{tb.tb_lineno}"
        tb = tb.tb_next
    return f"{type(exc).__name__} at {where or 'outside ' + root}"


@contextlib.contextmanager
def quiet_numpy():
    """numpy's floating-point warnings off, as the package sees them (they are not errors)."""
    with np.errstate(all="ignore"):
        yield


def rapid_texts() -> list[str]:
    """RAPID jointtargets and robtargets, good and broken, for the options and functions that take
    them (``--jointtarget``, ``--robtarget``, ``parse_jointtarget``, ``parse_robtarget``)."""
    import numpy as np

    import yumi_pin
    import yumi_pin.inverse.rapid

    q = np.radians([10, 20, 30, 40, 50, 60, 70])
    jt = yumi_pin.inverse.rapid.format_jointtarget(q)
    rt = yumi_pin.inverse.rapid.format_robtarget(yumi_pin.fk(q), 0.3, (0, 0, 0, 4))
    return [
        jt,
        rt,
        f"CONST jointtarget p := {jt};",
        jt.replace("10", "1e308"),
        jt.replace("10", "1e400"),
        jt.replace("9E+09", "nan"),
        jt.replace("20", "-0"),
        rt.replace("0.4481928327", "0"),
        rt.replace("0.4481928327", "nan"),
        rt.replace("[0,0,0,4]", "[0,0,0]"),
        rt.replace("[0,0,0,4]", "[0.5,0,0,4]"),
        rt.replace("200.7278043748", "1e308"),
        "[[0,0,0,0,0,0],[0,9E+09,9E+09,9E+09,9E+09,9E+09]]",
        "[[-0,-0,-0,-0,-0,-0],[-0,9E+09,9E+09,9E+09,9E+09,9E+09]]",
        "[]",
        "[[",
        "",
        " " * 10,
        "robtarget",
        "[" * 500 + "]" * 500,
        "1" * 5000,
        "\x00",
    ]
