"""Where the camera goes and where the labels go: pure geometry of the page, no drawing.

The camera is meshcat's (a three.js ``PerspectiveCamera``, vertical field of view 75 deg, its up
the base frame's z): :func:`scene_camera` aims it at a scene. :func:`place_labels` then moves the
scene's labels so that each lies inside the part of the page the caption leaves free and none
covers another. Positions are in the base frame F0 (metres); on the page they are in
*screen units*: x to the right and y up, both in units of half the page's height, (0, 0) at the
page's centre (so y runs from -1 to 1 and x from -:data:`ASPECT` to :data:`ASPECT`).
Everything here is deterministic: the same scene gives the same camera and the same labels.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace

import numpy as np

from yumi_pin.kinematics import State
from yumi_pin.viz.scene import UP, Item, Scene, unit

__all__ = ["ASPECT", "FOV_DEG", "FREE", "Camera", "label_box", "place_labels", "scene_camera"]

#: meshcat's camera: vertical field of view (deg).
FOV_DEG = 75.0
#: The page's width over its height that labels are laid out for (the gallery's thumbnails are
#: 1000 x 640, the README's picture 1100 x 720, a browser window about 1.6).
ASPECT = 1.5
#: The part of the page labels are kept in, (x0, x1, y0, y1) as fractions of the page from its
#: centre: 0 is the centre, -1 and 1 its edges. Right of the caption (which covers the left
#: 36 % of a 1000-pixel page), below meshcat's "Open Controls" bar (the top 3 %).
FREE = (-0.26, 0.97, -0.95, 0.91)
_GAP = 0.008  # screen units of clear space kept between two labels


@dataclass(frozen=True)
class Camera:
    """A perspective camera at ``eye`` looking at ``target`` (base frame, metres), its up the
    base frame's z projected, with a vertical field of view ``fov_deg`` and a page ``aspect``."""

    target: np.ndarray
    eye: np.ndarray
    fov_deg: float = FOV_DEG
    aspect: float = ASPECT

    @property
    def forward(self) -> np.ndarray:
        return unit(self.target - self.eye)

    @property
    def right(self) -> np.ndarray:
        r = np.cross(self.forward, UP)
        return unit(r) if np.linalg.norm(r) > 1e-6 else np.array([0.0, 1.0, 0.0])

    @property
    def up(self) -> np.ndarray:
        return np.cross(self.right, self.forward)

    @property
    def tan_half(self) -> float:
        return math.tan(math.radians(self.fov_deg) / 2)

    def project(self, points) -> tuple[np.ndarray, np.ndarray]:
        """Screen positions (n, 2) (screen units, see the module) and depths (n,) (metres along the
        view; positive in front of the camera) of ``points`` (n, 3) (base frame, metres)."""
        v = np.atleast_2d(np.asarray(points, dtype=float)) - self.eye
        depth = v @ self.forward
        safe = np.where(np.abs(depth) > 1e-9, depth, 1e-9)
        xy = np.stack([v @ self.right, v @ self.up], axis=1) / (safe[:, None] * self.tan_half)
        return xy, depth

    def clip(self, a, b, near: float = 0.1) -> tuple[np.ndarray, np.ndarray] | None:
        """The part of the segment ``a`` ``b`` (base frame, metres) at least ``near`` metres in front
        of the camera, in the same order, or None if there is none."""
        a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
        da, db = float((a - self.eye) @ self.forward), float((b - self.eye) @ self.forward)
        if da < near and db < near:
            return None
        if da < near:
            a = a + (near - da) / (db - da) * (b - a)
        elif db < near:
            b = b + (near - db) / (da - db) * (a - b)
        return a, b

    def unproject(self, xy, depth: float) -> np.ndarray:
        """The point (base frame, metres) at screen position ``xy`` and ``depth`` metres along the view."""
        x, y = xy
        s = depth * self.tan_half
        return self.eye + depth * self.forward + x * s * self.right + y * s * self.up

    def pixel(self, points, size: tuple[int, int]) -> np.ndarray:
        """Pixel positions (column, row from the top) of ``points`` on a page of ``size`` (width,
        height in pixels), with this camera's field of view (meshcat fits it to the page's height)."""
        xy, _ = self.project(points)
        half = size[1] / 2
        return np.stack([size[0] / 2 + xy[:, 0] * half, half - xy[:, 1] * half], axis=1)


def _best_view(points: np.ndarray) -> np.ndarray:
    """Of views from 12 directions around and 25 deg above the scene, the one showing ``points``
    most spread out on the page (the largest area of their projected spread)."""
    centred = points - points.mean(axis=0)
    best, best_score = None, -1.0
    for azimuth in np.radians(np.arange(0, 360, 30)):
        view = np.array(
            [math.cos(azimuth) * math.cos(0.44), math.sin(azimuth) * math.cos(0.44), math.sin(0.44)]
        )
        right = unit(np.cross(UP, view))
        up = np.cross(view, right)
        flat = np.stack([centred @ right, centred @ up], axis=1)
        score = float(np.linalg.det(flat.T @ flat))
        if score > best_score + 1e-12:
            best, best_score = view, score
    return best


def scene_camera(scene: Scene, aspect: float = ASPECT) -> Camera:
    """The camera of ``scene``: it looks at the middle of the box around the arm (its joint and DH
    frames) and the scene's points and polygons, from ``scene.view`` (a direction from the scene
    towards the camera; by default the best of 12 directions 25 deg above), far enough to see the
    box (closer by ``scene.zoom``), and a little to the left of it so that the scene clears the
    caption."""
    state = State(scene.q, scene.arm)
    arm = np.array([*state.frames[:, :3, 3], *state.placements[:, :3, 3]])
    extra = [p for it in scene.items if it.kind in ("point", "polygon") for p in it.points]
    box = np.array([*arm, *extra])
    lo, hi = box.min(axis=0), box.max(axis=0)
    target = 0.5 * (lo + hi)
    view = _best_view(box) if scene.view is None else unit(np.asarray(scene.view, dtype=float))
    radius = max(0.3, 0.5 * float(np.linalg.norm(hi - lo)))
    distance = 1.1 * radius / math.sin(math.radians(30)) / scene.zoom
    # the caption covers the left third of the page: look a little to the left of the scene
    right = np.cross(UP, view)  # the page's right: forward (-view) x up
    right = unit(right) if np.linalg.norm(right) > 1e-6 else np.array([0.0, 1.0, 0.0])
    target = target - 0.3 * distance * math.tan(math.radians(37.5)) * right
    return Camera(target, target + view * distance, aspect=aspect)


def label_box(it: Item, camera: Camera, aspect_of: Callable[[str], float]) -> np.ndarray:
    """The rectangle (x0, x1, y0, y1, screen units) the label ``it`` covers on the page: a sprite of
    constant size on screen, ``it.size / tan(fov / 2)`` high, as wide as its text's picture
    (``aspect_of(text)``: width over height), centred on its anchor."""
    (xy,), _ = camera.project(it.points)
    h = it.size / camera.tan_half
    w = h * aspect_of(it.text)
    return np.array([xy[0] - w / 2, xy[0] + w / 2, xy[1] - h / 2, xy[1] + h / 2])


def _region(camera: Camera) -> np.ndarray:
    x0, x1, y0, y1 = FREE
    return np.array([x0 * camera.aspect, x1 * camera.aspect, y0, y1])


def _inside(box: np.ndarray, region: np.ndarray) -> bool:
    return bool(box[0] >= region[0] and box[1] <= region[1] and box[2] >= region[2] and box[3] <= region[3])


def _overlap(box: np.ndarray, others: list[np.ndarray]) -> float:
    total = 0.0
    for o in others:
        dx = min(box[1], o[1]) - max(box[0], o[0]) + _GAP
        dy = min(box[3], o[3]) - max(box[2], o[2]) + _GAP
        if dx > 0 and dy > 0:
            total += dx * dy
    return total


def _outside(box: np.ndarray, region: np.ndarray) -> float:
    return (
        max(0.0, region[0] - box[0])
        + max(0.0, box[1] - region[1])
        + max(0.0, region[2] - box[2])
        + max(0.0, box[3] - region[3])
    )


def _candidates(it: Item, camera: Camera, w: float, h: float, region: np.ndarray) -> Iterable[np.ndarray]:
    """Where the label may go, best first (screen positions with depths): its anchor; beside the
    segment it names (the part in front of the camera), from the named end back; around the anchor
    (moved into the free region)."""
    (xy,), (depth,) = camera.project(it.points)
    yield np.array([xy[0], xy[1], depth])
    seen = None if it.along is None else camera.clip(*it.along)
    if seen is not None:
        ends, _ = camera.project(np.array(seen))
        d = ends[1] - ends[0]
        n = np.array([-d[1], d[0]]) / max(float(np.linalg.norm(d)), 1e-12)
        clear = abs(n[0]) * w / 2 + abs(n[1]) * h / 2 + _GAP
        for t in np.linspace(1.0, 0.0, 41):
            (pxy,), (pd,) = camera.project(seen[0] + t * (seen[1] - seen[0]))
            for side in (1.0, -1.0):
                yield np.array([*(pxy + side * clear * n), pd])
    cx = min(max(xy[0], region[0] + w / 2), region[1] - w / 2)
    cy = min(max(xy[1], region[2] + h / 2), region[3] - h / 2)
    steps = [
        (i, j)
        for r in range(0, 9)
        for i in range(-r, r + 1)
        for j in range(-r, r + 1)
        if max(abs(i), abs(j)) == r
    ]
    steps.sort(key=lambda s: (s[0] ** 2 + s[1] ** 2, math.atan2(s[1], s[0])))
    for i, j in steps:
        yield np.array([cx + i * (w / 2 + _GAP), cy + j * (h + _GAP), depth])


def place_labels(
    items: Iterable[Item], camera: Camera, aspect_of: Callable[[str], float]
) -> tuple[Item, ...]:
    """``items`` with each label moved (``points``, base frame, metres) so that, seen by ``camera``,
    it lies inside the free part of the page (:data:`FREE`) and covers no label placed before it.

    Labels are placed in order, each at the first of its candidates that fits: its own anchor;
    beside the segment it names (``Item.along``), from the named end back; then around its anchor,
    moved into the free region, in rings. A label that fits nowhere goes where it overlaps least.
    A moved label keeps the depth of its anchor, so its size on the page is unchanged. Other items
    are returned as they are. ``aspect_of(text)`` is a label's width over its height (its picture).
    """
    items = tuple(items)
    region = _region(camera)
    placed: list[np.ndarray] = []
    out = []
    for it in items:
        if it.kind != "label":
            out.append(it)
            continue
        h = it.size / camera.tan_half
        w = h * aspect_of(it.text)
        best, best_cost = None, math.inf
        for c in _candidates(it, camera, w, h, region):
            if c[2] <= 0.05:  # behind the camera, or at it
                continue
            box = np.array([c[0] - w / 2, c[0] + w / 2, c[1] - h / 2, c[1] + h / 2])
            cost = 10.0 * _outside(box, region) + _overlap(box, placed)
            if cost < best_cost - 1e-12:
                best, best_cost = (c, box), cost
            if cost == 0.0:
                break
        if best is None:  # every candidate behind the camera: leave it where it is
            out.append(it)
            continue
        (c, box) = best
        placed.append(box)
        out.append(replace(it, points=camera.unproject(c[:2], float(c[2]))[None, :]))
    return tuple(out)
