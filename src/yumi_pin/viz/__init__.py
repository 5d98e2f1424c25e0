"""Meshcat scenes of the arm: joint axis lines, the geometry of singular poses, the arm angle.

A scene is described first, as data (:mod:`yumi_pin.viz.scene`): a :class:`Scene` holds the pose to
draw and a tuple of :class:`Item` (segments, points, flat polygons, 1-pixel lines and text labels,
in the base frame F0, metres), built by pure functions from the analysis (:mod:`yumi_pin.viz.items`:
:func:`axis_items`, :func:`relation_items`, :func:`arm_angle_items`, :func:`wrench_items`, and
:func:`frame_items` and :func:`floor_items` for the base and tool0 triads and the floor grid at
z = 0; :mod:`yumi_pin.viz.figures`: :func:`pose_scene`, :func:`case_scene` and :func:`figure` put
them together). :mod:`yumi_pin.viz.layout` aims the camera (:func:`scene_camera`) and keeps the
labels on the page and apart (:func:`place_labels`). :func:`draw` (:mod:`yumi_pin.viz.drawing`)
then puts the arm (the URDF's primitive geometry, through Pinocchio's ``MeshcatVisualizer``) and
the items into a meshcat visualizer;
:mod:`yumi_pin.viz.server` runs meshcat's server in this process, bound to 127.0.0.1;
:func:`static_html` and :func:`write_gallery` (:mod:`yumi_pin.viz.export`) export self-contained
HTML pages (meshcat's static export: no server is left running and the page needs no network);
:func:`screenshot` (:mod:`yumi_pin.viz.browser`) photographs a page with headless Chromium.

Items are in the base frame F0, under meshcat's ``/meshcat`` node; :func:`draw` shifts that node
so that the camera's target is at meshcat's origin, and hides meshcat's own grid. The gallery's
figures follow the seed: Fig. 2 (a)-(i) (:data:`FIG2`), Fig. 3 (the arm angle), Fig. 4 (ABB's
kinematic limitation), and one singular pose the seed does not list.

``import yumi_pin.viz`` loads meshcat and Pillow (the ``yumi-pin[viz]`` extra) and raises an
ImportError saying so when either is missing; ``import yumi_pin`` loads neither.
"""

from __future__ import annotations

from yumi_pin.viz import _requires  # noqa: F401 -- first: meshcat and Pillow, or a clear ImportError
from yumi_pin.viz.browser import CHROMIUM_FLAGS, find_chromium, screenshot
from yumi_pin.viz.drawing import draw
from yumi_pin.viz.export import notebook_view, static_html, write_gallery, write_html
from yumi_pin.viz.figures import FIG2, FIG3_POSE_DEG, FIGURES, case_scene, figure, pose_scene
from yumi_pin.viz.items import (
    arm_angle_items,
    axis_items,
    axis_names,
    floor_items,
    frame_items,
    relation_groups,
    relation_items,
    wrench_items,
)
from yumi_pin.viz.layout import Camera, place_labels, scene_camera
from yumi_pin.viz.scene import COLORS, Item, Scene
from yumi_pin.viz.server import MeshcatServer

__all__ = [
    "CHROMIUM_FLAGS",
    "COLORS",
    "FIG2",
    "FIG3_POSE_DEG",
    "FIGURES",
    "Camera",
    "Item",
    "MeshcatServer",
    "Scene",
    "arm_angle_items",
    "axis_items",
    "axis_names",
    "case_scene",
    "draw",
    "figure",
    "find_chromium",
    "floor_items",
    "frame_items",
    "notebook_view",
    "place_labels",
    "pose_scene",
    "relation_groups",
    "relation_items",
    "scene_camera",
    "screenshot",
    "static_html",
    "wrench_items",
    "write_gallery",
    "write_html",
]
