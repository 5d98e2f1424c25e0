"""Screenshots with a real browser: headless Chromium, with the flags this machine needs."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from yumi_pin.errors import ToolError

__all__ = ["CHROMIUM_FLAGS", "find_chromium", "screenshot"]


CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)


def find_chromium() -> str | None:
    """The path of a Chromium (or Chrome) executable on PATH, or None."""
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        found = shutil.which(name)
        if found:
            return found
    return None


def screenshot(
    page: str | Path, png: str | Path, size: tuple[int, int] = (1000, 700), timeout: float = 120
) -> Path:
    """Open ``page`` (an HTML file, or an ``http://`` URL such as a meshcat server's) in headless
    Chromium (software WebGL) and save a PNG of ``size`` (width, height in pixels) to ``png``.
    Raises RuntimeError when no Chromium is found or it fails."""
    exe = find_chromium()
    if exe is None:
        raise ToolError("no Chromium found on PATH (on Debian: apt-get install chromium)")
    png = Path(png).resolve()
    url = page if str(page).startswith(("http://", "https://")) else Path(page).resolve().as_uri()
    with tempfile.TemporaryDirectory(prefix="yumi-pin-chromium-") as profile:
        cmd = [
            exe,
            *CHROMIUM_FLAGS,
            f"--user-data-dir={profile}",
            f"--window-size={size[0]},{size[1]}",
            "--virtual-time-budget=8000",
            f"--screenshot={png}",
            str(url),
        ]
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
        except subprocess.TimeoutExpired:
            raise ToolError(f"chromium took longer than {timeout:g} s to photograph {url}") from None
    if done.returncode != 0 or not png.exists():
        raise ToolError(f"chromium failed (exit {done.returncode}): {done.stderr.strip()[-500:]}")
    return png
