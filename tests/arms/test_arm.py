"""Arms as values: building one from DH rows, what it holds, and the analysis of a variant."""

from __future__ import annotations

import dataclasses
import math
import pickle

import numpy as np
import pinocchio as pin
import pytest

import yumi_pin
import yumi_pin.arms
import yumi_pin.kinematics
import yumi_pin.redundancy
from yumi_pin import YUMI, Arm
from yumi_pin.arms import ArmAngleSpec, CoincidentAxes, DHRow, resolve
from yumi_pin.arms.yumi import DIMENSIONS, table1, variant


def independent_dh_product(rows, q) -> list[np.ndarray]:
    """F0..Fn by the seed's Eq. (1) written out as four elementary transforms (not yumi_pin's code)."""

    def tz(d):
        m = np.eye(4)
        m[2, 3] = d
        return m

    def tx(a):
        m = np.eye(4)
        m[0, 3] = a
        return m

    def rz(t):
        m = np.eye(4)
        m[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
        return m

    def rx(t):
        m = np.eye(4)
        m[1:3, 1:3] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
        return m

    out = [np.eye(4)]
    for (offset, d, a, alpha), qi in zip(rows, q, strict=True):
        out.append(out[-1] @ tz(d) @ rz(qi + offset) @ tx(a) @ rx(alpha))
    return out


def screw_jacobian(frames) -> np.ndarray:
    """[p x z; z] per joint from the DH frames (joint i turns about z of F(i-1) through its origin)."""
    cols = []
    for f in frames[:-1]:
        z, p = f[:3, 2], f[:3, 3]
        cols.append(np.concatenate([np.cross(p, z), z]))
    return np.array(cols).T


H = math.pi / 2
SRS_ROWS = [  # YuMi's Table 1 with a = b = c = 0: a spherical shoulder and wrist (SRS)
    (0.0, DIMENSIONS.d, 0.0, -H),
    (0.0, 0.0, 0.0, H),
    (0.0, DIMENSIONS.e, 0.0, -H),
    (-H, 0.0, 0.0, -H),
    (math.pi, DIMENSIONS.f, 0.0, -H),
    (0.0, 0.0, 0.0, H),
    (0.0, DIMENSIONS.g, 0.0, 0.0),
]


@pytest.fixture(scope="module")
def srs() -> Arm:
    return Arm.from_dh(
        "srs",
        SRS_ROWS,
        YUMI.lower,
        YUMI.upper,
        wcp=6,
        arm_angle=ArmAngleSpec(),
        shoulder=CoincidentAxes(2, (1, 3)),
        wrist=CoincidentAxes(6, (5, 7)),
        redundant_joint=3,
    )


def test_yumi_is_a_value():
    assert isinstance(YUMI, Arm) and YUMI.nq == 7 and YUMI.name == "yumi"
    assert hash(YUMI) == hash(dataclasses.replace(YUMI)) and YUMI == dataclasses.replace(YUMI)
    with pytest.raises(dataclasses.FrozenInstanceError):
        YUMI.length = 1.0  # type: ignore[misc]
    assert pickle.loads(pickle.dumps(YUMI)) == YUMI
    assert resolve(None) is YUMI and resolve("yumi") is YUMI
    with pytest.raises(ValueError, match="arm must be an Arm"):
        resolve("kuka")


def test_yumi_holds_its_choices_as_data():
    assert YUMI.length == DIMENSIONS.f
    assert (YUMI.shoulder.joint, YUMI.shoulder.axes, YUMI.wrist.joint, YUMI.wrist.axes) == (
        2,
        (1, 3),
        6,
        (5, 7),
    )
    assert YUMI.redundant_joint == 3 and YUMI.wcp == 6
    assert (YUMI.arm_angle.shoulder_joint, YUMI.arm_angle.elbow_axis) == (1, 4)
    assert YUMI.frame("seed_F4") == ("dh", 3) and YUMI.frame("link_2") == ("joint", 2)
    assert YUMI.cases.get("B1b").twin == "A1b" and len(YUMI.cases) == 22


def test_from_dh_matches_an_independent_dh_product(srs, rng):
    for q in rng.uniform(-math.pi, math.pi, size=(100, 7)):
        expected = independent_dh_product(SRS_ROWS, q)
        np.testing.assert_allclose(
            yumi_pin.kinematics.frames(q, arm=srs), np.array(expected), rtol=0, atol=1e-12
        )
        np.testing.assert_allclose(yumi_pin.fk(q, arm=srs), expected[-1], rtol=0, atol=1e-12)
        np.testing.assert_allclose(
            yumi_pin.jacobian(q, arm=srs), screw_jacobian(expected), rtol=0, atol=1e-12
        )
        # and the same arm made by yumi_pin.arms.yumi.variant
        np.testing.assert_allclose(yumi_pin.fk(q, arm=variant(a=0, b=0, c=0)), expected[-1], atol=1e-12)


def test_from_dh_jacobian_columns_are_screw_motions(srs, rng):
    q = rng.uniform(-math.pi, math.pi, size=7)
    j = yumi_pin.jacobian(q, arm=srs)
    for i in range(7):
        dq = np.zeros(7)
        dq[i] = 0.3
        twist = pin.log6(pin.SE3(yumi_pin.fk(q + dq, arm=srs)) * pin.SE3(yumi_pin.fk(q, arm=srs)).inverse())
        np.testing.assert_allclose(j[:, i], twist.vector / 0.3, atol=1e-12)


def test_the_variant_is_not_yumi(srs):
    q = np.radians([10.0, 20, 30, 40, 50, 60, 70])
    assert np.linalg.norm(yumi_pin.fk(q, arm=srs)[:3, 3] - yumi_pin.fk(q)[:3, 3]) > 0.01
    assert srs.cases is None and srs != YUMI


def test_classification_of_the_variant_finds_the_rank_drop(srs, rng):
    for _ in range(5):
        q = rng.uniform(srs.lower, srs.upper)
        q[1] = q[5] = 0.0  # axes 1 and 3 coincide, and axes 5 and 7
        c = yumi_pin.classify(q, arm=srs)
        assert c.singular and c.rank <= 5 and c.arm is srs
        assert (1, 3) in c.circuits and (5, 7) in c.circuits
        assert c.cases == () and c.listed is None  # no catalogue: no labels, and no claim about them
        assert c.distance == pytest.approx(0.0, abs=1e-9)
        near = q + np.radians(0.1) * np.array([0, 1, 0, 0, 0, -1, 0]) / math.sqrt(2)
        assert yumi_pin.classify(near, arm=srs).singular  # 0.1 deg away, within 0.3 deg
    regular = np.radians([10.0, -40, 30, -60, 50, 60, 70])
    c = yumi_pin.classify(regular, arm=srs)
    assert not c.singular and c.rank == 6 and c.listed is None


def test_the_variant_has_its_own_arm_angle_and_labels(srs):
    q = np.radians([10.0, -40, 30, -60, 50, 60, 70])
    assert yumi_pin.arm_angle(q, arm=srs) != pytest.approx(yumi_pin.arm_angle(q))
    g = yumi_pin.redundancy.arm_angle_geometry(q, arm=srs)
    np.testing.assert_allclose(g.shoulder, [0, 0, DIMENSIONS.d], atol=1e-15)
    assert yumi_pin.config_label(q, arm=srs).q2 == -1
    assert list(yumi_pin.algorithmic_singularities(np.zeros(7), arm=srs)) == ["shoulder", "wrist"]


def test_an_arm_without_choices_says_so():
    bare = Arm.from_dh("bare", SRS_ROWS, -np.pi, np.pi)
    q = np.radians([10.0, -40, 30, -60, 50, 60, 70])
    assert bare.wcp is None and "wcp" not in bare.frame_names
    with pytest.raises(ValueError, match="has no arm angle"):
        yumi_pin.arm_angle(q, arm=bare)
    with pytest.raises(ValueError, match="has no configuration labels"):
        yumi_pin.config_label(q, arm=bare)
    found = yumi_pin.classify(np.zeros(7), arm=bare)
    assert found.singular and found.listed is None
    assert '<link name="wcp"' not in yumi_pin.arms.urdf_string(bare)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"rows": SRS_ROWS[:6]}, "expected 6 finite values"),
        ({"rows": [(0.0, 1.0, 2.0), *SRS_ROWS[1:]]}, "expected \\(theta_offset, d, a, alpha\\)"),
        ({"upper": np.full(7, -4.0)}, "limits must be lower <= upper"),
        ({"wcp": 9}, "wcp must be a DH frame"),
        ({"rows": [(0.0, math.nan, 0.0, 0.0), *SRS_ROWS[1:]]}, "finite"),
        ({"joint_names": ["a"]}, "one joint name"),
    ],
)
def test_from_dh_rejects_what_does_not_make_an_arm(kwargs, message):
    args = {"rows": SRS_ROWS, "lower": np.full(7, -3.0), "upper": np.full(7, 3.0), **kwargs}
    with pytest.raises(ValueError, match=message):
        Arm.from_dh("bad", args.pop("rows"), args.pop("lower"), args.pop("upper"), **args)


def test_variant_needs_table_1_symbols():
    with pytest.raises(ValueError, match="unknown dimension"):
        variant(h=0.1)
    assert variant(a=0).dh[0].a == 0.0 and variant(a=0).dh[2].a == DIMENSIONS.b
    assert table1(DIMENSIONS) == YUMI.dh
    assert all(isinstance(r, DHRow) for r in YUMI.dh)


def test_frame_aliases_cannot_shadow_a_frame():
    with pytest.raises(ValueError, match=r"frame alias 'tool0': a new name for a DH frame 0\.\.7"):
        dataclasses.replace(YUMI, frame_aliases=(("tool0", 3),))
    with pytest.raises(ValueError, match="frame alias 'elbow'"):
        dataclasses.replace(YUMI, frame_aliases=(("elbow", 99),))
    arm = dataclasses.replace(YUMI, name="aliased", frame_aliases=(("elbow", 4), ("seed_F4", 3)))
    np.testing.assert_array_equal(
        yumi_pin.kinematics.frame_placement(np.zeros(7), "elbow", arm=arm),
        yumi_pin.kinematics.frame_placement(np.zeros(7), "F4"),
    )


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"name": ""}, "non-empty string"),
        ({"wcp": True}, "wcp must be a DH frame"),
        ({"shoulder": (2, (1, 3))}, "shoulder must be CoincidentAxes"),
        ({"cases": {"A1a": ((1, 3), (3, 5))}}, "cases must be a CaseCatalogue"),
        ({"redundant_joint": 0}, "redundant_joint must be 1..7"),
    ],
)
def test_an_arm_is_checked_as_it_is_made(kwargs, message):
    with pytest.raises(ValueError, match=message):
        dataclasses.replace(YUMI, **kwargs)


def test_from_dh_refuses_what_urdf_cannot_hold():
    rows = SRS_ROWS
    with pytest.raises(ValueError, match="joint names and vendor axes must be unique"):
        Arm.from_dh("x", rows, -1, 1, joint_names=["a"] * 7)
    with pytest.raises(ValueError, match="joint names and vendor axes must be unique"):
        Arm.from_dh("x", rows, -1, 1, vendor_axes=[1] * 7)
    with pytest.raises(ValueError, match="the speed positive"):
        Arm.from_dh("x", rows, -1, 1, velocity=0.0)
    with pytest.raises(ValueError, match="DH row 1: expected four numbers"):
        Arm.from_dh("x", ["1234", *rows[1:]], -1, 1)
    with pytest.raises(ValueError, match="at least one DH row"):
        Arm.from_dh("x", [], -1, 1)


def test_vendor_order_is_the_permutation_of_the_vendor_axis_numbers():
    # YuMi: ABB axes 1..7 are seed joints 1, 2, 4, 5, 6, 7, 3
    assert YUMI.vendor_order == (0, 1, 3, 4, 5, 6, 2)
    assert [YUMI.joints[i].vendor_axis for i in YUMI.vendor_order] == list(range(1, 8))
    assert {YUMI.joints[i].number: k for k, i in enumerate(YUMI.vendor_order, start=1)} == YUMI.to_vendor_axis
    assert yumi_pin.IIWA.vendor_order == tuple(range(7))  # numbered like its vendor: the identity
    shuffled = Arm.from_dh("x", SRS_ROWS, -1, 1, vendor_axes=[7, 6, 5, 4, 3, 2, 1])
    assert shuffled.vendor_order == (6, 5, 4, 3, 2, 1, 0)
    q = np.arange(7.0)
    assert q[list(shuffled.vendor_order)].tolist() == [6, 5, 4, 3, 2, 1, 0]
    gap = Arm.from_dh("x", SRS_ROWS, -1, 1, vendor_axes=[1, 2, 3, 4, 5, 6, 9])  # unique, not 1..7
    with pytest.raises(ValueError, match=r"'x' has no vendor axis order: .*6, 9\], not 1\.\.7"):
        gap.vendor_order  # noqa: B018
    first = dataclasses.replace(YUMI.joints[0], vendor_axis=None)  # a joint the vendor does not number
    unnumbered = dataclasses.replace(YUMI, joints=(first, *YUMI.joints[1:]))
    with pytest.raises(ValueError, match="no vendor axis order"):
        unnumbered.vendor_order  # noqa: B018
