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

from yumi_pin.arms import IIWA, YUMI, Arm, DHRow, Joint, urdf_string, write_urdf
from yumi_pin.batch import BatchClassification, PathReport, check_path, classify_batch, clearance, screen
from yumi_pin.errors import (
    AlgorithmicSingularityError,
    ArmAngleError,
    ArmMismatchError,
    MissingExtraError,
    RepresentationSingularityError,
    UnknownFrameError,
)
from yumi_pin.geometry import Line, LineRelation, Plane, describe, matrix_to_rpy
from yumi_pin.inverse import (
    ArmAngleInterval,
    ArmAngleMap,
    BestArmAngle,
    Escape,
    IKResult,
    IKSolution,
    arm_angle_map,
    best_arm_angle,
    escape,
    ik,
)
from yumi_pin.inverse.rapid import (
    JointTarget,
    RapidError,
    RobTarget,
    format_jointtarget,
    format_robtarget,
    parse_jointtarget,
    parse_robtarget,
)
from yumi_pin.kinematics import (
    URDF_PATH,
    State,
    build_model,
    dimensionless_jacobian,
    fk,
    frame_placement,
    frames,
    jacobian,
    joint_axes,
    joint_placements,
    load_model,
    load_models,
    null_space,
    seed_screws,
    singular_value_ratio,
    singular_values,
)
from yumi_pin.kinematics.collision import self_collision
from yumi_pin.kinematics.joints import AbbJoints, as_joint_vector, dh_frames, from_abb, to_abb, within_limits
from yumi_pin.kinematics.model import SRDF_PATH
from yumi_pin.kinematics.srdf import srdf_string, write_srdf
from yumi_pin.loaders import load_robot
from yumi_pin.redundancy import (
    ArmAngleGeometry,
    arm_angle,
    arm_angle_geometry,
    arm_angle_jacobian,
    arm_angle_rate,
    augmented_jacobian,
    move_arm_angle,
    representation_measure,
    self_motion,
)
from yumi_pin.seed import UNLISTED_SINGULAR_DEG, PaperExample, TableRow, paper_example, paper_examples, tables
from yumi_pin.singularities import (
    AlgorithmicSingularities,
    Classification,
    ConfigLabel,
    KinematicLimitation,
    LowestRank,
    Wrench,
    algorithmic_singularities,
    circuits,
    classify,
    config_label,
    jacobian_minor,
    kinematic_limitation,
    lost_motion,
    lowest_rank,
    nearest_singular,
)
from yumi_pin.tolerances import ALGORITHMIC_TOL, TOL, TOL_DEG
from yumi_pin.vocabulary import AlgorithmicName, Convention, Reference, RelationKind

__all__ = [
    "ALGORITHMIC_TOL",
    "IIWA",
    "SRDF_PATH",
    "TOL",
    "TOL_DEG",
    "UNLISTED_SINGULAR_DEG",
    "URDF_PATH",
    "YUMI",
    "AbbJoints",
    "AlgorithmicName",
    "AlgorithmicSingularities",
    "AlgorithmicSingularityError",
    "Arm",
    "ArmAngleError",
    "ArmAngleGeometry",
    "ArmAngleInterval",
    "ArmAngleMap",
    "ArmMismatchError",
    "BatchClassification",
    "BestArmAngle",
    "Classification",
    "ConfigLabel",
    "Convention",
    "DHRow",
    "Escape",
    "IKResult",
    "IKSolution",
    "Joint",
    "JointTarget",
    "KinematicLimitation",
    "Line",
    "LineRelation",
    "LowestRank",
    "MissingExtraError",
    "PaperExample",
    "PathReport",
    "Plane",
    "RapidError",
    "Reference",
    "RelationKind",
    "RepresentationSingularityError",
    "RobTarget",
    "State",
    "TableRow",
    "UnknownFrameError",
    "Wrench",
    "__version__",
    "algorithmic_singularities",
    "arm_angle",
    "arm_angle_geometry",
    "arm_angle_jacobian",
    "arm_angle_map",
    "arm_angle_rate",
    "as_joint_vector",
    "augmented_jacobian",
    "best_arm_angle",
    "build_model",
    "check_path",
    "circuits",
    "classify",
    "classify_batch",
    "clearance",
    "config_label",
    "describe",
    "dh_frames",
    "dimensionless_jacobian",
    "escape",
    "fk",
    "format_jointtarget",
    "format_robtarget",
    "frame_placement",
    "frames",
    "from_abb",
    "ik",
    "jacobian",
    "jacobian_minor",
    "joint_axes",
    "joint_placements",
    "kinematic_limitation",
    "load_model",
    "load_models",
    "load_robot",
    "lost_motion",
    "lowest_rank",
    "matrix_to_rpy",
    "move_arm_angle",
    "nearest_singular",
    "null_space",
    "paper_example",
    "paper_examples",
    "parse_jointtarget",
    "parse_robtarget",
    "representation_measure",
    "screen",
    "seed_screws",
    "self_collision",
    "self_motion",
    "singular_value_ratio",
    "singular_values",
    "srdf_string",
    "tables",
    "to_abb",
    "urdf_string",
    "within_limits",
    "write_srdf",
    "write_urdf",
]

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
    if name == "DIMENSIONS":
        from yumi_pin.arms.yumi import DIMENSIONS

        return DIMENSIONS
    if name in _YUMI_DATA:
        return _YUMI_DATA[name]()
    if name == "ALGORITHMIC_NAMES":
        from yumi_pin.singularities import ALGORITHMIC_NAMES

        return ALGORITHMIC_NAMES
    raise AttributeError(f"module 'yumi_pin' has no attribute {name!r}")
