"""Meshcat scenes: the drawn geometry against the analysis, real static exports, a real browser."""

from __future__ import annotations

import base64
import math
import os
import re
import socket
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import umsgpack

from conftest import drawn_pixels
from yumi_pin import IIWA, YUMI, State, arm_angle, classify, joint_axes
from yumi_pin.redundancy import arm_angle_geometry
from yumi_pin.seed import paper_example
from yumi_pin.viz import (
    COLORS,
    FIG2,
    FIGURES,
    MeshcatServer,
    Scene,
    arm_angle_items,
    axis_items,
    axis_names,
    case_scene,
    figure,
    floor_items,
    frame_items,
    place_labels,
    pose_scene,
    relation_groups,
    scene_camera,
    screenshot,
    static_html,
    wrench_items,
    write_gallery,
    write_html,
)
from yumi_pin.viz.items import reach
from yumi_pin.viz.layout import FREE, label_box
from yumi_pin.viz.text import text_aspect

REPO = Path(__file__).resolve().parents[2]
ARTIFACTS = Path(os.environ.get("YUMI_PIN_ARTIFACTS", REPO / "test-artifacts"))


def distance_to_line(p, line) -> float:
    return float(np.linalg.norm(np.cross(np.asarray(p) - line.point, line.direction)))


def meshcat_commands(page: str) -> list[dict]:
    """The drawing commands embedded in a meshcat static export, decoded."""
    blobs = re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", page)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]


def test_axis_items_lie_on_the_joint_axes(random_poses):
    for q in random_poses(20):
        items = axis_items(q, highlight=(2, 5))
        lines = joint_axes(q)
        for i, line in enumerate(lines, start=1):
            seg = next(it for it in items if it.path == f"axes/L{i}")
            assert seg.kind == "segment"
            assert max(distance_to_line(p, line) for p in seg.points) < 1e-12
            assert np.linalg.norm(seg.points[1] - seg.points[0]) >= 0.6 - 1e-12
            label = next(it for it in items if it.path == f"axes/L{i}_label")
            assert label.text == f"L{i} (axis {YUMI.joints[i - 1].vendor_axis})"
            np.testing.assert_array_equal(label.along, seg.points)  # it may slide along its axis
            lit = i in (2, 5)
            assert (seg.color == COLORS["highlight"]) == lit and (seg.size > 0.003) == lit


def test_axes_run_long_enough_to_show_where_they_meet():
    c = classify(paper_example("A2b").q)
    (rel,) = [r for r in c.relations if r.kind == "concurrent and coplanar"]
    point = rel.points["common point"]
    items = axis_items(c.nearest, rel.axes, [point])
    lines = joint_axes(c.nearest)
    for i in rel.axes:
        a, b = next(it for it in items if it.path == f"axes/L{i}").points
        t = [(p - lines[i - 1].point) @ lines[i - 1].direction for p in (a, point, b)]
        assert t[0] < t[1] < t[2]  # the common point is on the drawn segment


def test_axis_labels_give_both_numberings_where_they_differ():
    yumi = axis_names(YUMI)
    assert yumi[2] == "L3 (axis 7)"  # the seed's joint 3 is ABB's axis 7
    assert yumi == tuple(f"L{j.number} (axis {j.vendor_axis})" for j in YUMI.joints)
    assert axis_names(IIWA) == tuple(f"L{i}" for i in range(1, 8))  # KUKA numbers them as the chain
    iiwa = pose_scene(np.radians([10, 20, 30, 40, 50, 60, 70]), arm=IIWA)
    labels = [iiwa.item(f"axes/L{i}_label").text for i in range(1, 8)]
    assert labels == list(axis_names(IIWA)) and "axis" not in " ".join(t for t, _ in iiwa.legend)
    assert "joint 3 is the maker's axis 7" in figure("fig3").legend[0][0]


@pytest.mark.parametrize("panel", list(FIG2))
def test_fig2_panels_draw_the_classifications_geometry(panel):
    scene = figure(f"fig2{panel}")
    c = scene.classification
    assert FIG2[panel] in c.cases and c.singular
    assert scene.title.startswith(f"Fig. 2({panel})")
    np.testing.assert_array_equal(scene.q, c.nearest)  # drawn where the conditions hold exactly
    lines = joint_axes(c.nearest)
    lit = {int(p.split("L")[1]) for p in scene.paths("axes/L") if "_label" not in p}
    lit = {i for i in lit if scene.item(f"axes/L{i}").color == COLORS["highlight"]}
    assert lit == {i for rel in c.relations for i in rel.axes}
    assert scene.paths("relations/")
    drawn_as = {k: g[0] for g in relation_groups(c.relations) for k in g}  # duplicates drawn once
    for k, rel in enumerate(c.relations, start=1):
        if k not in drawn_as:
            assert not (rel.points or rel.planes or rel.lines)  # only a linear complex draws nothing
            continue
        same = 1e-10 if drawn_as[k] == k else 1e-6  # m: a duplicate's lines are the drawn ones to 1e-6
        k = drawn_as[k]
        for name, p in rel.points.items():
            np.testing.assert_allclose(scene.item(f"relations/{k}/points/{name}").points[0], p, atol=1e-9)
            for i in rel.axes:  # the axes of a pencil pass through its drawn point
                if name == "common point":
                    assert distance_to_line(p, lines[i - 1]) < 1e-6
        for name, plane in rel.planes.items():
            corners = scene.item(f"relations/{k}/planes/{name}").points
            assert np.max(np.abs((corners - plane.point) @ plane.normal)) < 1e-12
        for name, ln in rel.lines.items():
            seg = scene.item(f"relations/{k}/lines/{name}").points
            assert max(distance_to_line(p, ln) for p in seg) < same  # m; transversals reach metres out
    assert len(scene.paths("lost_motion/wrench")) == 2 * len(c.lost_motion)
    text = " ".join(scene.caption)
    assert "Singular, rank 5" in text and all(cond in text for cond in c.conditions)


def test_one_regulus_is_drawn_once_and_the_legend_names_only_what_is_drawn():
    scene = figure("fig2g")  # B3b: L5 = L7, so "L1, L2, L5, L6" and "L1, L2, L6, L7" are one regulus
    c = scene.classification
    reguli = [k for k, r in enumerate(c.relations, start=1) if r.kind == "belong to a regulus"]
    assert len(reguli) == 2 and [g for g in relation_groups(c.relations) if len(g) > 1] == [tuple(reguli)]
    assert scene.paths(f"relations/{reguli[0]}/lines/T") and not scene.paths(f"relations/{reguli[1]}/")
    green, purple = (COLORS[f"relation {k}"] for k in reguli)
    colors = [col for _, col in scene.legend]
    assert green in colors and purple not in colors  # before, green was named but drawn over in purple
    (text,) = [t for t, col in scene.legend if col == green]
    assert "L1, L2, L5, L6 and L1, L2, L6, L7 belong to a regulus" in text


@pytest.mark.parametrize("name", list(FIGURES))
def test_every_legend_colour_is_drawn(name):
    scene = figure(name)
    drawn = {it.color for it in scene.items}
    for text, color in scene.legend:
        for k in color if isinstance(color, tuple) else (color,):
            assert k in drawn, f"{name}: legend {text!r} names #{k:06x}, drawn nowhere"
    assert len({col if isinstance(col, int) else col[0] for _, col in scene.legend}) == len(scene.legend)


def _box_to_segment(box, a, b) -> float:
    """Screen distance from a label's rectangle to the segment ab (both in screen units)."""
    pts = a + np.linspace(0, 1, 400)[:, None] * (b - a)
    dx = np.maximum(0, np.maximum(box[0] - pts[:, 0], pts[:, 0] - box[1]))
    dy = np.maximum(0, np.maximum(box[2] - pts[:, 1], pts[:, 1] - box[3]))
    return float(np.min(np.hypot(dx, dy)))


@pytest.mark.parametrize("name", list(FIGURES))
def test_labels_stay_on_the_page_apart_and_beside_what_they_name(name):
    scene = figure(name)
    camera = scene_camera(scene)
    region = np.array([FREE[0] * camera.aspect, FREE[1] * camera.aspect, FREE[2], FREE[3]])
    placed = [it for it in place_labels(scene.items, camera, text_aspect) if it.kind == "label"]
    assert len(placed) == len([it for it in scene.items if it.kind == "label"])
    boxes = [label_box(it, camera, text_aspect) for it in placed]
    for it, box in zip(placed, boxes, strict=True):
        assert box[0] >= region[0] - 1e-9 and box[1] <= region[1] + 1e-9, f"{it.text} off the page sideways"
        assert box[2] >= region[2] - 1e-9 and box[3] <= region[3] + 1e-9, f"{it.text} off the page"
        height = box[3] - box[2]
        original = scene.item(it.path)
        if it.along is not None:  # beside the segment it names (the part in front of the camera)
            ends, _ = camera.project(np.array(camera.clip(*it.along)))
            assert _box_to_segment(box, *ends) < height, it.text
        else:
            (p,), _ = camera.project(original.points)
            assert _box_to_segment(box, p, p) < 2.5 * height, it.text
    for i in range(len(boxes)):
        for j in range(i):
            a, b = boxes[i], boxes[j]
            apart = min(a[1], b[1]) <= max(a[0], b[0]) or min(a[3], b[3]) <= max(a[2], b[2])
            assert apart, f"{placed[i].text!r} covers {placed[j].text!r}"


def test_labels_that_were_off_the_page_or_on_each_other_are_moved():
    # the gallery's Fig. 2(g) drew L2 and T3 metres off the page and L5 on L7, Fig. 2(c) the wrench on L5
    g = figure("fig2g")
    camera = scene_camera(g)
    for path in ("axes/L2_label", "relations/2/lines/T3_label"):
        (xy,), _ = camera.project(g.item(path).points)
        assert abs(xy[0]) > FREE[1] * camera.aspect  # as given: off the page
    moved = {it.path: it for it in place_labels(g.items, camera, text_aspect)}
    for path in ("axes/L2_label", "relations/2/lines/T3_label", "axes/L5_label", "axes/L7_label"):
        assert _inside(label_box(moved[path], camera, text_aspect), camera)
    c = figure("fig2c")
    camera = scene_camera(c)
    moved = {it.path: it for it in place_labels(c.items, camera, text_aspect)}
    wrench, l5 = (
        label_box(moved[p], camera, text_aspect) for p in ("lost_motion/wrench1_label", "axes/L5_label")
    )
    assert min(wrench[1], l5[1]) <= max(wrench[0], l5[0]) or min(wrench[3], l5[3]) <= max(wrench[2], l5[2])
    again = place_labels(c.items, camera, text_aspect)  # deterministic
    assert all(np.array_equal(a.points, moved[a.path].points) for a in again)


def _inside(box, camera) -> bool:
    return bool(
        box[0] >= FREE[0] * camera.aspect
        and box[1] <= FREE[1] * camera.aspect
        and box[2] >= FREE[2]
        and box[3] <= FREE[3]
    )


def test_triads_are_the_base_and_tool0_frames(random_poses):
    for q in random_poses(10):
        state = State(q)
        items = {it.path: it for it in frame_items(state)}
        for frame, pose, length in (("base", np.eye(4), 0.12), ("tool0", state.pose("tool0"), 0.06)):
            for k, axis in enumerate("xyz"):
                seg = items[f"frames/{frame}/{axis}"]
                np.testing.assert_allclose(seg.points[0], pose[:3, 3], atol=1e-12)
                np.testing.assert_allclose(seg.points[1] - seg.points[0], length * pose[:3, k], atol=1e-12)
                assert seg.color == COLORS[axis]
            assert items[f"frames/{frame}_label"].text == frame
    assert (COLORS["x"], COLORS["y"], COLORS["z"]) in [col for _, col in figure("fig2a").legend]


@pytest.mark.parametrize("arm", [YUMI, IIWA])
def test_the_floor_grid_lies_at_z0_of_the_base_and_covers_the_reach(arm):
    (grid,) = floor_items(arm)
    pts = grid.points
    assert grid.kind == "lines" and grid.color == COLORS["floor"] and len(pts) % 2 == 0
    assert np.all(pts[:, 2] == 0.0)  # the base frame's z = 0
    half = np.max(np.abs(pts[:, :2]))
    assert reach(arm) <= half < reach(arm) + 0.1 + 1e-9  # reach rounded up to the 0.1 m spacing
    xs = np.unique(np.round(pts[0::2][pts[0::2, 1] == -half][:, 0], 9))  # the lines along y
    np.testing.assert_allclose(np.diff(xs), 0.1, atol=1e-12)
    assert reach(YUMI) == pytest.approx(sum(math.hypot(r.a, r.d) for r in YUMI.dh))
    with pytest.raises(ValueError, match="spacing must be a positive number of metres"):
        floor_items(arm, spacing=0)
    with pytest.raises(ValueError, match="length must be a positive number of metres"):
        frame_items(np.zeros(7), length=-0.1, arm=arm)


def test_regulus_transversals_are_drawn_and_meet_the_axes():
    scene = figure("fig2g")  # B3b: L1, L2, L5, L6 belong to a regulus
    c = scene.classification
    lines = joint_axes(c.nearest)
    k, rel = next((k, r) for k, r in enumerate(c.relations, start=1) if r.kind == "belong to a regulus")
    for name in ("T1", "T2", "T3"):
        a, b = scene.item(f"relations/{k}/lines/{name}").points
        d = (b - a) / np.linalg.norm(b - a)
        for i in rel.axes:  # the drawn transversal meets every line of the regulus
            m = np.cross(a, d)
            ln = lines[i - 1]
            assert abs(d @ ln.moment + ln.direction @ m) < 1e-6


@pytest.mark.parametrize("convention", ["abb", "seed"])
def test_the_drawn_arc_measures_the_arm_angle(random_poses, convention):
    for q in random_poses(15):
        g = arm_angle_geometry(q)
        items = {it.path: it for it in arm_angle_items(q, (convention,))}
        arc = items[f"arm_angle/{convention}/angle"].points
        centre, first, last = arc[0], arc[1] - arc[0], arc[-1] - arc[0]
        psi = arm_angle(q, convention)
        if convention == "abb":  # turned about SW from the reference-plane normal
            e = g.e_sw
            drawn = math.atan2(np.cross(first, last) @ e, first @ last)
            assert drawn == pytest.approx(psi, abs=1e-9)
        else:  # the angle between the reference-plane normal and h4
            drawn = math.acos(np.clip(first @ last / (np.linalg.norm(first) * np.linalg.norm(last)), -1, 1))
            assert drawn == pytest.approx(abs(psi), abs=1e-7)
            assert math.acos(np.clip(_unit(last) @ g.h4, -1, 1)) < 1e-7
        np.testing.assert_allclose(centre, 0.5 * (g.shoulder + g.wcp), atol=1e-15)
        plane = items["arm_angle/reference_plane"].points
        normal = np.cross(plane[1] - plane[0], plane[3] - plane[0])
        normal /= np.linalg.norm(normal)
        for v in (g.reference, g.e_sw):  # the reference plane contains e_r and SW
            assert abs(v @ normal) < 1e-12
        np.testing.assert_allclose(items["arm_angle/S"].points[0], g.shoulder)
        np.testing.assert_allclose(items["arm_angle/W"].points[0], g.wcp)


def _unit(v):
    return v / np.linalg.norm(v)


def test_arm_angle_items_reject_an_unknown_convention():
    with pytest.raises(ValueError, match="convention"):
        arm_angle_items(np.zeros(7), ("robotstudio",))


def test_wrench_items_lie_on_the_lost_wrench_axes():
    c = classify(paper_example("C").q)
    near = np.array([0.1, 0.2, 0.3])
    items = {it.path: it for it in wrench_items(c.lost_motion, near)}
    for k, w in enumerate(c.lost_motion, start=1):
        a, b = items[f"lost_motion/wrench{k}"].points
        if w.axis is None:
            np.testing.assert_allclose(_unit(b - a), _unit(w.moment), atol=1e-12)
        else:
            assert max(distance_to_line(p, w.axis) for p in (a, b)) < 1e-12
            assert (
                f"pitch {round(w.pitch * 1000, 1) + 0.0:.1f} mm" in items[f"lost_motion/wrench{k}_label"].text
            )


def test_regular_pose_scene_and_the_unlisted_pose():
    scene = pose_scene(paper_example("Fig4").q)
    assert not scene.classification.singular and not scene.paths("relations/")
    assert "Regular (rank 6)" in scene.caption[-1]
    unlisted = figure("unlisted")
    assert unlisted.classification.singular and not unlisted.classification.listed
    assert "none of the seed's cases" in " ".join(unlisted.caption)
    assert len([p for p in unlisted.paths("axes/L") if "label" not in p]) == 7


def test_case_scene_and_figure_errors():
    assert case_scene("a2b").title == "Case A2b"
    fig4 = case_scene("Fig4")  # the seed's Fig. 4, with ABB's arm angle
    assert (
        fig4.title.startswith("Fig. 4") and fig4.paths("arm_angle/abb/") and not fig4.paths("arm_angle/seed/")
    )
    with pytest.raises(ValueError, match="no example pose"):
        case_scene("A9z")
    with pytest.raises(ValueError, match="no figure"):
        figure("fig7")


@pytest.fixture(scope="module")
def b3b_page() -> str:
    return static_html(figure("fig2g"))


def test_static_html_is_a_self_contained_meshcat_export(b3b_page):
    page = b3b_page
    assert "<title>Fig. 2(g): case B3b</title>" in page and "MeshCat.Viewer" in page
    assert not re.search(r"""<(script|link|img)[^>]+(src|href)=["']?https?:""", page)  # nothing fetched
    paths = {cmd["path"] for cmd in meshcat_commands(page)}
    scene = figure("fig2g")
    for it in scene.items:
        assert f"/meshcat/yumi_pin/{it.path}" in paths
    visuals = [p for p in paths if p.startswith("/meshcat/yumi/visuals/")]
    assert len(visuals) >= 7  # the arm from the URDF's primitives
    assert "/Cameras/default/rotated/<object>" in paths
    assert "L1, L2, L5, L6 and L1, L2, L6, L7 belong to a regulus" in page  # the caption overlay
    hidden = {
        c["path"]
        for c in meshcat_commands(page)
        if c["type"] == "set_property" and c["property"] == "visible"
    }
    assert "/Grid" in hidden and "/meshcat/yumi_pin/floor/grid" in paths  # meshcat's grid off, ours on


def test_arrays_sent_to_meshcat_are_float(b3b_page):
    # meshcat 0.3.2 mis-draws int64 geometry: every packed array must be float32/float64 or an index
    for cmd in meshcat_commands(b3b_page):
        if cmd["type"] != "set_object":
            continue
        for geom in cmd["object"].get("geometries", []):
            attrs = geom.get("data", {}).get("attributes", {})
            for attr in attrs.values():
                assert attr["type"] == "Float32Array"


def test_server_stops_and_frees_its_ports():
    with MeshcatServer() as server:
        port = int(server.web_url.rsplit(":", 1)[1].split("/")[0])
        vis = server.visualizer()
        vis["probe"].set_transform(np.eye(4))  # a round trip through the server
    assert not server._thread.is_alive()
    with socket.socket() as s:  # the web port is free again
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        s.bind(("127.0.0.1", port))


def test_gallery_writes_every_figure_and_an_index(tmp_path):
    written = write_gallery(tmp_path / "gallery", thumbnails=False)
    assert [p.name for p in written] == [f"{n}.html" for n in FIGURES] + ["index.html"]
    index = written[-1].read_text(encoding="utf-8")
    for name in FIGURES:
        assert f'href="{name}.html"' in index
    for p in written[:-1]:
        page = p.read_text(encoding="utf-8")
        assert "MeshCat.Viewer" in page and 'id="yumi-pin-caption"' in page
    assert "Fig. 3: the arm angle" in (tmp_path / "gallery" / "fig3.html").read_text(encoding="utf-8")
    with pytest.raises(ValueError, match="no figure"):
        write_gallery(tmp_path / "other", ["fig2a", "fig5"])
    assert not (tmp_path / "other").exists()


# ---- a real browser -----------------------------------------------------------------------------


def test_a_browser_draws_the_exported_page(chromium, b3b_page, tmp_path):
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page = tmp_path / "fig2g.html"
    page.write_text(b3b_page, encoding="utf-8")
    shot = screenshot(page, ARTIFACTS / "fig2g.png", (1000, 700))
    # the baseline, in the same run: the same page with the viewer never started (a blank canvas)
    blank = tmp_path / "blank.html"
    blank.write_text(b3b_page.replace("new MeshCat.Viewer(", "(function(){})(", 1), encoding="utf-8")
    blank_shot = screenshot(blank, ARTIFACTS / "blank.png", (1000, 700))
    lit, other = drawn_pixels(shot)
    blank_lit, blank_other = drawn_pixels(blank_shot)
    assert blank_lit == 0 and blank_other < 100  # the check can tell a blank page
    assert lit > 500, f"no highlighted axes drawn ({lit} red pixels); see {shot}"
    assert other > 5000, f"canvas looks blank ({other} drawn pixels); see {shot}"


def test_write_html_then_browser_for_an_arbitrary_pose(chromium, tmp_path):
    q = np.radians([30, 0, 100.28, 71.62, 10.92, 52.33, 30])  # A2b as printed
    scene = pose_scene(q, conventions=("abb",))
    assert isinstance(scene, Scene) and scene.paths("arm_angle/abb/")
    page = write_html(scene, tmp_path / "a2b.html")
    lit, other = drawn_pixels(screenshot(page, ARTIFACTS / "a2b.png", (900, 600)))
    assert lit > 200 and other > 3000


def test_gallery_thumbnails_are_pictures_of_the_pages(chromium, tmp_path):
    written = write_gallery(tmp_path, ["fig2c"])  # by default, when Chromium is on PATH
    assert [p.relative_to(tmp_path).as_posix() for p in written] == [
        "fig2c.html",
        "thumbs/fig2c.png",
        "index.html",
    ]
    assert '<img src="thumbs/fig2c.png"' in written[-1].read_text(encoding="utf-8")
    lit, other = drawn_pixels(written[1])
    assert lit > 500 and other > 5000


def floor_pixels(png: Path) -> np.ndarray:
    """A boolean mask of the screenshot's pixels that show the floor grid: colours between the page's
    background (meshcat's gradient as :func:`yumi_pin.viz.draw` sets it: white at the top row to
    (0.86, 0.88, 0.91) at the bottom) and ``COLORS["floor"]``, at least 30 % of the way (the grid's
    1-pixel lines are antialiased: a line between two rows lights both, each partly). Left of
    x = 400 (the caption, whose legend has a swatch of that colour) and the top 30 rows (meshcat's
    controls bar) are left out."""
    from PIL import Image

    img = np.asarray(Image.open(png).convert("RGB")).astype(float)
    rows = np.arange(img.shape[0])[:, None, None] / (img.shape[0] - 1)
    top, bottom = np.array([255.0, 255.0, 255.0]), 255.0 * np.array([0.86, 0.88, 0.91])
    background = top + rows * (bottom - top)  # (h, 1, 3)
    floor = np.array([(COLORS["floor"] >> s) & 255 for s in (16, 8, 0)], dtype=float)
    d = floor - background
    alpha = np.sum((img - background) * d, axis=-1) / np.sum(d * d, axis=-1)
    residual = np.linalg.norm(img - background - alpha[..., None] * d, axis=-1)
    mask = (alpha >= 0.3) & (alpha <= 1.1) & (residual <= 6.0)
    mask[:, :400] = False
    mask[:30] = False
    return mask


def test_the_floor_is_drawn_below_the_base_and_not_above_the_shoulder(chromium):
    """The zero pose seen from the side (looking along +y, level with the middle of the arm): pixels
    of the floor grid's colour lie below the base's origin on the page and none above the shoulder.
    meshcat's own grid, which the scenes used to show, fails this: its 0.5 m squares put no line
    between the camera and the base; a floor lifted above the shoulder (z = 0.45 m) fails it too."""
    size = (1100, 720)
    scene = replace(pose_scene(np.zeros(7)), view=(0.0, -1.0, 0.0))
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page = write_html(scene, ARTIFACTS / "floor-side.html")
    shot = screenshot(page, ARTIFACTS / "floor-side.png", size)
    grid = floor_pixels(shot)
    camera = scene_camera(scene, aspect=size[0] / size[1])
    shoulder = arm_angle_geometry(np.zeros(7)).shoulder  # S: on joint axis 1, 0.306 m up
    (_, base_row), (_, shoulder_row) = camera.pixel([np.zeros(3), shoulder], size)
    assert shoulder_row < base_row - 100  # the page shows the arm upright
    rows = np.nonzero(grid)[0]
    assert np.sum(rows > base_row + 2) > 1000, f"no floor below the base (row {base_row:.0f}); see {shot}"
    above = np.sum(rows < shoulder_row)
    assert above == 0, f"{above} floor pixels above the shoulder (row {shoulder_row:.0f}); see {shot}"
    # the grid's lines run across the page below the base, not a stray patch
    assert np.sum(grid[int(base_row) + 10 :].any(axis=0)) > 600


_WITHOUT = """
import sys
sys.modules[BLOCKED] = None  # as if not installed: importing it raises ImportError
import yumi_pin
from yumi_pin.cli.app import main
assert yumi_pin.classify([0.1] * 7).rank == 6
assert not [m for m, v in sys.modules.items() if v is not None and m.split('.')[0] in ('meshcat', 'PIL')]
try:
    import yumi_pin.viz
except ImportError as exc:
    print('import:', exc)
else:
    raise SystemExit('yumi_pin.viz imported without ' + BLOCKED)
print('show:', main(['show', 'A2a', '--html', HTML]))
print('gallery:', main(['gallery', '--out', OUT]))
"""


def test_viz_needs_its_extra_and_says_so(tmp_path):
    """Without meshcat or Pillow (blocked in a child interpreter): ``import yumi_pin`` works and loads
    neither, ``import yumi_pin.viz`` is an ImportError naming the extra, and the drawing commands
    say so in one line and exit 2."""
    html, out = tmp_path / "a.html", tmp_path / "g"
    for blocked, name in (("meshcat", "meshcat"), ("PIL", "Pillow")):
        code = f"BLOCKED, HTML, OUT = {blocked!r}, {str(html)!r}, {str(out)!r}\n" + _WITHOUT
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        needs = f"needs {name}, not installed here: pip install 'yumi-pin[viz]'"
        assert f"import: yumi_pin.viz {needs}" in done.stdout
        assert "show: 2" in done.stdout and "gallery: 2" in done.stdout
        assert done.stderr.strip().splitlines() == [
            f"yumi-pin {cmd}: error: drawing {needs}" for cmd in ("show", "gallery")
        ]
        assert not html.exists() and not out.exists()


def test_import_yumi_pin_loads_neither_meshcat_nor_pillow():
    code = (
        "import sys, yumi_pin, yumi_pin.cli.app\n"
        "print(sorted({m.split('.')[0] for m in sys.modules} & {'meshcat', 'PIL'}))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "[]", done.stdout + done.stderr
