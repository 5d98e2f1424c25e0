"""The pictures of the labels: text drawn by Pillow into a PNG (meshcat 0.3.2 cannot draw text),
on a translucent white ground and with a white halo, so that a label stays readable over the lines
behind it."""

from __future__ import annotations

import io
from functools import lru_cache

from PIL import Image, ImageDraw, ImageFont

__all__ = ["label_png", "text_aspect"]

_FONT_PX = 44  # Pillow's default font (Aileron), at this size
_HALO_PX = 5  # the white outline around the letters
_PAD_PX = 3  # clear space left and right of the outline
_HEIGHT_PX = 66  # every label's picture is this tall: ascent + descent + the halo, top and bottom


@lru_cache(maxsize=1)
def _font() -> ImageFont.FreeTypeFont:
    return ImageFont.load_default(size=_FONT_PX)


def _width_px(text: str) -> int:
    return int(_font().getlength(text)) + 2 * (_HALO_PX + _PAD_PX)


def text_aspect(text: str) -> float:
    """Width over height of the picture :func:`label_png` draws for ``text``."""
    return _width_px(text) / _HEIGHT_PX


@lru_cache(maxsize=256)
def label_png(text: str, color: int) -> tuple[bytes, float]:
    """A PNG of ``text`` in ``color`` (0xRRGGBB) with a white halo on a translucent white rounded
    rectangle, and its width over its height (:func:`text_aspect`)."""
    width = _width_px(text)
    img = Image.new("RGBA", (width, _HEIGHT_PX), (255, 255, 255, 0))
    draw = ImageDraw.Draw(img)
    draw.rounded_rectangle((0, 4, width - 1, _HEIGHT_PX - 3), radius=14, fill=(255, 255, 255, 165))
    draw.text(
        (_HALO_PX + _PAD_PX, _HALO_PX),
        text,
        font=_font(),
        fill=f"#{color:06x}",
        stroke_width=_HALO_PX,
        stroke_fill=(255, 255, 255, 215),
    )
    buf = io.BytesIO()
    img.save(buf, "PNG")
    return buf.getvalue(), width / _HEIGHT_PX
