"""The seed's closed-form joint screws, Eqs. (7)-(13), for any arm of the form of its Table 1."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import Arm, resolve
from yumi_pin.errors import InputError
from yumi_pin.kinematics.state import State, arm_and_q

__all__ = ["seed_screws", "table1_dimensions"]

# Table 1's pattern: (theta_offset, alpha) per row, and which of d, a are zero; a, b, c, d, e, f, g
# are read off the rows (a_1 = -a, a_2 = a, a_3 = a_4 = b, a_5 = c, a_6 = -c; d_1 = d, d_3 = e,
# d_5 = f, d_7 = g).
_H = math.pi / 2
_PATTERN = ((0.0, -_H), (0.0, _H), (0.0, -_H), (-_H, -_H), (math.pi, -_H), (0.0, _H), (0.0, 0.0))


def table1_dimensions(arm: Arm | None = None) -> dict[str, float]:
    """The seven symbols a..g of the seed's Table 1 (metres) read off ``arm``'s DH rows; ``ValueError``
    if the rows do not have Table 1's form (YuMi's offsets and twists, its zero entries)."""
    arm = resolve(arm)
    r = arm.dh
    ok = len(r) == 7 and all(
        math.isclose(row.theta_offset, off, abs_tol=1e-12) and math.isclose(row.alpha, al, abs_tol=1e-12)
        for row, (off, al) in zip(r, _PATTERN, strict=True)
    )
    ok = ok and r[1].d == r[3].d == r[5].d == r[6].a == 0.0
    ok = (
        ok
        and math.isclose(r[0].a, -r[1].a)
        and math.isclose(r[2].a, r[3].a)
        and math.isclose(r[4].a, -r[5].a)
    )
    if not ok:
        raise InputError(f"the arm {arm.name!r} does not have the form of the seed's Table 1")
    return {"a": r[1].a, "b": r[2].a, "c": r[4].a, "d": r[0].d, "e": r[2].d, "f": r[4].d, "g": r[6].d}


def seed_screws(q: ArrayLike | State, *, arm: Arm | None = None) -> np.ndarray:
    """The seed's closed-form joint screws, Eqs. (7)-(13): the 6x7 array ``4J`` of its Eq. (5).

    Rows are ``[angular; linear]`` (the seed's order). ``S_i``/``C_i`` are the sine and cosine
    of the joint values q_i (not of the DH angles with their offsets). Independent of Pinocchio.
    ``arm`` (default YuMi, or the state's) must have the form of Table 1 (:func:`table1_dimensions`).

    The seed says these screws are expressed in F4. They are expressed, with moments about its
    origin, in the frame whose z axis is joint axis 4 (Eq. 10 is ``[0, 0, 1, 0, 0, 0]``): with the
    DH indexing of the seed's own Table 1 that frame is F3, not F4. So this equals
    ``jacobian(q, "seed_F4", angular_first=True)`` (alias of ``"F3"``).
    """
    arm, q = arm_and_q(q, arm)
    k = table1_dimensions(arm)
    _, t2, t3, t4, t5, t6, _ = q
    a, b, c, e, f = k["a"], k["b"], k["c"], k["e"], k["f"]
    s2, c2, s3, c3 = np.sin(t2), np.cos(t2), np.sin(t3), np.cos(t3)
    s4, c4, s5, c5 = np.sin(t4), np.cos(t4), np.sin(t5), np.cos(t5)
    s6, c6 = np.sin(t6), np.cos(t6)
    h = a * c2 + e * s2 - a
    kk = -c * c6 + f * s6 + c
    columns = [
        [-s2 * c3, -c2, s2 * s3, h * s3, b * s2 * s3, h * c3 + b * c2],
        [s3, 0.0, c3, e * c3, b * c3 + a, -e * s3],
        [0.0, -1.0, 0.0, 0.0, 0.0, b],
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [c4, s4, 0.0, 0.0, 0.0, b],
        [
            s4 * s5,
            -c4 * s5,
            c5,
            (-b * c5 + c) * c4 + f * s4 * c5,
            (-b * c5 + c) * s4 - f * c4 * c5,
            -f * s5,
        ],
        [
            -s4 * c5 * s6 + c4 * c6,
            c4 * c5 * s6 + s4 * c6,
            s5 * s6,
            (kk * s4 - b * c4 * s6) * s5,
            -(kk * c4 + b * s4 * s6) * s5,
            kk * c5 + b * c6,
        ],
    ]
    return np.array(columns).T
