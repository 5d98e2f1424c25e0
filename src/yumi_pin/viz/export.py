"""Scenes as self-contained HTML pages (meshcat's static export with a caption), the gallery, and a
notebook view. A meshcat server runs in this process while a page is exported, and is stopped."""

from __future__ import annotations

import html
import warnings
from collections.abc import Iterable
from pathlib import Path

from yumi_pin.errors import InputError, ToolError
from yumi_pin.files import output_file, output_folder, write_text
from yumi_pin.viz.browser import find_chromium, screenshot
from yumi_pin.viz.drawing import draw
from yumi_pin.viz.figures import FIGURES
from yumi_pin.viz.scene import Scene
from yumi_pin.viz.server import MeshcatServer

__all__ = ["colors_of", "notebook_view", "static_html", "write_gallery", "write_html"]

_OVERLAY_CSS = """
#yumi-pin-caption { position: absolute; top: 10px; left: 10px; max-width: 330px; padding: 8px 12px;
  background: rgba(255, 255, 255, 0.85); border-radius: 6px; font: 12px/1.35 sans-serif; color: #222;
  box-shadow: 0 1px 4px rgba(0, 0, 0, 0.2); }
#yumi-pin-caption h1 { font-size: 15px; margin: 0 0 5px 0; }
#yumi-pin-caption p { margin: 4px 0; }
#yumi-pin-caption ul { margin: 6px 0 0 0; padding-left: 0; list-style: none; }
#yumi-pin-caption li span { display: inline-block; width: 12px; height: 12px; margin-right: 6px;
  vertical-align: -1px; border-radius: 2px; }
#yumi-pin-caption li span + span { margin-left: -4px; }
"""


def colors_of(entry_color: int | tuple[int, ...]) -> tuple[int, ...]:
    """The colours (0xRRGGBB) of a legend entry: one, or a tuple of them."""
    return entry_color if isinstance(entry_color, tuple) else (entry_color,)


def _overlay(scene: Scene) -> str:
    paras = "".join(f"<p>{html.escape(p)}</p>" for p in scene.caption)
    legend = "".join(
        "<li>"
        + "".join(f'<span style="background:#{c:06x}"></span>' for c in colors_of(color))
        + f"{html.escape(text)}</li>"
        for text, color in scene.legend
    )
    return (
        f"<style>{_OVERLAY_CSS}</style>"
        f'<div id="yumi-pin-caption"><h1>{html.escape(scene.title)}</h1>{paras}<ul>{legend}</ul></div>'
    )


def _export(scene: Scene, server: MeshcatServer) -> str:
    vis = server.visualizer()
    vis.delete()
    draw(scene, vis)
    page = vis.static_html()
    page = page.replace("<title>MeshCat</title>", f"<title>{html.escape(scene.title)}</title>", 1)
    return page.replace("</body>", _overlay(scene) + "</body>", 1)


def static_html(scene: Scene) -> str:
    """One self-contained HTML page of ``scene`` (meshcat's static export, with the caption and
    legend as an overlay). A meshcat server runs in this process while it exports, and is stopped;
    viewing the page needs no server and no network."""
    with MeshcatServer() as server:
        return _export(scene, server)


def write_html(scene: Scene, path: str | Path) -> Path:
    """Write :func:`static_html` of ``scene`` to ``path``; returns the path. ``ValueError`` naming
    the problem for a path that cannot be written (:func:`yumi_pin.files.output_file`)."""
    output_file(path, "HTML")  # before the page is made
    path = write_text(path, static_html(scene), "HTML")
    return path


def write_gallery(
    out: str | Path, names: Iterable[str] | None = None, thumbnails: bool | None = None
) -> list[Path]:
    """Write one static page per figure (:data:`FIGURES`, or ``names``) and an ``index.html`` into
    the folder ``out`` (created if missing). Headless Chromium photographs each page into
    ``out/thumbs/NAME.png`` (1000 x 640 pixels) for the index: with ``thumbnails=None`` (the
    default) when Chromium is on PATH, with ``True`` always (RuntimeError without Chromium), with
    ``False`` never. Returns the paths written, the index last."""
    out = output_folder(out, "gallery folder")
    chosen = list(FIGURES) if names is None else list(dict.fromkeys(n.lower() for n in names))
    for n in chosen:
        if n not in FIGURES:
            raise InputError(f"no figure {n!r}; the figures are: {', '.join(FIGURES)}")
    if thumbnails is None:
        thumbnails = find_chromium() is not None
    elif thumbnails and find_chromium() is None:
        raise ToolError("thumbnails need Chromium on PATH (on Debian: apt-get install chromium)")
    out.mkdir(parents=True, exist_ok=True)
    written, entries = [], []
    with MeshcatServer() as server:
        for name in chosen:
            scene = FIGURES[name]()
            path = out / f"{name}.html"
            path.write_text(_export(scene, server), encoding="utf-8")
            written.append(path)
            image = ""
            if thumbnails:
                (out / "thumbs").mkdir(exist_ok=True)
                thumb = screenshot(path, out / "thumbs" / f"{name}.png", (1000, 640))
                written.append(thumb)
                image = f'<a href="{path.name}"><img src="thumbs/{thumb.name}" alt="" width="500"></a>'
            entries.append(
                f'<li><a href="{path.name}">{html.escape(scene.title)}</a>'
                f"<p>{html.escape(' '.join(scene.caption))}</p>{image}</li>"
            )
    index = out / "index.html"
    index.write_text(
        "<!DOCTYPE html>\n<html><head><meta charset=utf-8><title>yumi-pin gallery</title>"
        "<style>body{font:15px/1.45 sans-serif;max-width:900px;margin:2em auto;padding:0 1em;color:#222}"
        "li{margin-bottom:1.1em}li p{margin:.2em 0;color:#444}img{border:1px solid #ccc}</style>"
        "</head><body>"
        "<h1>yumi-pin gallery: the figures of <i>Singularities of ABB's YuMi 7-DOF robot arm</i></h1>"
        "<p>Each page is a self-contained 3-D scene (meshcat; drag to turn, scroll to zoom), drawn "
        "from the yumi-pin model and its classification, not copied from the paper.</p>"
        f"<ul>{''.join(entries)}</ul></body></html>\n",
        encoding="utf-8",
    )
    written.append(index)
    return written


def notebook_view(scene: Scene, height: int = 480):
    """The scene as an ``IPython.display.HTML`` iframe (static export), for a notebook cell."""
    from IPython.display import HTML

    page = static_html(scene).replace("&", "&amp;").replace('"', "&quot;")
    with warnings.catch_warnings():  # IPython suggests IFrame, which cannot take a page inline
        warnings.filterwarnings("ignore", "Consider using IPython.display.IFrame", UserWarning)
        return HTML(
            f'<iframe srcdoc="{page}" style="width: 100%; height: {height}px; border: none"></iframe>'
        )
