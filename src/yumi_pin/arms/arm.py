"""An arm as a value: everything the analysis needs to know about one serial revolute arm.

:class:`Arm` is frozen and hashable. It holds the DH rows (the seed's Eq. 1 convention), the joints
(limits, speeds, vendor axis numbers), the named frames, a characteristic length, the catalogue of
singularity cases, and the arm-specific choices the analysis must not hard-code: which joint's zero
makes two axes coincide (the shoulder and wrist algorithmic singularities), which joint ABB's third
configuration boundary leaves out, and what the arm angle is made of. ``yumi_pin.YUMI`` is the IRB
14050; :meth:`Arm.from_dh` builds any other arm from standard DH rows.

Every length is in metres and every angle in radians.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from yumi_pin.arms import checks
from yumi_pin.arms.catalogue import CaseCatalogue
from yumi_pin.arms.dh import DHRow, dh_frames, dh_head, dh_tail, dh_tails
from yumi_pin.arms.parts import (
    EFFORT_PLACEHOLDER,
    VELOCITY_PLACEHOLDER,
    ArmAngleSpec,
    CoincidentAxes,
    Joint,
)
from yumi_pin.arms.urdf_import import import_chain
from yumi_pin.errors import InputError, UnknownFrameError
from yumi_pin.immutable import read_only
from yumi_pin.validation import joint_stack, joint_vector, non_negative

__all__ = ["Arm", "ArmAngleSpec", "CoincidentAxes", "Joint"]


@dataclass(frozen=True)
class Arm:
    """One serial revolute arm; see the module docstring.

    - ``name``: a short identifier (``"yumi"``); ``title``: what to call it in text;
    - ``dh``: the DH rows, F_i in F_(i-1) as ``Tz(d) Rz(q + theta_offset) Tx(a) Rx(alpha)``;
    - ``joints``: one :class:`Joint` per row, in chain order;
    - ``length``: the characteristic length (m) that makes a Jacobian's linear rows commensurate
      with its angular rows when a singular-value ratio is reported (YuMi: the forearm f);
    - ``base_link``, ``tool_link``: URDF names of F0 and of the last DH frame (the flange);
    - ``wcp``: the DH frame whose origin is the wrist centre point (URDF link ``wcp``), or None;
    - ``frame_aliases``: further names of DH frames, ``(name, index)`` pairs;
    - ``cases``: the catalogue of singularity cases, or None (rank and circuits only);
    - ``arm_angle``: what the arm angle is made of, or None (needs ``wcp``);
    - ``shoulder``, ``wrist``: the coincident-axes algorithmic singularities, or None;
    - ``redundant_joint``: the joint left out of J in ABB's third configuration boundary
      (``det J_-k = 0``), or None;
    - ``urdf_name``, ``urdf_file``, ``urdf_comment``, ``effort``: for the generated URDF (the
      committed file's name under ``urdf/``, or None for an arm the package does not ship);
    - ``urdf_base_pose``, ``urdf_tip_pose``: for an arm imported by :meth:`from_urdf`, the
      placement of F0 in the source URDF's base link and of the source URDF's tip link in F_n, 4x4
      homogeneous matrices (metres) as tuples of 4 rows of 4 floats; None means identity (and is
      what every other arm has). :meth:`urdf_tip_in_base` applies them;
    - ``reference_posture``: a regular pose within the limits (rad, chain order), the SRDF's
      ``reference`` group state and a loader's ``q0``, or None;
    - ``srdf_file``: the committed SRDF's name under ``urdf/``, or None.
    """

    name: str
    title: str
    dh: tuple[DHRow, ...]
    joints: tuple[Joint, ...]
    length: float
    base_link: str = "base_link"
    tool_link: str = "tool0"
    wcp: int | None = None
    frame_aliases: tuple[tuple[str, int], ...] = ()
    cases: CaseCatalogue | None = None
    arm_angle: ArmAngleSpec | None = None
    shoulder: CoincidentAxes | None = None
    wrist: CoincidentAxes | None = None
    redundant_joint: int | None = None
    urdf_name: str = ""
    urdf_file: str | None = None
    urdf_comment: str = ""
    effort: float = EFFORT_PLACEHOLDER
    urdf_base_pose: tuple[tuple[float, ...], ...] | None = None
    urdf_tip_pose: tuple[tuple[float, ...], ...] | None = None
    reference_posture: tuple[float, ...] | None = None
    srdf_file: str | None = None

    def __post_init__(self) -> None:
        problems = checks.problems(self)
        if problems:
            raise InputError(f"arm {self.name!r}: " + "; ".join(problems))

    def __getstate__(self) -> dict:
        # the fields only: cached arrays and the Pinocchio model are rebuilt where the arm lands
        return {f.name: getattr(self, f.name) for f in fields(self)}

    # ---- joints ----------------------------------------------------------------------------

    @property
    def nq(self) -> int:
        """Number of joints."""
        return len(self.dh)

    @cached_property
    def lower(self) -> np.ndarray:
        """Lower joint limits (rad), read-only (nq,)."""
        return read_only([j.lower for j in self.joints])

    @cached_property
    def upper(self) -> np.ndarray:
        """Upper joint limits (rad), read-only (nq,)."""
        return read_only([j.upper for j in self.joints])

    @cached_property
    def velocity(self) -> np.ndarray:
        """Top joint speeds (rad/s), read-only (nq,)."""
        return read_only([j.velocity for j in self.joints])

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.name for j in self.joints)

    @property
    def to_vendor_axis(self) -> dict[int, int]:
        """Joint number -> the vendor's axis number (YuMi: ``{3: 7, 4: 3, ...}``)."""
        return {j.number: j.vendor_axis for j in self.joints}

    @property
    def from_vendor_axis(self) -> dict[int, int]:
        """The vendor's axis number -> joint number."""
        return {j.vendor_axis: j.number for j in self.joints}

    @cached_property
    def vendor_order(self) -> tuple[int, ...]:
        """The joints in the vendor's axis order, as 0-based indices into a chain-order ``q``:
        ``q[..., list(arm.vendor_order)]`` is ``q`` in the vendor's order, axis 1 first (YuMi:
        ``(0, 1, 3, 4, 5, 6, 2)``, seed joint 3 last as ABB axis 7; an arm numbered like its
        vendor: ``(0, 1, ..., n - 1)``). The inverse permutation is ``vendor_axis - 1`` per joint.

        Raises ``ValueError`` unless the vendor axis numbers are exactly 1..n (an arm whose joints
        carry no usable vendor numbering has no vendor order).
        """
        axes = [j.vendor_axis for j in self.joints]
        whole = all(isinstance(a, int | np.integer) and not isinstance(a, bool) for a in axes)
        if not whole or sorted(axes) != list(range(1, self.nq + 1)):
            raise InputError(
                f"the arm {self.name!r} has no vendor axis order: its vendor axis numbers are "
                f"{axes}, not 1..{self.nq} in some order"
            )
        return tuple(sorted(range(self.nq), key=lambda i: axes[i]))

    def joint_vector(self, q: ArrayLike) -> np.ndarray:
        """``q`` as a float array of :attr:`nq` finite joint values; ``ValueError`` otherwise."""
        return joint_vector(q, self.nq)

    def within_limits(self, q: ArrayLike, tol: float = 0.0) -> bool:
        """True when every joint value of ``q`` (rad) lies within its limit widened by ``tol`` (rad)."""
        arr = self.joint_vector(q)
        tol = non_negative(tol, "tol", "radians")
        return bool(np.all(arr >= self.lower - tol) and np.all(arr <= self.upper + tol))

    def outside_limits(self, q: ArrayLike) -> np.ndarray:
        """How far each joint value of ``q`` (rad; (n,), or an (N, n) stack) lies beyond its limit
        (rad, same shape): positive above the upper limit, negative below the lower, 0 within."""
        arr = self.joint_vector(q) if np.ndim(q) == 1 else joint_stack(q, self.nq)
        return np.maximum(arr - self.upper, 0.0) - np.maximum(self.lower - arr, 0.0)

    @property
    def has_config_labels(self) -> bool:
        """Whether the arm has what configuration labels need: a shoulder and a wrist joint
        (:attr:`shoulder`, :attr:`wrist`) and a redundant joint (:attr:`redundant_joint`)."""
        return None not in (self.shoulder, self.wrist, self.redundant_joint)

    # ---- frames ----------------------------------------------------------------------------

    @cached_property
    def tails(self) -> np.ndarray:
        """``Tx(a_i) Rx(alpha_i)`` per row, (nq, 4, 4): DH frame F_i in the joint frame i."""
        return dh_tails(self.dh)

    @cached_property
    def joint_origins(self) -> np.ndarray:
        """Placement of joint frame i in joint frame i-1 (in F0 for i = 1) at q = 0, (nq, 4, 4),
        read-only: ``Tx Rx`` of row i-1 then ``Tz Rz`` of row i, the URDF joints' origins."""
        heads = [dh_head(r) for r in self.dh]
        out = np.array([heads[0], *(dh_tail(r) @ h for r, h in zip(self.dh[:-1], heads[1:], strict=True))])
        return read_only(out, copy=False)

    @property
    def link_names(self) -> tuple[str, ...]:
        """URDF names of the joint frames: ``link_1`` .. ``link_n``."""
        return tuple(f"link_{j.number}" for j in self.joints)

    @property
    def dh_frame_names(self) -> tuple[str, ...]:
        """``F0`` .. ``Fn``."""
        return tuple(f"F{i}" for i in range(self.nq + 1))

    @property
    def wcp_link(self) -> str | None:
        """URDF name of the WCP frame, ``"wcp"``, or None."""
        return None if self.wcp is None else "wcp"

    @cached_property
    def _frame_table(self) -> dict[str, tuple[str, int]]:
        table: dict[str, tuple[str, int]] = {"base": ("dh", 0), self.base_link: ("dh", 0)}
        table[self.tool_link] = ("dh", self.nq)
        table.update({f"F{i}": ("dh", i) for i in range(self.nq + 1)})
        table.update({name: ("joint", i) for i, name in enumerate(self.link_names, start=1)})
        if self.wcp is not None:
            table["wcp"] = ("dh", self.wcp)
        table.update({name: ("dh", i) for name, i in self.frame_aliases})
        return table

    @property
    def frame_names(self) -> tuple[str, ...]:
        """Every frame name the arm knows: base, the tool link, F0..Fn, the links, wcp, aliases."""
        return tuple(self._frame_table)

    def frame(self, name: str) -> tuple[str, int]:
        """Where frame ``name`` is: ``("dh", i)`` for DH frame F_i, ``("joint", i)`` for joint frame i.

        Raises :class:`yumi_pin.errors.UnknownFrameError` (a ``ValueError``) listing the known names.
        """
        found = self._frame_table.get(name) if isinstance(name, str) else None
        if found is None:
            known = ", ".join(["base", self.tool_link, *self.dh_frame_names, *self.link_names])
            extra = [n for n in ("wcp", *(a for a, _ in self.frame_aliases)) if n in self._frame_table]
            known = ", ".join([known, *extra])
            raise UnknownFrameError(f"unknown frame {name!r}; known frames: {known}")
        return found

    def dh_frames(self, q: ArrayLike) -> np.ndarray:
        """The DH frames F0..Fn at ``q`` (rad) as a plain numpy product (Eq. 2): (nq + 1, 4, 4)."""
        return dh_frames(self.joint_vector(q), self.dh)

    def urdf_tip_in_base(self, q: ArrayLike) -> np.ndarray:
        """The source URDF's tip link in its base link at ``q`` (rad), (4, 4), metres:
        ``urdf_base_pose @ F_n(q) @ urdf_tip_pose`` (for an arm not imported from a URDF, F_n in F0)."""
        base = np.eye(4) if self.urdf_base_pose is None else np.array(self.urdf_base_pose, dtype=float)
        tip = np.eye(4) if self.urdf_tip_pose is None else np.array(self.urdf_tip_pose, dtype=float)
        return base @ self.dh_frames(q)[-1] @ tip

    # ---- construction ----------------------------------------------------------------------

    @classmethod
    def from_urdf(
        cls, path, base: str | None = None, tip: str | None = None, *, name: str | None = None
    ) -> Arm:
        """An arm (DH form) of the serial chain from link ``base`` to link ``tip`` of the URDF file
        ``path``, read by Pinocchio's parser: :func:`yumi_pin.arms.urdf_import.import_chain`.

        Joint i's signed URDF axis is the z axis of F_(i-1), so joint values (rad) are the URDF's.
        F0 is the base link when its z axis lies on axis 1, F_n the tip link when its z axis lies on
        the last axis; otherwise :attr:`urdf_base_pose` (F0 in the base link) and
        :attr:`urdf_tip_pose` (the tip link in F_n) say where they are, and
        :meth:`urdf_tip_in_base` gives the tip link in the base link. Kept from the file: joint
        names, limits (continuous joints: -2 pi .. 2 pi) and speeds; other joints of the file are held
        at Pinocchio's neutral configuration. Default base: the root link; default tip: the end of
        the one chain of revolute joints (see ``import_chain``). Lengths in metres, angles in
        radians. Raises ``URDFImportError`` (a ``ValueError``) naming the file and the problem.
        """
        return import_chain(path, base, tip, name=name, from_dh=cls.from_dh)

    @classmethod
    def from_dh(
        cls,
        name: str,
        rows: Sequence[DHRow | Sequence[float]],
        lower: ArrayLike,
        upper: ArrayLike,
        velocity: ArrayLike | None = None,
        *,
        title: str | None = None,
        length: float | None = None,
        joint_names: Sequence[str] | None = None,
        vendor_axes: Sequence[int] | None = None,
        wcp: int | None = None,
        arm_angle: ArmAngleSpec | None = None,
        shoulder: CoincidentAxes | None = None,
        wrist: CoincidentAxes | None = None,
        redundant_joint: int | None = None,
        cases: CaseCatalogue | None = None,
        frame_aliases: Sequence[tuple[str, int]] = (),
    ) -> Arm:
        """An arm from standard DH rows ``(theta_offset, d, a, alpha)`` (metres, radians; the seed's
        Eq. 1: ``Tz(d) Rz(q + theta_offset) Tx(a) Rx(alpha)``) and joint limits (rad).

        Args:
            name: a short identifier, also the URDF robot name.
            rows: the DH rows (tuples or :class:`DHRow`), base to flange; the last frame is tool0.
            lower, upper: joint limits (rad), one per row.
            velocity: top joint speeds (rad/s); default 180 deg/s each, a placeholder that matters
                only to simulators.
            length: characteristic length (m); default the longest |d| or |a| after the first row.
            joint_names, vendor_axes: URDF joint names (default ``joint_1`` ..) and the vendor's
                axis numbers (default 1..n).
            wcp, arm_angle, shoulder, wrist, redundant_joint, cases, frame_aliases: as the fields
                of :class:`Arm` (default: none of them).

        Returns:
            The :class:`Arm`. Raises ``ValueError`` naming what is inconsistent.
        """
        dh = checks.dh_rows(rows)
        n = len(dh)
        lo = checks.per_joint(lower, n, "lower")
        hi = checks.per_joint(upper, n, "upper")
        speed = checks.per_joint(VELOCITY_PLACEHOLDER if velocity is None else velocity, n, "velocity")
        names = (
            tuple(joint_names) if joint_names is not None else tuple(f"joint_{i}" for i in range(1, n + 1))
        )
        axes = tuple(vendor_axes) if vendor_axes is not None else tuple(range(1, n + 1))
        if len(names) != n or len(axes) != n:
            raise InputError(f"arm {name!r}: one joint name and one vendor axis per DH row ({n})")
        joints = tuple(
            Joint(i, int(axes[i - 1]), str(names[i - 1]), lo[i - 1], hi[i - 1], speed[i - 1])
            for i in range(1, n + 1)
        )
        if length is None:
            later = [abs(v) for r in dh[1:] for v in (r.d, r.a)] or [abs(v) for r in dh for v in (r.d, r.a)]
            length = max(later) if later and max(later) > 0 else 1.0
        return cls(
            name=name,
            title=title or name,
            dh=dh,
            joints=joints,
            length=float(length),
            wcp=wcp,
            frame_aliases=tuple(frame_aliases),
            cases=cases,
            arm_angle=arm_angle,
            shoulder=shoulder,
            wrist=wrist,
            redundant_joint=redundant_joint,
            urdf_name=name,
            urdf_comment=(
                f" Generated by yumi-pin from the DH table of the arm {name!r}. Units: metres, radians. "
            ),
        )
