"""The compiled screening kernel: cached on disk across processes, and unharmed by an interrupted compile."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

pytest.importorskip("numba")

# screen 30,000 poses with the compiled kernel and check it against numpy; print what numba's cache did
_SCRIPT = textwrap.dedent(
    """
    import signal, sys
    import numpy as np
    import yumi_pin as yp
    from yumi_pin.batch import screen

    rng = np.random.default_rng(3)
    q = rng.uniform(yp.YUMI.lower, yp.YUMI.upper, (30_000, 7))
    interrupt = float(sys.argv[1])
    if interrupt:
        class Stop(Exception):
            pass

        def stop(*_):
            raise Stop

        signal.signal(signal.SIGALRM, stop)
        signal.setitimer(signal.ITIMER_REAL, interrupt)
        try:
            screen(q, engine="numba")
            print("not interrupted")
        except Stop:
            print("interrupted")
        signal.setitimer(signal.ITIMER_REAL, 0)
    same = np.array_equal(screen(q, engine="numba"), screen(q, engine="numpy"))
    print("same" if same else "DIFFERENT")
    """
)


def _run(cache, interrupt: float = 0.0) -> str:
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache), NUMBA_DEBUG_CACHE="1")
    done = subprocess.run(
        [sys.executable, "-c", _SCRIPT, str(interrupt)], env=env, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def test_a_second_process_loads_the_kernel_from_the_disk_cache(tmp_path):
    first = _run(tmp_path)
    assert "same" in first and "data saved" in first
    second = _run(tmp_path)
    assert "same" in second
    assert "data loaded" in second and "data saved" not in second  # no compile in the second process


@pytest.mark.parametrize("interrupt", [1.5, 4.5])
def test_an_interrupted_first_compile_leaves_the_kernel_usable(tmp_path, interrupt):
    # interrupted while numba compiles (early, or in the compile of a function the kernel calls: that
    # left a half-built dispatcher, "no compiled object yet" for every later call), the next call
    # compiles again and answers as numpy does
    out = _run(tmp_path, interrupt=interrupt)
    assert "same" in out and "DIFFERENT" not in out


@pytest.mark.parametrize("arm_name", ["yumi", "iiwa"])
def test_the_compiled_kernel_runs_the_one_dh_chain_to_the_last_bit(arm_name):
    """The compiled kernel's screws are the numpy kernel's, bit for bit: both run
    yumi_pin.arms.dh.frame_step (compiled, across a sub-block of poses; numpy, across the chunk),
    including the exact right angles of cos_sin (q2 = 0, q4 = -90 deg)."""
    import numpy as np

    from yumi_pin.arms import resolve
    from yumi_pin.singularities import compiled, kernels
    from yumi_pin.singularities.bounds import screen_bound

    arm = resolve(arm_name)
    b = screen_bound(arm)
    q = np.random.default_rng(2).uniform(arm.lower, arm.upper, (2 * compiled.SUB + 5, 7))
    q[::7, 3], q[::5, 1], q[::3, 5] = -np.pi / 2, 0.0, 0.0
    out = np.empty((len(q), 7, 6))
    compiled.screws(q, 0, len(q), b.dh, b.point, b.length, out)
    w, v = kernels._screws(q, b)
    assert np.array_equal(out, np.concatenate([w, v], axis=2))
