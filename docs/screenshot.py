"""Render the README's screenshot: a gallery page, exported and photographed by headless Chromium.

Run ``.venv/bin/python docs/screenshot.py`` (needs Chromium on PATH) to rewrite
``docs/images/fig2c.png``. The tests take the same kind of screenshot in every run (kept in
``test-artifacts/``); this one is committed for the README and is not compared byte for byte
(software WebGL output differs slightly between machines).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from yumi_pin import viz

HERE = Path(__file__).resolve().parent
FIGURE = "fig2c"
OUT = HERE / "images" / f"{FIGURE}.png"


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        page = viz.write_html(viz.figure(FIGURE), Path(tmp) / f"{FIGURE}.html")
        OUT.parent.mkdir(exist_ok=True)
        viz.screenshot(page, OUT, (1100, 720))
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
