"""yumi-pin: kinematics and singularities of ABB's single-arm YuMi (IRB 14050), on Pinocchio.

Public functions take joint values in radians, in the seed paper's joint order q1..q7 (ABB axes
1, 2, 7, 3, 4, 5, 6), and return numpy arrays in metres. Poses are in the IRB 14050 base frame.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("yumi-pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"

from yumi_pin.algorithmic import (
    ALGORITHMIC_NAMES,
    ALGORITHMIC_TOL,
    AlgorithmicSingularities,
    algorithmic_singularities,
)
from yumi_pin.arm_angles import (
    ArmAngleError,
    RepresentationSingularityError,
    arm_angle,
    arm_angle_geometry,
    arm_angle_jacobian,
    augmented_jacobian,
    representation_measure,
)
from yumi_pin.classification import (
    CASES,
    TOL_DEG,
    Classification,
    Wrench,
    circuits,
    classify,
    lost_motion,
    nearest_singular,
)
from yumi_pin.configuration import (
    ConfigLabel,
    KinematicLimitation,
    config_label,
    jacobian_minor,
    kinematic_limitation,
)
from yumi_pin.examples import UNLISTED_SINGULAR_DEG, PaperExample, paper_example, paper_examples
from yumi_pin.geometry import (
    ABB_AXIS_TO_SEED,
    DH_TABLE,
    DIMENSIONS,
    JOINT_NAMES,
    JOINTS,
    LOWER_LIMITS,
    NQ,
    SEED_TO_ABB_AXIS,
    UPPER_LIMITS,
    VELOCITY_LIMITS,
    dh_frames,
)
from yumi_pin.lines import LineRelation, Plane, describe
from yumi_pin.model import (
    SEED_SCREW_FRAME,
    URDF_PATH,
    as_joint_vector,
    fk,
    frame_placement,
    frames,
    jacobian,
    joint_placements,
    load_model,
    load_models,
    matrix_to_rpy,
    within_limits,
)
from yumi_pin.redundancy import (
    AlgorithmicSingularityError,
    arm_angle_rate,
    move_arm_angle,
    null_space,
    self_motion,
)
from yumi_pin.screws import (
    Line,
    dimensionless_jacobian,
    joint_axes,
    seed_screws,
    singular_value_ratio,
    singular_values,
)
from yumi_pin.tables import TableRow, tables
from yumi_pin.urdf import urdf_string, write_urdf

__all__ = [
    "ABB_AXIS_TO_SEED",
    "ALGORITHMIC_NAMES",
    "ALGORITHMIC_TOL",
    "CASES",
    "DH_TABLE",
    "DIMENSIONS",
    "JOINTS",
    "JOINT_NAMES",
    "LOWER_LIMITS",
    "NQ",
    "SEED_SCREW_FRAME",
    "SEED_TO_ABB_AXIS",
    "TOL_DEG",
    "UNLISTED_SINGULAR_DEG",
    "UPPER_LIMITS",
    "URDF_PATH",
    "VELOCITY_LIMITS",
    "AlgorithmicSingularities",
    "AlgorithmicSingularityError",
    "ArmAngleError",
    "Classification",
    "ConfigLabel",
    "KinematicLimitation",
    "Line",
    "LineRelation",
    "PaperExample",
    "Plane",
    "RepresentationSingularityError",
    "TableRow",
    "Wrench",
    "__version__",
    "algorithmic_singularities",
    "arm_angle",
    "arm_angle_geometry",
    "arm_angle_jacobian",
    "arm_angle_rate",
    "as_joint_vector",
    "augmented_jacobian",
    "circuits",
    "classify",
    "config_label",
    "describe",
    "dh_frames",
    "dimensionless_jacobian",
    "fk",
    "frame_placement",
    "frames",
    "jacobian",
    "jacobian_minor",
    "joint_axes",
    "joint_placements",
    "kinematic_limitation",
    "load_model",
    "load_models",
    "lost_motion",
    "matrix_to_rpy",
    "move_arm_angle",
    "nearest_singular",
    "null_space",
    "paper_example",
    "paper_examples",
    "representation_measure",
    "seed_screws",
    "self_motion",
    "singular_value_ratio",
    "singular_values",
    "tables",
    "urdf_string",
    "within_limits",
    "write_urdf",
]
