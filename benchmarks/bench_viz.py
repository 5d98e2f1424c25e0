"""Cost of a scene and of its static page, against the bare meshcat export of the arm.

Run: ``.venv/bin/python benchmarks/bench_viz.py`` (writes ``benchmarks/results/viz.json``).
In the same run it times:

- describing a Fig. 2 scene (``case_scene``, the classification included) against ``classify``
  alone;
- drawing and exporting one page (``viz.static_html``) against Pinocchio's ``MeshcatVisualizer``
  drawing the bare arm into the same kind of in-process server and exporting it.
"""

from __future__ import annotations

import json
import platform
from pathlib import Path

import meshcat
import pinocchio as pin
from bench_model import best_of  # the same timing loop as the model benchmark
from pinocchio.visualize import MeshcatVisualizer

import yumi_pin
import yumi_pin.kinematics
import yumi_pin.seed
from yumi_pin import viz

RESULTS = Path(__file__).parent / "results" / "viz.json"


def bare_export(q) -> str:
    with viz.MeshcatServer() as server:
        vis = server.visualizer()
        viewer = MeshcatVisualizer(*yumi_pin.kinematics.load_models())
        viewer.initViewer(viewer=vis)
        viewer.loadViewerModel("yumi")
        viewer.display(q)
        return vis.static_html()


def main() -> None:
    cases = list(viz.FIG2.values())
    scenes = [viz.case_scene(c) for c in cases]
    rows = []
    timings = {
        "case_scene vs classify": (
            lambda c: viz.case_scene(c),
            lambda c: yumi_pin.classify(yumi_pin.seed.paper_example(c).q),
            cases,
        ),
        "static_html vs bare meshcat export": (viz.static_html, lambda s: bare_export(s.q), scenes),
    }
    for name, (ours, baseline, sample) in timings.items():
        ours_ms, base_ms = best_of(ours, sample) * 1e3, best_of(baseline, sample) * 1e3
        rows.append({"function": name, "items": len(sample), "ms": ours_ms, "baseline_ms": base_ms})
        print(f"{name:<40} {ours_ms:8.1f} ms   baseline {base_ms:8.1f} ms   x{ours_ms / base_ms:5.2f}")
    pages = [len(viz.static_html(s).encode()) / 1e6 for s in scenes[:3]]
    print(f"page size: {min(pages):.2f}-{max(pages):.2f} MB")
    RESULTS.parent.mkdir(exist_ok=True)
    meta = {
        "machine": platform.platform(),
        "python": platform.python_version(),
        "pinocchio": pin.__version__,
        "meshcat": getattr(meshcat, "__version__", "0.3.2"),
    }
    RESULTS.write_text(json.dumps({**meta, "results": rows, "page_mb": pages}, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
