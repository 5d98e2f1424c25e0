"""The per-pose State: computed once, read-only, accepted by every analysis, owning nothing shared."""

from __future__ import annotations

import pickle

import numpy as np
import pinocchio as pin
import pytest

import yumi_pin
import yumi_pin.arms
import yumi_pin.kinematics
import yumi_pin.redundancy
import yumi_pin.singularities
from yumi_pin import YUMI, State
from yumi_pin.arms.yumi import variant
from yumi_pin.errors import ArmMismatchError
from yumi_pin.kinematics import arm_model, build_model


def test_state_holds_the_pose_read_only(random_poses):
    q = random_poses(1)[0]
    s = State(q)
    assert s.arm is YUMI and s.model is arm_model(YUMI) and not hasattr(s, "data")
    np.testing.assert_array_equal(s.q, q)
    q[0] += 1.0  # the caller's array is not the state's
    assert s.q[0] != q[0]
    for arr in (s.q, s.frames, s.placements, s.screws, s.screw_derivatives, s.fk, s.pose("wcp")):
        assert not arr.flags.writeable
    with pytest.raises(ValueError):
        s.q[0] = 0.0
    for name, value in (("q", np.zeros(7)), ("arm", None), ("frames", np.zeros((8, 4, 4))), ("extra", 1)):
        with pytest.raises(AttributeError, match="a State is read-only"):
            setattr(s, name, value)
    with pytest.raises(AttributeError):
        del s.q
    np.testing.assert_array_equal(s.fk, yumi_pin.fk(s.q))


def test_a_state_computes_what_it_is_asked_for_and_pickles(random_poses):
    q = random_poses(1)[0]
    lazy = State(q)
    assert "_world" not in lazy.__dict__  # nothing asked yet: no Jacobian computed
    np.testing.assert_allclose(lazy.fk, YUMI.dh_frames(q)[7], atol=1e-12)
    assert "_world" not in lazy.__dict__ and "frames" not in lazy.__dict__  # fk needs neither
    np.testing.assert_array_equal(lazy.jacobian(), State(q, data=pin.Data(arm_model())).jacobian())
    back = pickle.loads(pickle.dumps(lazy))
    assert back.arm == lazy.arm and np.array_equal(back.q, lazy.q) and np.array_equal(back.fk, lazy.fk)


def test_every_analysis_takes_a_state_and_gives_what_q_gives(random_poses):
    q = random_poses(1)[0]
    s = State(q)
    pairs = [
        (yumi_pin.fk, ()),
        (yumi_pin.kinematics.frames, ()),
        (yumi_pin.kinematics.joint_placements, ()),
        (yumi_pin.jacobian, ("tool0",)),
        (yumi_pin.kinematics.dimensionless_jacobian, ()),
        (yumi_pin.kinematics.singular_values, ()),
        (yumi_pin.kinematics.seed_screws, ()),
        (yumi_pin.kinematics.null_space, ()),
        (yumi_pin.arm_angle, ("seed", "y")),
        (yumi_pin.redundancy.arm_angle_jacobian, ()),
        (yumi_pin.redundancy.augmented_jacobian, ()),
        (yumi_pin.redundancy.representation_measure, ()),
        (yumi_pin.redundancy.arm_angle_rate, ()),
        (yumi_pin.self_motion, ()),
        (yumi_pin.singularities.jacobian_minor, (3,)),
    ]
    for fn, args in pairs:
        np.testing.assert_array_equal(fn(s, *args), fn(q, *args), err_msg=fn.__name__)
    assert yumi_pin.config_label(s) == yumi_pin.config_label(q)
    assert [ln.plucker.tolist() for ln in yumi_pin.joint_axes(s)] == [
        ln.plucker.tolist() for ln in yumi_pin.joint_axes(q)
    ]
    assert yumi_pin.algorithmic_singularities(s).to_dict() == yumi_pin.algorithmic_singularities(q).to_dict()
    assert yumi_pin.classify(s).to_dict() == yumi_pin.classify(q).to_dict()
    assert yumi_pin.kinematic_limitation(s).distance == yumi_pin.kinematic_limitation(q).distance
    assert yumi_pin.within_limits(s) == yumi_pin.within_limits(q)


def test_a_state_of_one_arm_refuses_another():
    srs = variant(a=0, b=0, c=0)
    s = State(np.zeros(7), srs)
    assert yumi_pin.fk(s)[0, 3] != pytest.approx(yumi_pin.fk(np.zeros(7))[0, 3])
    assert np.array_equal(yumi_pin.fk(s, arm=srs), yumi_pin.fk(np.zeros(7), arm=srs))
    with pytest.raises(ArmMismatchError, match="the state is of the arm 'yumi_variant', not 'yumi'"):
        yumi_pin.fk(s, arm=YUMI)


def test_the_caller_may_own_model_and_data(random_poses):
    model = build_model()
    data = model.createData()
    q1, q2 = random_poses(2)
    first = State(q1, model=model, data=data)
    second = State(q2, model=model, data=data)  # the same Data, used again
    np.testing.assert_allclose(first.fk, State(q1).fk, atol=1e-15)  # the first state kept its results
    np.testing.assert_allclose(second.fk, State(q2).fk, atol=1e-15)
    assert second.model is model and not hasattr(second, "data")  # the Data is the caller's again
    # the Data holds the last pose computed, as Pinocchio's algorithms leave it
    np.testing.assert_allclose(data.oMi[7].homogeneous, second.placements[6], atol=0)
    moved = first.at(q2, data)
    np.testing.assert_array_equal(moved.screws, second.screws)
    with pytest.raises(ValueError, match="the model has 7 joints, the arm 'x' 3"):
        State(np.zeros(3), yumi_pin.Arm.from_dh("x", [(0, 0.1, 0.1, 0)] * 3, -1, 1), model=model)
    with pytest.raises(ValueError, match="not where the DH table of the arm 'yumi' puts them"):
        State(q1, model=build_model(variant(a=0, b=0, c=0)))  # a model of another arm
    with pytest.raises(ValueError, match=r"model must be a pinocchio\.Model"):
        State(q1, model="yumi.urdf")
    with pytest.raises(ValueError, match=r"data must be a pinocchio\.Data of the model"):
        State(q1, model=model, data="data")


def test_frames_and_jacobians_of_the_state(random_poses):
    q = random_poses(1)[0]
    s = State(q)
    np.testing.assert_allclose(s.frames, YUMI.dh_frames(q), atol=1e-12)
    np.testing.assert_array_equal(s.pose("tool0"), s.frames[7])
    np.testing.assert_array_equal(s.pose("link_3"), s.placements[2])
    np.testing.assert_array_equal(s.jacobian("seed_F4"), s.jacobian("F3"))
    j = s.jacobian()
    j[:] = 0.0  # a new array each call
    assert np.any(s.jacobian() != 0)
    with pytest.raises(ValueError, match="unknown frame 'F9'"):
        s.pose("F9")


def test_a_state_with_another_arm_is_refused_everywhere():
    srs = variant(a=0, b=0, c=0)
    s = State(np.zeros(7), srs)
    for fn in (
        yumi_pin.within_limits,
        yumi_pin.kinematics.frames,
        yumi_pin.kinematics.as_joint_vector,
        yumi_pin.kinematics.seed_screws,
    ):
        with pytest.raises(ArmMismatchError):
            fn(s, arm=YUMI)
    np.testing.assert_allclose(yumi_pin.kinematics.frames(s), srs.dh_frames(np.zeros(7)), atol=1e-12)
    np.testing.assert_allclose(
        yumi_pin.kinematics.seed_screws(s), s.jacobian("seed_F4", angular_first=True), atol=1e-12
    )


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda: yumi_pin.kinematics.dimensionless_jacobian(np.zeros(7), 0.0),
            "length must be a positive number of metres",
        ),
        (lambda: yumi_pin.kinematics.singular_values(np.zeros(7), -1.0), "length must be a positive number"),
        (lambda: yumi_pin.within_limits(np.zeros(7), tol=float("nan")), "tol must be a non-negative number"),
        (lambda: yumi_pin.within_limits(np.zeros(7), tol="a"), "tol must be a non-negative number"),
        (
            lambda: yumi_pin.singularities.lost_motion(np.zeros(7), rank=-1),
            "rank must be a whole number 0..6",
        ),
        (lambda: yumi_pin.algorithmic_singularities(np.zeros(7), tol=True), "tol must be a non-negative"),
        (lambda: yumi_pin.singularities.jacobian_minor(np.zeros(7), 3.0), "joint must be 1..7"),
        (lambda: yumi_pin.kinematics.arm_model("kuka"), "arm must be an Arm or one of yumi"),
    ],
)
def test_arguments_are_checked(call, message):
    with pytest.raises(ValueError, match=message):
        call()
    assert yumi_pin.arms.urdf_string("yumi") == yumi_pin.arms.urdf_string()
