"""The docs' picture grids (tools/mixture_grid.py, tools/weather_grid.py): rendered frames laid out in
rows of three, each under its caption, saved with a palette so the PNG stays small enough for the
repository."""

from __future__ import annotations

from pathlib import Path

from PIL import Image, ImageDraw

TILE_WIDTH = 390
CAPTION = 24
COLUMNS = 3


def save_grid(tiles: list[tuple[str, Image.Image]], out: str | Path) -> None:
    """``(caption, image)`` tiles, each scaled to TILE_WIDTH (the first one's aspect), to ``out``."""
    height = round(tiles[0][1].size[1] * TILE_WIDTH / tiles[0][1].size[0])
    rows = -(-len(tiles) // COLUMNS)
    grid = Image.new("RGB", (COLUMNS * TILE_WIDTH, rows * (height + CAPTION)), "white")
    draw = ImageDraw.Draw(grid)
    for k, (caption, image) in enumerate(tiles):
        x, y = (k % COLUMNS) * TILE_WIDTH, (k // COLUMNS) * (height + CAPTION)
        draw.text((x + 8, y + 6), caption, fill="black")
        grid.paste(image.resize((TILE_WIDTH, height), Image.LANCZOS), (x, y + CAPTION))
    grid.quantize(colors=96, method=Image.Quantize.MEDIANCUT).save(out, optimize=True)
