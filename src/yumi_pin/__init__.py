"""yumi-pin: kinematics and singularities of ABB's single-arm YuMi (IRB 14050), on Pinocchio.

Public functions take joint values in radians, in the seed paper's joint order q1..q7 (ABB axes
1, 2, 7, 3, 4, 5, 6), and return numpy arrays in metres. Poses are in the IRB 14050 base frame.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("yumi-pin")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0+unknown"

from yumi_pin.examples import PaperExample, paper_example, paper_examples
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
from yumi_pin.screws import Line, joint_axes, seed_screws, singular_value_ratio, singular_values
from yumi_pin.tables import TableRow, tables
from yumi_pin.urdf import urdf_string, write_urdf

__all__ = [
    "ABB_AXIS_TO_SEED",
    "DH_TABLE",
    "DIMENSIONS",
    "JOINTS",
    "JOINT_NAMES",
    "LOWER_LIMITS",
    "NQ",
    "SEED_SCREW_FRAME",
    "SEED_TO_ABB_AXIS",
    "UPPER_LIMITS",
    "URDF_PATH",
    "VELOCITY_LIMITS",
    "Line",
    "PaperExample",
    "TableRow",
    "__version__",
    "as_joint_vector",
    "dh_frames",
    "fk",
    "frame_placement",
    "frames",
    "jacobian",
    "joint_axes",
    "joint_placements",
    "load_model",
    "load_models",
    "matrix_to_rpy",
    "paper_example",
    "paper_examples",
    "seed_screws",
    "singular_value_ratio",
    "singular_values",
    "tables",
    "urdf_string",
    "within_limits",
    "write_urdf",
]
