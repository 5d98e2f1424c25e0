"""RAPID robtarget and jointtarget literals: round trips, the forms users paste, the configuration
digits, and a clear one-line RapidError for every malformed text (fuzzed)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import yumi_pin
import yumi_pin.singularities
from yumi_pin.errors import YumiPinError
from yumi_pin.geometry import matrix_to_quaternion
from yumi_pin.inverse.rapid import (
    DIGITS,
    JointTarget,
    RapidError,
    RobTarget,
    cfx_label,
    format_jointtarget,
    format_robtarget,
    parse_jointtarget,
    parse_robtarget,
    quadrant_matches,
    robtarget_conf,
)

FUZZ = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])

UNUSED5 = "9E+09,9E+09,9E+09,9E+09,9E+09"
#: A robtarget as RobotStudio prints it (YuMi, arm angle 101.96 deg in eax_a).
RS_TEXT = f"[[302.00,0.00,558.50],[0.5,0.5,0.5,0.5],[0,0,0,4],[101.96,{UNUSED5}]]"
#: A jointtarget in ABB axis order (1..6), axis 7 in eax_a.
JT_TEXT = f"[[10,20,40,50,60,70],[30,{UNUSED5}]]"
JT_Q_DEG = [10, 20, 30, 40, 50, 60, 70]  # seed order q1..q7 = ABB axes 1, 2, 7, 3, 4, 5, 6


def rotation_error(a: np.ndarray, b: np.ndarray) -> float:
    """Angle (rad) of the rotation taking a's orientation to b's."""
    return float(np.linalg.norm(pin.log3(a[:3, :3].T @ b[:3, :3])))


def some_pose() -> np.ndarray:
    return np.radians([104.0, -31.0, 1.0, -18.0, -55.0, 117.0, 69.0])


# ---- round trips -------------------------------------------------------------------------------


def test_robtarget_round_trip_within_1e_9(random_poses):
    for q in random_poses(300):
        pose, psi = yumi_pin.fk(q), yumi_pin.arm_angle(q)
        conf = robtarget_conf(q, yumi_pin.config_label(q))
        text = format_robtarget(pose, psi, conf)
        target = parse_robtarget(text)
        assert np.abs(target.pose[:3, 3] - pose[:3, 3]).max() <= 1e-9
        assert rotation_error(target.pose, pose) <= 1e-9
        assert abs(target.arm_angle - psi) <= 1e-9
        assert target.conf == conf
        again = parse_robtarget(format_robtarget(target.pose, target.arm_angle, target.conf))
        assert rotation_error(again.pose, pose) <= 1e-9 and again.conf == conf  # no drift


def test_fewer_digits_lose_the_pose(random_poses):
    # the round-trip test above can fail: six decimals (RobotStudio's) miss 1e-9 rad
    errors = []
    for q in random_poses(50):
        pose = yumi_pin.fk(q)
        target = parse_robtarget(format_robtarget(pose, 0.0, (0, 0, 0, 0), digits=6))
        errors.append(rotation_error(target.pose, pose))
    assert max(errors) > 1e-9 and DIGITS > 6


def test_jointtarget_round_trip_within_1e_9(random_poses):
    for q in random_poses(300, full_circle=True):
        back = parse_jointtarget(format_jointtarget(q))
        assert np.abs(back.q - q).max() <= 1e-9
        assert back.external[1:] == (9e9,) * 5


def test_jointtarget_axis_order():
    q = np.radians(JT_Q_DEG)
    assert format_jointtarget(q) == JT_TEXT
    assert format_jointtarget(q, name="j1") == f"CONST jointtarget j1:={JT_TEXT};"
    target = parse_jointtarget(JT_TEXT)
    np.testing.assert_allclose(np.degrees(target.q), JT_Q_DEG, atol=1e-12)
    assert target.external == (30.0, 9e9, 9e9, 9e9, 9e9, 9e9)


def test_robtarget_as_robotstudio_prints_it():
    target = parse_robtarget(RS_TEXT)
    np.testing.assert_allclose(target.position, [0.302, 0.0, 0.5585], atol=1e-15)
    np.testing.assert_allclose(target.quaternion, [0.5, 0.5, 0.5, 0.5])
    assert target.conf == (0, 0, 0, 4) and all(isinstance(c, int) for c in target.conf)
    assert target.arm_angle == pytest.approx(math.radians(101.96), abs=1e-15)
    # w = x = y = z = 1/2: 120 deg about (1, 1, 1), x -> y -> z -> x
    np.testing.assert_allclose(target.pose[:3, :3], [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=1e-15)
    np.testing.assert_allclose(target.pose[3], [0, 0, 0, 1])
    assert format_robtarget(target.pose, target.arm_angle, target.conf) == (
        f"[[302,0,558.5],[0.5,0.5,0.5,0.5],[0,0,0,4],[101.96,{UNUSED5}]]"
    )


def test_format_robtarget_writes_a_declaration_and_w_first():
    pose = np.eye(4)
    pose[:3, :3] = pin.utils.rotate("z", math.radians(90))
    text = format_robtarget(pose, math.radians(-45), (0, -1, 2, 7), name="Target_10")
    w = math.sqrt(0.5)
    assert text == f"CONST robtarget Target_10:=[[0,0,0],[{w:.10f},0,0,{w:.10f}],[0,-1,2,7],[-45,{UNUSED5}]];"
    np.testing.assert_allclose(parse_robtarget(text).pose, pose, atol=1e-12)
    x_first = parse_robtarget(f"[[0,0,0],[0,0,{w},{w}],[0,0,0,0],[0,{UNUSED5}]]")  # not the same rotation
    assert rotation_error(x_first.pose, pose) > 1.0


def test_quaternion_to_matrix_matches_pinocchio(rng):
    for _ in range(100):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        literal = f"[[0,0,0],[{','.join(repr(float(v)) for v in quat)}],[0,0,0,0],[0,{UNUSED5}]]"
        target = parse_robtarget(literal)
        w, v = quat[0], quat[1:]  # the rotation by 2 atan2(|v|, w) about v, independently of the module
        expected = pin.exp3(2 * math.atan2(np.linalg.norm(v), w) * v / np.linalg.norm(v))
        np.testing.assert_allclose(target.pose[:3, :3], expected, atol=1e-14)
        assert np.allclose(matrix_to_quaternion(expected), quat) or np.allclose(
            matrix_to_quaternion(expected), -quat
        )


def test_quaternion_is_normalised_within_1e_3():
    target = parse_robtarget(f"[[0,0,0],[1.0009,0,0,0],[0,0,0,0],[0,{UNUSED5}]]")
    np.testing.assert_allclose(target.quaternion, [1, 0, 0, 0], atol=1e-15)
    target = parse_robtarget(f"[[0,0,0],[0.70711,0,0.70711,0],[0,0,0,0],[0,{UNUSED5}]]")
    assert np.linalg.norm(target.quaternion) == pytest.approx(1.0, abs=1e-15)
    with pytest.raises(RapidError, match=r"quaternion norm 1\.0011 is not 1"):
        parse_robtarget(f"[[0,0,0],[1.0011,0,0,0],[0,0,0,0],[0,{UNUSED5}]]")


def test_values_are_read_only():
    target = parse_robtarget(RS_TEXT)
    with pytest.raises(ValueError, match="read-only"):
        target.position[0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        parse_jointtarget(JT_TEXT).q[0] = 1.0
    with pytest.raises(AttributeError):
        target.conf = (1, 1, 1, 1)
    target.pose[0, 0] = 5.0  # a new array each time
    assert target.pose[0, 0] == 0.0


# ---- what users paste --------------------------------------------------------------------------

BODY = "[[302.00,0.00,558.50],[0.5,0.5,0.5,0.5],[0,0,0,4],[101.96,9E+09,9E+09,9E+09,9E+09,9E+09]]"


@pytest.mark.parametrize(
    "text",
    [
        BODY,
        BODY + ";",
        f"CONST robtarget p10:={BODY};",
        f"PERS robtarget Target_10 := {BODY} ;",
        f"VAR robtarget p1:={BODY};",
        f"LOCAL CONST robtarget p10:={BODY};",
        f"TASK PERS robtarget p10:={BODY};",
        f"const RobTarget p10 := {BODY}",
        "  CONST robtarget p10:=[[302.00,0.00,558.50],\n\t[0.5,0.5,0.5,0.5],\r\n  [0,0,0,4],\n"
        "  [101.96,9E+09,9E+09,9E+09,9E+09,9E+09]];\n",
        f"! from RobotStudio\nCONST robtarget p10:={BODY}; ! the home target",
        "[ [ +302.00 , 0 , 5.585E2 ] , [ 0.5 , .5 , 5e-1 , +0.5 ] , [ 0 , -0 , +0 , 4 ] ,"
        " [ 1.0196E+02 , 9E9 , 9e+09 , 9E+9 , 9000000000 , 9.0E09 ] ]",
    ],
    ids=lambda t: t[:30],
)
def test_every_pasted_form_reads_the_same(text):
    target = parse_robtarget(text)
    np.testing.assert_allclose(target.position, [0.302, 0.0, 0.5585], atol=1e-15)
    np.testing.assert_allclose(target.quaternion, [0.5, 0.5, 0.5, 0.5])
    assert target.conf == (0, 0, 0, 4)
    assert target.arm_angle == pytest.approx(math.radians(101.96), abs=1e-14)
    assert target.external[1:] == (9e9,) * 5


@pytest.mark.parametrize(
    "text",
    [
        JT_TEXT,
        f"CONST jointtarget j1:={JT_TEXT};",
        f"VAR jointtarget j1 :=\n{JT_TEXT}\n;",
        f"PERS jointtarget jpos10:={JT_TEXT}",
    ],
)
def test_jointtarget_declarations(text):
    np.testing.assert_allclose(np.degrees(parse_jointtarget(text).q), JT_Q_DEG, atol=1e-12)


@pytest.mark.parametrize(
    ("eax_a", "angle"),
    [
        ("9E9", None),
        ("9E+09", None),
        ("9e+9", None),
        ("9000000000", None),
        ("8.999999E+09", None),
        ("0", 0.0),
        ("-179.5", math.radians(-179.5)),
        ("9E8", math.radians(9e8)),
    ],
)
def test_unused_eax_a_means_no_arm_angle(eax_a, angle):
    target = parse_robtarget(f"[[0,0,0],[1,0,0,0],[0,0,0,0],[{eax_a},{UNUSED5}]]")
    assert target.arm_angle == angle


# ---- configuration digits ----------------------------------------------------------------------

QUADRANTS = [
    (0, 0),
    (45, 0),
    (89.999, 0),
    (90, 1),
    (179.9, 1),
    (180, 2),
    (200, 2),
    (269.9, 2),
    (270, 3),
    (-0.001, -1),
    (-90, -1),
    (-90.001, -2),
    (-180, -2),
    (-180.001, -3),
    (-200, -3),
    (-270, -3),
    (-271, -4),
]


@pytest.mark.parametrize(("deg", "quadrant"), QUADRANTS)
@pytest.mark.parametrize(("joint", "slot"), [(1, 0), (5, 1), (7, 2)], ids=["cf1=q1", "cf4=q5", "cf6=q7"])
def test_quadrants_of_abb_axes_1_4_6(deg, quadrant, joint, slot):
    q = np.radians([10.0, -20.0, 30.0, -40.0, 50.0, -60.0, 70.0])  # quadrants 0, 0, 0 for q1, q5, q7
    q[joint - 1] = math.radians(deg)
    conf = robtarget_conf(q, (1, 1, 1))
    assert conf[slot] == quadrant
    assert [c for i, c in enumerate(conf[:3]) if i != slot] == [0, 0]
    assert quadrant_matches(q, conf) and quadrant_matches(q, conf[:3])


def test_other_joints_do_not_move_the_quadrants():
    q = np.radians([10.0, -20.0, 30.0, -40.0, 50.0, -60.0, 70.0])
    for joint in (2, 3, 4, 6):  # ABB axes 2, 7, 3, 5
        moved = q.copy()
        moved[joint - 1] = math.radians(-250)
        assert robtarget_conf(moved, (1, 1, 1))[:3] == (0, 0, 0)


LABELS = {(1, 1, 1): 0, (1, 1, -1): 1, (1, -1, 1): 2, (1, -1, -1): 3,
          (-1, 1, 1): 4, (-1, 1, -1): 5, (-1, -1, 1): 6, (-1, -1, -1): 7}  # fmt: skip


@pytest.mark.parametrize(("label", "cfx"), LABELS.items())
def test_cfx_encodes_the_label(label, cfx):
    assert robtarget_conf(some_pose(), label)[3] == cfx
    assert cfx_label(cfx) == label
    assert cfx_label(np.int64(cfx)) == label


def test_cfx_covers_all_eight_labels_once():
    got = [robtarget_conf(some_pose(), lab)[3] for lab in itertools.product((1, -1), repeat=3)]
    assert sorted(got) == list(range(8))


def test_cfx_boundary_counts_as_plus():
    assert robtarget_conf(some_pose(), (0, 0, 0))[3] == 0
    assert robtarget_conf(some_pose(), (0, -1, 0))[3] == 2
    assert robtarget_conf(some_pose(), yumi_pin.singularities.ConfigLabel(-1, 0, -1))[3] == 5


def test_conf_of_a_real_solution():
    q = some_pose()  # q1 104, q5 -55, q7 69 deg; q2 < 0
    label = yumi_pin.config_label(q)
    conf = robtarget_conf(q, label)
    assert conf[:3] == (1, -1, 0)
    assert cfx_label(conf[3]) == tuple(1 if s >= 0 else -1 for s in label)


@pytest.mark.parametrize("bad", [-1, 8, 100, 1.5, 3.0, True, "3", None])
def test_cfx_label_rejects(bad):
    with pytest.raises(RapidError, match=r"cfx must be an integer 0\.\.7"):
        cfx_label(bad)


def test_quadrant_matches_checks_only_the_three_quadrants():
    q = some_pose()
    conf = robtarget_conf(q, (1, 1, 1))
    assert quadrant_matches(q, conf)
    assert quadrant_matches(q, (*conf[:3], 6))  # cfx is not looked at
    for slot in range(3):
        wrong = list(conf)
        wrong[slot] += 1
        assert not quadrant_matches(q, wrong)
    flipped = q.copy()
    flipped[0] = -flipped[0]  # q1 104 -> -104 deg: quadrant 1 -> -2
    assert not quadrant_matches(flipped, conf)
    with pytest.raises(RapidError, match="conf must be"):
        quadrant_matches(q, (1, 2))
    with pytest.raises(RapidError, match="7 joint values"):
        quadrant_matches(q[:6], conf)


# ---- malformed texts ---------------------------------------------------------------------------

Q, CF, EX = "[1,0,0,0]", "[0,0,0,0]", f"[0,{UNUSED5}]"
ROB_BAD = [
    ("", "the text is empty"),
    ("  \n\t ", "the text is empty"),
    ("! only a comment", "the text is empty"),
    (
        "[[1,2,3],[1,0,0,0],[0,0,0,0]]",
        "expected 4 groups [[x,y,z],[q1..q4],[cf1,cf4,cf6,cfx],[eax_a..eax_f]], got 3",
    ),
    (f"[[1,2,3],{Q},{CF},{EX},[1]]", "expected 4 groups"),
    (f"[[1,2,3],[0.5,0,0,0],{CF},{EX}]", "quaternion norm 0.5 is not 1"),
    (f"[[1,2,3],[0,0,0,0],{CF},{EX}]", "quaternion norm 0 is not 1"),
    (f"[[abc,2,3],{Q},{CF},{EX}]", "'abc' in the position (value 1) is not a number"),
    (f"[[1,2,3],[1,0,x,0],{CF},{EX}]", "'x' in the orientation (value 3) is not a number"),
    (f"[[1,2,3],{Q},[0,1.5,0,0],{EX}]", "cf4 must be an integer (within 2**31), got 1.5"),
    (f"[[1,2,3],{Q},[0,0,0,1E300],{EX}]", "cfx must be an integer (within 2**31), got 1e+300"),
    (f"[[NaN,2,3],{Q},{CF},{EX}]", "non-finite value 'NaN' in the position"),
    (f"[[1,2,3],{Q},{CF},[inf,{UNUSED5}]]", "non-finite value 'inf' in the external axes"),
    (f"[[1,-Infinity,3],{Q},{CF},{EX}]", "non-finite value"),
    (f"[[1,2,1e999],{Q},{CF},{EX}]", "non-finite value '1e999'"),
    (f"[[1,2,3],{Q},{CF},{EX}", "unbalanced brackets (1 '[' left open)"),
    (f"[[1,2,3],{Q},{CF},{EX}]]", "unbalanced brackets (']' at character"),
    (f"[[1,2],{Q},{CF},{EX}]", "expected 3 values in the position, got 2 [x,y,z]"),
    (f"[[1,2,3],{Q},{CF},[0,0]]", "expected 6 values in the external axes, got 2"),
    (f"[[1,2,3],[1,0,0],{CF},{EX}]", "expected 4 values in the orientation, got 3"),
    (f"[[1,,3],{Q},{CF},{EX}]", "a value is missing before ','"),
    (f"[[1,2,3,],{Q},{CF},{EX}]", "a value is missing before ']'"),
    (f"[[1 2,3],{Q},{CF},{EX}]", "'1 2' in the position (value 1) is not a number (a ',' missing?)"),
    (f"[[[1],2,3],{Q},{CF},{EX}]", "nested too deep"),
    (f"[[1,2,3]\n{Q},{CF},{EX}]", "a ',' is missing before '[' at character"),
    (
        f"[[1,2,3],{Q},{CF},[0 9E9,9E9,9E9,9E9,9E9,9E9]]",
        "'0 9E9' in the external axes (value 1) is not a number (a",
    ),
    (f"[[1,2,3],{Q},{CF},{EX}3]", "a ',' is missing before '3'"),
    (f"[1,{Q},{CF},{EX}]", "group 1 must be a bracketed list, got '1'"),
    (f"[[1,2,3],{Q},{CF},{EX}] junk", "text after the literal: 'junk'"),
    (f"[[1,2,3],{Q},{CF},{EX}][1]", "text after the literal"),
    (f"[[1,2,3],{Q},{CF},{EX}],[1]", "',' outside the brackets"),
    (f"junk [[1,2,3],{Q},{CF},{EX}]", "expected a bracketed literal [...] or a declaration"),
    (f"[[1,2,3];{Q},{CF},{EX}]", "';' inside the literal"),
    (
        f"CONST jointtarget j1:=[[1,2,3],{Q},{CF},{EX}];",
        "the declaration of j1 is a jointtarget, not a robtarget",
    ),
    ("VAR robtarget p10;", "the declaration of p10 has no ':=' and value"),
    (f"[[\uff11,2,3],{Q},{CF},{EX}]", "'\\uff11' in the position (value 1) is not a number"),
    (f"[[\u0663,2,3],{Q},{CF},{EX}]", "is not a number"),
    (f"[[1\u20282,2,3],{Q},{CF},{EX}]", "'1\\u20282' in the position"),
    (f"[[1_000,2,3],{Q},{CF},{EX}]", "'1_000' in the position (value 1) is not a number"),
    (f"[[0x10,2,3],{Q},{CF},{EX}]", "'0x10' in the position"),
    (f"[[p10.trans,2,3],{Q},{CF},{EX}]", "'p10.trans' in the position"),
    (f"[[{'a' * 100},2,3],{Q},{CF},{EX}]", "'" + "a" * 37 + "...' in the position"),
    ("[" * 5000, "nested too deep"),
    ("[" * 30000, "the text is 30000 characters long, more than 20000"),
    ("\x00\x01\x02", "expected a bracketed literal"),
    (123, "expected the text of a literal (a str), got int"),
    (b"[[1,2,3]]", "got bytes"),
    (None, "got NoneType"),
]


@pytest.mark.parametrize(("text", "fragment"), ROB_BAD, ids=lambda v: ascii(v)[:40])
def test_malformed_robtargets(text, fragment):
    with pytest.raises(RapidError) as info:
        parse_robtarget(text)
    message = str(info.value)
    assert fragment in message, message
    assert message.startswith("robtarget: ") and "\n" not in message and message.isascii()
    assert isinstance(info.value, YumiPinError) and isinstance(info.value, ValueError)


JT_BAD = [
    ("[[1,2,3,4,5],[30,9E9,9E9,9E9,9E9,9E9]]", "jointtarget: expected 6 robot axes, got 5"),
    ("[[1,2,3,4,5,6],[30,9E9,9E9]]", "jointtarget: expected 6 external axes, got 3"),
    (f"[[1,2,3,4,5,6],[9E9,{UNUSED5}]]", "jointtarget: axis 7 (eax_a) is 9E9 (unused) but"),
    (f"[[1,2,9E+09,4,5,6],[0,{UNUSED5}]]", "jointtarget: axis 3 is 9E9 (unused)"),
    ("[[1,2,3,4,5,6]]", "jointtarget: expected 2 groups [[a1..a6],[eax_a..eax_f]], got 1"),
    (f"[[1,2,3,4,5,six],[0,{UNUSED5}]]", "'six' in the robot axes (value 6) is not a number"),
    (f"[[1,2,3,4,5,6],[nan,{UNUSED5}]]", "non-finite value 'nan' in the external axes"),
    (f"CONST robtarget p:=[[1,2,3,4,5,6],[0,{UNUSED5}]];", "is a robtarget, not a jointtarget"),
    (f"[[1,2,3,4,5,6],[0,{UNUSED5}]", "unbalanced brackets"),
    ("", "jointtarget: the text is empty"),
]


@pytest.mark.parametrize(("text", "fragment"), JT_BAD, ids=lambda v: ascii(v)[:40])
def test_malformed_jointtargets(text, fragment):
    with pytest.raises(RapidError) as info:
        parse_jointtarget(text)
    assert fragment in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda: format_robtarget(np.eye(3), 0.0, (0, 0, 0, 0)), "finite 4x4 matrix"),
        (lambda: format_robtarget(np.full((4, 4), np.nan), 0.0, (0, 0, 0, 0)), "finite 4x4 matrix"),
        (lambda: format_robtarget("pose", 0.0, (0, 0, 0, 0)), "4x4 matrix of numbers"),
        (lambda: format_robtarget(np.diag([1, 1, -1, 1.0]), 0.0, (0, 0, 0, 0)), "not a rotation"),
        (lambda: format_robtarget(2 * np.eye(4), 0.0, (0, 0, 0, 0)), "not a rotation"),
        (lambda: format_robtarget(np.eye(4), math.nan, (0, 0, 0, 0)), "arm angle must be a finite number"),
        (lambda: format_robtarget(np.eye(4), None, (0, 0, 0, 0)), "arm angle must be a finite number"),
        (lambda: format_robtarget(np.eye(4), 0.0, (0, 0, 0)), "conf must be 4 integers"),
        (lambda: format_robtarget(np.eye(4), 0.0, (0, 0.5, 0, 0)), "conf must be 4 integers"),
        (lambda: format_robtarget(np.eye(4), 0.0, (0, 0, 0, 0), name="10p"), "RAPID identifier"),
        (lambda: format_robtarget(np.eye(4), 0.0, (0, 0, 0, 0), name="p" * 33), "RAPID identifier"),
        (lambda: format_robtarget(np.eye(4), 0.0, (0, 0, 0, 0), name="p 1"), "RAPID identifier"),
        (lambda: format_robtarget(np.eye(4), 0.0, (0, 0, 0, 0), digits=0), "digits must be an integer 1..15"),
        (lambda: format_jointtarget(np.zeros(6)), "7 joint values"),
        (lambda: format_jointtarget([0, 0, 0, 0, 0, 0, math.inf]), "finite"),
        (lambda: robtarget_conf(some_pose(), (1, 1)), "three finite signs"),
        (lambda: robtarget_conf(some_pose(), "abc"), "three signs"),
        (lambda: robtarget_conf(some_pose(), (1, math.nan, 1)), "three finite signs"),
    ],
)
def test_writing_rejects_bad_values(call, fragment):
    with pytest.raises(RapidError) as info:
        call()
    assert fragment in str(info.value), str(info.value)


# ---- fuzz --------------------------------------------------------------------------------------

VALID = [RS_TEXT, f"CONST robtarget p10:={RS_TEXT};", JT_TEXT]
edits = st.lists(
    st.tuples(
        st.integers(0, 200),
        st.sampled_from(["insert", "delete", "replace"]),
        st.one_of(st.sampled_from(list("[],;.+-eE9 0!:=\n")), st.characters()),
    ),
    min_size=1,
    max_size=6,
)


def _check(parse, text):
    try:
        value = parse(text)
    except RapidError as exc:
        message = str(exc)
        assert message and "\n" not in message and message.isascii()
        return None
    assert isinstance(value, RobTarget | JointTarget)
    if isinstance(value, RobTarget):
        assert np.all(np.isfinite(value.pose)) and abs(np.linalg.norm(value.quaternion) - 1) < 1e-12
    else:
        assert value.q.shape == (7,) and np.all(np.isfinite(value.q))
    return value


@FUZZ
@given(text=st.one_of(st.text(max_size=200), st.text(alphabet="[],0123456789.eE+- 9;", max_size=200)))
def test_any_text_parses_or_says_why_not(text):
    _check(parse_robtarget, text)
    _check(parse_jointtarget, text)


@FUZZ
@given(base=st.sampled_from(VALID), changes=edits)
def test_edited_literals_parse_or_say_why_not(base, changes):
    text = base
    for at, how, char in changes:
        at %= len(text) + 1
        if how == "insert":
            text = text[:at] + char + text[at:]
        elif how == "delete":
            text = text[:at] + text[at + 1 :]
        else:
            text = text[:at] + char + text[at + 1 :]
    _check(parse_robtarget, text)
    _check(parse_jointtarget, text)


finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)


@FUZZ
@given(
    position=st.lists(finite, min_size=3, max_size=3),
    axis=st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 1e-3),
    angle=st.floats(-math.pi, math.pi),
    psi=st.floats(-math.pi, math.pi),
    conf=st.tuples(*[st.integers(-4, 3)] * 3, st.integers(0, 7)),
)
def test_any_pose_round_trips(position, axis, angle, psi, conf):
    pose = np.eye(4)
    pose[:3, :3] = pin.exp3(np.asarray(axis) / np.linalg.norm(axis) * angle)
    pose[:3, 3] = np.asarray(position) / 1000.0
    target = _check(parse_robtarget, format_robtarget(pose, psi, conf, name="p1"))
    assert np.abs(target.pose[:3, 3] - pose[:3, 3]).max() <= 1e-9
    assert rotation_error(target.pose, pose) <= 1e-9
    assert abs(target.arm_angle - psi) <= 1e-9 and target.conf == conf


@FUZZ
@given(q=st.lists(st.floats(-4 * math.pi, 4 * math.pi), min_size=7, max_size=7))
def test_any_joints_round_trip_and_keep_their_quadrants(q):
    q = np.array(q)
    target = _check(parse_jointtarget, format_jointtarget(q, name="j1"))
    assert np.abs(target.q - q).max() <= 1e-9
    conf = robtarget_conf(q, (1, -1, 1))
    assert conf[:3] == tuple(math.floor(math.degrees(q[j]) / 90) for j in (0, 4, 6))
    assert quadrant_matches(q, conf)
