"""Every tolerance that decides a result of the analysis, in one place, each with why it has its value.

Units follow the API's rule: radians for joint-space distances and angles, metres for lengths;
relative tolerances are dimensionless. The defaults of the public functions are these names, so a
change here is a change of behaviour everywhere, and the tests that pin behaviour will say so.
(The drawing's own sizes and tolerances, in millimetres of a picture, are in :mod:`yumi_pin.viz`.)
"""

from __future__ import annotations

import math

__all__ = [
    "ALGORITHMIC_TOL",
    "BOUNDARY_F_TOL",
    "BOUNDARY_STEP_TOL",
    "CIRCUIT_F_TOL",
    "DISTANCE_FLOOR",
    "GIMBAL_TOL",
    "HELD_STEPS",
    "HELD_WEIGHT",
    "IK_DUPLICATE_TOL",
    "IK_EXACT_TOL",
    "IK_FAMILY_TOL",
    "IK_GRID_MARGIN",
    "IK_ROOT_TOL",
    "ILL_CONDITIONED",
    "LOCKED_RATE",
    "MAX_STEP",
    "MAX_TOL",
    "MINOR_ZERO",
    "MODEL_MATCH_TOL",
    "MOVE_MAX_STEPS",
    "MOVE_MAX_STEP_FLOOR",
    "MOVE_MIN_STEP",
    "MOVE_TOL",
    "MOVE_TOL_FLOOR",
    "NEAR_CIRCUIT_GAIN",
    "NULL_SPACE_RTOL",
    "PROJECTION_RCOND",
    "PROJECTION_STEP_TOL",
    "PURE_MOMENT_TOL",
    "RANK_RTOL",
    "RATIO_FLOOR",
    "RELATION_RTOL",
    "REPRESENTATION_TOL",
    "RESIDUAL_FLOOR",
    "RIGHT_ANGLE_RTOL",
    "ROUNDING_ALLOWANCE",
    "SEED_SIGN_TOL",
    "SINGULAR_F_TOL",
    "STALL_F_TOL",
    "STALL_STEPS",
    "STUCK_REASON_TOL",
    "SVD_ALLOWANCE",
    "TOL",
    "TOL_DEG",
    "TRANSVERSAL_RTOL",
    "VANISHED_COEFFICIENT",
    "WRIST_GUARD",
]

#: :data:`TOL` in degrees, for the command line and for compatibility (``tol_deg=``).
TOL_DEG: float = 0.3

#: Classification (rad): a pose is singular when an exactly singular pose lies within this
#: joint-space Euclidean distance. 0.3 deg, not the 0.2 deg first planned: the seed prints its
#: examples to 0.01 deg, and two of them (B4c 0.233 deg from any singular pose, A1c 0.257 deg from
#: the pose where L2 = L7 holds) lie beyond 0.2 deg.
TOL: float = math.radians(TOL_DEG)

#: The largest classification tolerance taken (rad; 180 deg). The nearest-pose solves are local, so
#: a wider one means nothing, and the batch engine's certified bound grows as exp(tol) (1e10
#: overflowed it).
MAX_TOL: float = math.pi

#: Configuration labels: a minor ``det J_-k`` (of the dimensionless screws) below this in size has
#: sign 0, as ``sign q2`` of q2 = 0 is 0. An exactly zero minor comes out of rounding as +-1e-17 or
#: so, and its sign then flipped with a turn of q1 (360 deg: the same pose).
MINOR_ZERO: float = 1e-12

#: A joint-space distance (rad) below this is zero: an exactly singular pose is singular at any
#: tolerance, ``tol=0`` included (its distance to itself comes out ~1e-16, not 0). Distances below
#: it, and the joint values below it of a reported pose (a classification's ``nearest``, the
#: lowest-rank pose: :func:`yumi_pin.singularities.projection.landing`), are reported as 0.0
#: (:func:`yumi_pin.resolution.resolved`): their digits are rounding, other on another machine.
DISTANCE_FLOOR: float = 1e-12

#: A pose residual below this (tool0 position, m; rotation and arm angle, rad) is rounding and is
#: reported as 0.0: a pose computed through the chain's hundred or so operations on values of about
#: 1 is exact to ~1e-15, and solutions are checked to :data:`IK_EXACT_TOL` (1e-10).
RESIDUAL_FLOOR: float = 1e-12

#: A ratio of singular values (smallest over largest) below this is reported as 0.0
#: (:func:`yumi_pin.resolution.resolved`). The SVD is backward stable: it finds the smallest
#: singular value to within a few ``eps`` (2.2e-16) of the largest, so an exactly singular pose
#: gives 1e-17..1e-16, other digits on another BLAS kernel; a ratio of 1e-12 still has three or four
#: digits right, and the seed's printed examples, 0.01 deg from singular, are 1e-7 or more.
RATIO_FLOOR: float = 1e-12

#: Rank of a screw system: singular values of balanced screws (unit columns, moments scaled by the
#: largest) below this times the largest count as zero. Exactly singular poses reach ~1e-15; the
#: seed's printed examples, 0.01 deg off, stay above ~1e-7, so 1e-8 separates the two.
RANK_RTOL: float = 1e-8

#: Null space of J: singular values of the dimensionless Jacobian below this times the largest are
#: zero. Tighter than :data:`RANK_RTOL` because a null vector is asked for at poses that are exact
#: (the seed's rank-5 examples as printed, A1a and B1a, are exact to ~1e-17).
NULL_SPACE_RTOL: float = 1e-9

#: Algorithmic singularities: 1e-3 rad (0.057 deg) of q2 or q6, 1e-3 rad of arm angle per rad of
#: self-motion, a sine of 1e-3: well below what a controller resolves, well above rounding.
ALGORITHMIC_TOL: float = 1e-3

#: Below this sine (the representation measure) the arm angle is not computed: the angle no longer
#: depends continuously on the pose, and its digits would be rounding noise.
REPRESENTATION_TOL: float = 1e-9

#: Below this ``|d psi/dq . n|`` (rad/rad) the arm-angle self-motion is refused: the rate is at the
#: level of rounding in the gradient, so its inverse is noise.
LOCKED_RATE: float = 1e-12

#: Line geometry of dependent axes: angle tolerance (rad) and, times the lines' spread, length
#: tolerance. Meant for exactly singular poses, where relations hold to ~1e-12.
RELATION_RTOL: float = 1e-6

#: Transversals of four or five lines: singular values of their Plücker matrix below this times the
#: largest are zero, and the Klein-quadric coefficients below it vanish.
TRANSVERSAL_RTOL: float = 1e-7

#: A joint motion of size t turns a balanced screw by at most ~3 t per joint, so a set of k screws
#: that becomes dependent within t has its smallest singular value below ~8 sqrt(k) t; 25 covers
#: every k <= 7 with margin. Used to skip cases that cannot hold within the tolerance.
NEAR_CIRCUIT_GAIN: float = 25.0

#: Nearest-pose solves: the largest joint motion (rad) per Newton step, so that the solve stays near
#: the start and finds the nearest pose rather than any pose of the set.
MAX_STEP: float = 0.05

#: Nearest-pose solves: converged when the last step moved the pose by less than this (rad). Far
#: from the start the iteration converges only linearly, so this is also how well a distance is known.
PROJECTION_STEP_TOL: float = 1e-7

#: Residual of ``J^T W = 0`` (W unit) at which a pose is exactly singular: the smallest singular
#: value of J is then below it, 1e-5 of :data:`RANK_RTOL`, and ~100 roundings of an O(1) entry.
SINGULAR_F_TOL: float = 1e-13

#: Residual of ``S_C lambda = 0`` (|lambda| = 1) at which the screws of a set C are dependent.
CIRCUIT_F_TOL: float = 1e-12

#: Where strata of the singular set meet (the seed's rank-4 combinations, e.g. A1b with A4a, or
#: the coincident-axes strata of an arm without offsets), the lost wrench is not unique or the
#: linearisation degenerates, and a solve creeps along the stratum: its steps stop shrinking below
#: :data:`PROJECTION_STEP_TOL` with the residual stuck at 1e-13..1e-10, or shrink only linearly. A
#: pose whose residual is below this after :data:`STALL_STEPS` such steps (or after the last
#: iteration) is accepted as on the set: the smallest singular value of J is then below 1e-9,
#: a tenth of :data:`RANK_RTOL`, so every rank test calls it singular.
STALL_F_TOL: float = 1e-9

#: See :data:`STALL_F_TOL`.
STALL_STEPS: int = 10

#: Nearest-pose solves: each step solves the linearised equations by an SVD of their Jacobian, and
#: singular values below this times the largest are dropped. Near a solution the equations can be
#: redundant (coincident axes make rows of ``S_C lambda = 0`` dependent), and the small singular
#: values are then of the size of the residual: a step along them would be noise. (The solve through
#: the normal equations A A^T that came before dropped them implicitly, below sqrt(r eps) ~ 5e-8.)
PROJECTION_RCOND: float = 1e-7

#: Nearest-pose solves: a step whose linearised equations have singular values below this times
#: the largest is not determined by the data beyond ~1e-10 (rounding, 1e-16, times the condition
#: number). That happens where sheets of the set cross (the iiwa's q4 = 0 and q6 = 0): the next step
#: is thrown far by the last bits, and two machines (two BLAS kernels) went on to different poses.
#: A solve there that is already on the set (residual below :data:`STALL_F_TOL`) stops and is
#: accepted, as a stalled one is.
ILL_CONDITIONED: float = 1e-6

#: A circuit solve that lands where a smaller set inside the circuit is dependent (YuMi's
#: {2, 5, 7} where L5 = L7: a combination coefficient vanishes, below :data:`VANISHED_COEFFICIENT`
#: of its unit vector) is tried again with its first :data:`HELD_STEPS` steps holding the
#: coefficients :data:`HELD_WEIGHT` times stiffer than the pose, which keeps it on the branch where
#: every screw takes part. 5 and 100 bring back all the poses near the seed's examples tried
#: (10 was not always enough).
HELD_STEPS: int = 5
#: See :data:`HELD_STEPS`.
HELD_WEIGHT: float = 100.0
#: See :data:`HELD_STEPS`.
VANISHED_COEFFICIENT: float = 1e-8

#: ABB's third boundary, det J_-3 = 0 (the solve of :func:`yumi_pin.kinematic_limitation`): the
#: residual of the (dimensionless) minor and the last step (rad) at convergence; a point whose
#: minor is above :data:`BOUNDARY_F_TOL` is not on the boundary.
BOUNDARY_F_TOL: float = 1e-12
#: See :data:`BOUNDARY_F_TOL`.
BOUNDARY_STEP_TOL: float = 1e-9
#: Where ``sin(q_wrist / 2)`` is below this, the minor divided by it is 0/0 and is evaluated beside
#: the wrist boundary instead, at twice this value (rad).
WRIST_GUARD: float = 1e-6

#: :func:`yumi_pin.move_arm_angle`: the pose error (``log6`` of tool0, m and rad) and arm-angle error
#: (rad) each step is corrected to (rounding of a pose is ~1e-16 m), and the smallest arm-angle step
#: (rad) it halves down to before it says why it cannot go on.
MOVE_TOL: float = 1e-12
#: See :data:`MOVE_TOL`.
MOVE_MIN_STEP: float = 1e-7
#: :func:`yumi_pin.move_arm_angle`'s bounds: ``max_step`` is at least this (rad; 0.0057 deg), ``tol``
#: at least :data:`MOVE_TOL_FLOOR` (a pose cannot be corrected below rounding), and it gives up
#: after :data:`MOVE_MAX_STEPS` steps (taken or halved), saying how far it got. At the floor a
#: change of 0.1 rad takes 1,000 steps; each is about 1 ms, so no call runs much past 2 s.
MOVE_MAX_STEP_FLOOR: float = 1e-4
#: See :data:`MOVE_MAX_STEP_FLOOR`.
MOVE_TOL_FLOOR: float = 1e-15
#: See :data:`MOVE_MAX_STEP_FLOOR`.
MOVE_MAX_STEPS: int = 2_000
#: Within this (rad, or rad/rad) of zero, the shoulder or wrist joint, ``h4 . e_r``, or the arm-angle
#: rate is named as the reason :func:`yumi_pin.move_arm_angle` stopped.
STUCK_REASON_TOL: float = 1e-2

#: Below this sine of the angle between ``n`` and h4 (or with ``h4 . e_r`` exactly 0) the seed's arm
#: angle is not differentiable: its sign factor flips there.
SEED_SIGN_TOL: float = 1e-9

#: A lost wrench whose force is below this (of a unit wrench) is a pure moment.
PURE_MOMENT_TOL: float = 1e-10

#: A Pinocchio model given to :class:`yumi_pin.State` must place its joints within this (m, and of
#: a rotation matrix's entries) of where the arm's DH table puts them.
MODEL_MATCH_TOL: float = 1e-9

#: Roll-pitch-yaw: within this (rad) of pitch +-90 deg only yaw -+ roll is defined, and roll is set
#: to 0 as RobotStudio does.
GIMBAL_TOL: float = 1e-9

#: An angle within this relative distance of a multiple of 90 deg gets exact cosine and sine.
RIGHT_ANGLE_RTOL: float = 1e-15

#: Inverse kinematics: every returned solution reproduces the tool0 pose (m, and rad of rotation)
#: and the arm angle (rad) to this, checked with Pinocchio (the issue's promise: 1e-10).
IK_EXACT_TOL: float = 1e-10

#: The solver's Newton steps stop once every residual (m, rad) is below this; well inside
#: IK_EXACT_TOL so that the check with Pinocchio, a different computation, passes with room.
IK_ROOT_TOL: float = 1e-12

#: Two solutions whose joints agree to this (rad, modulo 2 pi) are one. Distinct solutions of a
#: pose away from its singular poses are far further apart; Newton's end points agree to ~1e-14.
IK_DUPLICATE_TOL: float = 1e-7

#: Within the joint limits the (q2, q6) grid covers the limits of q2 and q6 and this much more
#: (rad), so that a solution at a limit lies inside a cell rather than on the grid's edge.
IK_GRID_MARGIN: float = math.radians(2.0)

#: A solution whose shoulder (wrist) joint is within this (rad) of 0 is on a continuum: the
#: counter-rotation of the coincident axes keeps tool0 and the arm angle. Newton lands on the
#: continuum to ~1e-15; a solution merely near it is an isolated one.
IK_FAMILY_TOL: float = 1e-9

#: Screening (:mod:`yumi_pin.batch`): the allowance, relative to tr(G), for the rounding of the
#: smallest eigenvalue of the Gram matrix G = S S^T computed by forming G and factorising it
#: (backward error a few n u |G|, u = 1.1e-16, n = 6). Added to the squared threshold, so that
#: rounding never clears a pose the exact arithmetic would flag.
ROUNDING_ALLOWANCE: float = 1e-13
#: Screening's second test: the SVD of the screws is backward stable (the exact SVD of a matrix
#: within a few n u |S| of S); this, relative to |S|_F, is added to both of its perturbation bounds.
SVD_ALLOWANCE: float = 1e-13
