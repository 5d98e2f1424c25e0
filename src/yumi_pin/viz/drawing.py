"""Drawing a scene into meshcat: the arm through Pinocchio's ``MeshcatVisualizer`` (the URDF's
primitive geometry), the items as meshcat objects (the labels placed by
:func:`yumi_pin.viz.layout.place_labels`), and the camera of :func:`yumi_pin.viz.layout.scene_camera`."""

from __future__ import annotations

import math
import warnings

import numpy as np

from yumi_pin.errors import InputError
from yumi_pin.kinematics import load_models
from yumi_pin.viz.layout import place_labels, scene_camera
from yumi_pin.viz.scene import Item, Scene
from yumi_pin.viz.text import label_png, text_aspect

with warnings.catch_warnings():  # pyzmq's DeprecationWarning on meshcat's import (meshcat 0.3.2)
    warnings.simplefilter("ignore", DeprecationWarning)
    import meshcat.geometry as mg
    from pinocchio.visualize import MeshcatVisualizer

__all__ = ["draw"]

_LABEL_ORDER = 10  # three.js renderOrder of the labels: drawn after every other (translucent) object


def _rotation_y_to(d: np.ndarray) -> np.ndarray:
    """A rotation taking the y axis (meshcat's cylinder axis) onto the unit vector ``d``."""
    y = np.array([0.0, 1.0, 0.0])
    axis = np.cross(y, d)
    s, c = float(np.linalg.norm(axis)), float(y @ d)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / s
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    angle = math.atan2(s, c)
    return np.eye(3) + math.sin(angle) * kx + (1 - math.cos(angle)) * kx @ kx


class _Sprite(mg.Object):
    _type = "Sprite"  # three.js: always faces the camera

    def lower(self):
        data = super().lower()
        data["object"]["renderOrder"] = _LABEL_ORDER  # over the translucent lines and planes
        return data


class _SpriteMaterial(mg.GenericMaterial):
    _type = "SpriteMaterial"


def _draw_item(vis, it: Item) -> None:
    node = vis[f"yumi_pin/{it.path}"]
    transparent = it.opacity < 1
    material = mg.MeshBasicMaterial(color=it.color, opacity=it.opacity, transparent=transparent)
    pose = np.eye(4)
    if it.kind == "segment":
        a, b = it.points
        length = float(np.linalg.norm(b - a))
        node.set_object(mg.Cylinder(length, it.size), material)
        pose[:3, :3] = _rotation_y_to((b - a) / length)
        pose[:3, 3] = 0.5 * (a + b)
    elif it.kind == "point":
        node.set_object(mg.Sphere(it.size), material)
        pose[:3, 3] = it.points[0]
    elif it.kind == "polygon":
        n = len(it.points)
        faces = np.array([[0, k, k + 1] for k in range(1, n - 1)], dtype=np.uint32)
        material = mg.MeshBasicMaterial(
            color=it.color, opacity=it.opacity, transparent=transparent, depthWrite=not transparent
        )
        node.set_object(mg.TriangularMeshGeometry(it.points.astype(np.float64), faces), material)
    elif it.kind == "lines":
        node.set_object(
            mg.LineSegments(
                mg.PointsGeometry(it.points.T.astype(np.float32)), mg.LineBasicMaterial(color=it.color)
            )
        )
    elif it.kind == "label":
        png, aspect = label_png(it.text, it.color)
        texture = mg.ImageTexture(mg.PngImage(png))
        node.set_object(
            _Sprite(
                mg.Box([1.0, 1.0, 1.0]),
                _SpriteMaterial(map=texture, transparent=True, depthTest=False, sizeAttenuation=False),
            )
        )
        pose[:3, :3] = np.diag([it.size * aspect, it.size, 1.0])
        pose[:3, 3] = it.points[0]
    else:
        raise InputError(f"unknown item kind {it.kind!r}")
    node.set_transform(pose)


def draw(scene: Scene, vis) -> MeshcatVisualizer:
    """Draw ``scene`` into the meshcat visualizer ``vis`` (a ``meshcat.Visualizer``): the arm at
    ``scene.q`` from the URDF's primitive geometry (Pinocchio's ``MeshcatVisualizer``, root node
    ``yumi``), the items under ``/yumi_pin`` (base frame, metres; the labels where
    :func:`~yumi_pin.viz.layout.place_labels` puts them for the camera), a light background and the
    camera of :func:`~yumi_pin.viz.layout.scene_camera`. meshcat's own grid and axes are hidden:
    the scene's floor grid (``floor/grid``) lies at z = 0 of the base frame. Returns the Pinocchio
    visualizer (``.display(q)`` moves the arm)."""
    model, collision, visual = load_models(arm=scene.arm)
    viewer = MeshcatVisualizer(model, collision, visual)
    viewer.initViewer(viewer=vis)
    viewer.loadViewerModel("yumi")
    viewer.display(scene.q)
    camera = scene_camera(scene)
    for it in place_labels(scene.items, camera, text_aspect):
        _draw_item(vis, it)
    vis["/Background"].set_property("top_color", [1.0, 1.0, 1.0])
    vis["/Background"].set_property("bottom_color", [0.86, 0.88, 0.91])
    vis["/Axes"].set_property("visible", False)
    vis["/Grid"].set_property("visible", False)  # 20 m about meshcat's origin; the scene has its floor
    # meshcat 0.3.2's camera always looks at the world origin (its orbit target cannot be set),
    # so the scene is moved to put the target there.
    shift = np.eye(4)
    shift[:3, 3] = -camera.target
    vis["/meshcat"].set_transform(shift)
    # the camera sits in a frame turned by +90 deg about x: (x, z, -y) of ours
    off = camera.eye - camera.target
    vis["/Cameras/default/rotated/<object>"].set_property("position", [off[0], off[2], -off[1]])
    return viewer
