"""yumi-pin: kinematics and singularities of ABB's single-arm YuMi (IRB 14050), on Pinocchio.

Public functions take joint values in radians (for YuMi in the seed paper's joint order q1..q7,
ABB axes 1, 2, 7, 3, 4, 5, 6) or a :class:`State`, and ``arm=`` (default :data:`YUMI`; any
:class:`Arm`); they return numpy arrays in metres and radians, or small frozen result objects.
Poses are in the arm's base frame.

The building blocks live in subpackages, by concern, and data flows down this list:
:mod:`yumi_pin.arms` (arms as values), :mod:`yumi_pin.geometry` (lines, planes, rotations),
:mod:`yumi_pin.kinematics` (model, State, frames, Jacobians), :mod:`yumi_pin.redundancy` (arm angle,
self-motion), :mod:`yumi_pin.singularities` (circuits, cases, nearest pose, classification,
algorithmic singularities, configuration labels), :mod:`yumi_pin.inverse` (inverse kinematics,
the arm-angle map, escape, RAPID), :mod:`yumi_pin.batch` (many poses: screening, batch
classification, paths, Dask), :mod:`yumi_pin.seed` (the paper's examples and tables),
:mod:`yumi_pin.viz` and :mod:`yumi_pin.cli`. See ``docs/architecture.md``.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("yumi-pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"

from yumi_pin.arms import IIWA, YUMI, Arm
from yumi_pin.arms.yumi import DIMENSIONS as _DIMENSIONS  # 0.1's top-level names, kept (__getattr__)
from yumi_pin.batch import BatchClassification, PathReport, check_path, classify_batch, clearance, screen
from yumi_pin.errors import (
    AlgorithmicSingularityError,
    ArmAngleError,
    InputError,
    MissingExtraError,
    YumiPinError,
)
from yumi_pin.inverse import (
    ArmAngleMap,
    Escape,
    IKResult,
    IKSolution,
    arm_angle_map,
    best_arm_angle,
    escape,
    ik,
)
from yumi_pin.kinematics import State, build_model, fk, jacobian, joint_axes
from yumi_pin.kinematics.joints import within_limits
from yumi_pin.redundancy import arm_angle, move_arm_angle, self_motion
from yumi_pin.singularities import ALGORITHMIC_NAMES as _ALGORITHMIC_NAMES
from yumi_pin.singularities import (
    Classification,
    algorithmic_singularities,
    classify,
    config_label,
    kinematic_limitation,
    lowest_rank,
    nearest_singular,
)
from yumi_pin.singularities.distance import SingularBracket, distance_to_singular
from yumi_pin.tolerances import TOL
from yumi_pin.vocabulary import Convention

__all__ = [
    "IIWA",
    "TOL",
    "YUMI",
    "AlgorithmicSingularityError",
    "Arm",
    "ArmAngleError",
    "ArmAngleMap",
    "BatchClassification",
    "Classification",
    "Convention",
    "Escape",
    "IKResult",
    "IKSolution",
    "InputError",
    "MissingExtraError",
    "PathReport",
    "SingularBracket",
    "State",
    "YumiPinError",
    "__version__",
    "algorithmic_singularities",
    "arm_angle",
    "arm_angle_map",
    "best_arm_angle",
    "build_model",
    "check_path",
    "classify",
    "classify_batch",
    "clearance",
    "config_label",
    "distance_to_singular",
    "escape",
    "fk",
    "ik",
    "jacobian",
    "joint_axes",
    "kinematic_limitation",
    "lowest_rank",
    "move_arm_angle",
    "nearest_singular",
    "screen",
    "self_motion",
    "within_limits",
]

#: Names of yumi-pin 0.8 that live in a subpackage now (the value: where). They stay importable from
#: here, with a DeprecationWarning that names their home; ``__all__`` is the small API above.
MOVED: dict[str, str] = {
    "ALGORITHMIC_TOL": "yumi_pin.tolerances",
    "AbbJoints": "yumi_pin.kinematics.joints",
    "AlgorithmicName": "yumi_pin.vocabulary",
    "AlgorithmicSingularities": "yumi_pin.singularities",
    "ArmAngleGeometry": "yumi_pin.redundancy",
    "ArmAngleInterval": "yumi_pin.inverse",
    "ArmMismatchError": "yumi_pin.errors",
    "BestArmAngle": "yumi_pin.inverse",
    "ConfigLabel": "yumi_pin.singularities",
    "DHRow": "yumi_pin.arms",
    "Joint": "yumi_pin.arms",
    "JointTarget": "yumi_pin.inverse.rapid",
    "KinematicLimitation": "yumi_pin.singularities",
    "Line": "yumi_pin.geometry",
    "LineRelation": "yumi_pin.geometry",
    "LowestRank": "yumi_pin.singularities",
    "PaperExample": "yumi_pin.seed",
    "Plane": "yumi_pin.geometry",
    "RapidError": "yumi_pin.inverse.rapid",
    "Reference": "yumi_pin.vocabulary",
    "RelationKind": "yumi_pin.vocabulary",
    "RepresentationSingularityError": "yumi_pin.errors",
    "RobTarget": "yumi_pin.inverse.rapid",
    "SRDF_PATH": "yumi_pin.kinematics",
    "TOL_DEG": "yumi_pin.tolerances",
    "TableRow": "yumi_pin.seed",
    "UNLISTED_SINGULAR_DEG": "yumi_pin.seed",
    "URDF_PATH": "yumi_pin.kinematics",
    "UnknownFrameError": "yumi_pin.errors",
    "Wrench": "yumi_pin.singularities",
    "arm_angle_geometry": "yumi_pin.redundancy",
    "arm_angle_jacobian": "yumi_pin.redundancy",
    "arm_angle_rate": "yumi_pin.redundancy",
    "as_joint_vector": "yumi_pin.kinematics",
    "augmented_jacobian": "yumi_pin.redundancy",
    "circuits": "yumi_pin.singularities",
    "describe": "yumi_pin.geometry",
    "dh_frames": "yumi_pin.kinematics",
    "dimensionless_jacobian": "yumi_pin.kinematics",
    "format_jointtarget": "yumi_pin.inverse.rapid",
    "format_robtarget": "yumi_pin.inverse.rapid",
    "frame_placement": "yumi_pin.kinematics",
    "frames": "yumi_pin.kinematics",
    "from_abb": "yumi_pin.kinematics",
    "jacobian_minor": "yumi_pin.singularities",
    "joint_placements": "yumi_pin.kinematics",
    "load_model": "yumi_pin.kinematics",
    "load_models": "yumi_pin.kinematics",
    "load_robot": "yumi_pin.loaders",
    "lost_motion": "yumi_pin.singularities",
    "matrix_to_rpy": "yumi_pin.geometry",
    "null_space": "yumi_pin.kinematics",
    "paper_example": "yumi_pin.seed",
    "paper_examples": "yumi_pin.seed",
    "parse_jointtarget": "yumi_pin.inverse.rapid",
    "parse_robtarget": "yumi_pin.inverse.rapid",
    "representation_measure": "yumi_pin.redundancy",
    "seed_screws": "yumi_pin.kinematics",
    "self_collision": "yumi_pin.kinematics.collision",
    "singular_value_ratio": "yumi_pin.kinematics",
    "singular_values": "yumi_pin.kinematics",
    "srdf_string": "yumi_pin.kinematics.srdf",
    "tables": "yumi_pin.seed",
    "to_abb": "yumi_pin.kinematics",
    "urdf_string": "yumi_pin.arms",
    "write_srdf": "yumi_pin.kinematics.srdf",
    "write_urdf": "yumi_pin.arms",
}

# Names of yumi-pin 0.1 that are YuMi's data; they stay importable, outside __all__, read from YUMI.
_YUMI_DATA = {
    "NQ": lambda: YUMI.nq,
    "DH_TABLE": lambda: YUMI.dh,
    "JOINTS": lambda: YUMI.joints,
    "JOINT_NAMES": lambda: YUMI.joint_names,
    "LOWER_LIMITS": lambda: YUMI.lower,
    "UPPER_LIMITS": lambda: YUMI.upper,
    "VELOCITY_LIMITS": lambda: YUMI.velocity,
    "SEED_TO_ABB_AXIS": lambda: YUMI.to_vendor_axis,
    "ABB_AXIS_TO_SEED": lambda: YUMI.from_vendor_axis,
    "CASES": lambda: YUMI.cases.as_dict(),
    "SEED_SCREW_FRAME": lambda: f"F{dict(YUMI.frame_aliases)['seed_F4']}",
}


def __getattr__(name: str):
    if name in MOVED:
        import importlib
        import warnings

        warnings.warn(
            f"yumi_pin.{name} is {MOVED[name]}.{name} now (the top level keeps the small API)",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(importlib.import_module(MOVED[name]), name)
    if name == "DIMENSIONS":
        return _DIMENSIONS
    if name in _YUMI_DATA:
        return _YUMI_DATA[name]()
    if name == "ALGORITHMIC_NAMES":
        return _ALGORITHMIC_NAMES
    raise AttributeError(f"module 'yumi_pin' has no attribute {name!r}")
