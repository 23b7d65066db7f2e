"""A user's own map: map_server's YAML + PGM/PNG, read and written, and made into a world.

A SLAM map (slam_toolbox, cartographer, `map_saver_cli`) comes as a YAML file (`image`,
`resolution`, `origin`, `negate`, `occupied_thresh`, `free_thresh`, `mode`) beside an
image. Loading follows map_server (trinary and scale modes: a pixel's occupancy is
(255 - value) / 255, or value / 255 with `negate`; above `occupied_thresh` occupied (100),
below `free_thresh` free (0), between unknown (-1); raw mode takes the values as they
are). `world_from_map` extrudes the occupied cells into boxes, merged into rectangles
(runs along each row, stacked over rows of the same run), so the simulator has walls where
the map has them and the map keeps its own frame (`arena.center`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from hybridnav.world.occupancy import Grid

OCCUPIED, FREE, UNKNOWN = 100, 0, -1
MODES = ("trinary", "scale", "raw")


class MapError(ValueError):
    """A map file that cannot be used; the message names the file and the key."""

    def __init__(self, path: str | Path, key: str, message: str) -> None:
        super().__init__(f"{path}: {key}: {message}")


@dataclass(frozen=True)
class MapFile:
    grid: Grid  # int8: 100 occupied, 0 free, -1 unknown (raw: the image's values)
    path: Path


def _number(meta: dict, key: str, path: Path, default: float | None = None) -> float:
    value = meta.get(key, default)
    if value is None:
        raise MapError(path, key, "missing")
    try:
        out = float(value)
    except (TypeError, ValueError):
        raise MapError(path, key, f"expected a number, got {value!r}") from None
    if not np.isfinite(out):
        raise MapError(path, key, f"expected a finite number, got {value!r}")
    return out


def load_map(path: str | Path) -> MapFile:
    """Read a map_server YAML and its image (PGM or PNG, with Pillow)."""
    from PIL import Image

    path = Path(path)
    try:
        meta = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise MapError(path, "<file>", f"cannot read: {exc.strerror or exc}") from None
    except yaml.YAMLError as exc:
        raise MapError(path, "<yaml>", f"not valid YAML: {exc}") from None
    if not isinstance(meta, dict):
        raise MapError(path, "<top level>", "expected a mapping (image, resolution, origin, ...)")
    if "image" not in meta:
        raise MapError(path, "image", "missing")
    resolution = _number(meta, "resolution", path)
    if resolution <= 0:
        raise MapError(path, "resolution", f"must be positive, got {resolution}")
    origin = meta.get("origin")
    if not (isinstance(origin, list) and len(origin) in (2, 3)):
        raise MapError(path, "origin", f"expected [x, y, yaw], got {origin!r}")
    ox, oy = (_number({"v": v}, "v", path) for v in origin[:2])
    if len(origin) == 3 and float(origin[2]) != 0.0:
        raise MapError(path, "origin", "a rotated map (yaw != 0) is not supported")
    mode = str(meta.get("mode", "trinary"))
    if mode not in MODES:
        raise MapError(path, "mode", f"expected one of {MODES}, got {mode!r}")
    negate = int(_number(meta, "negate", path, 0))
    occupied = _number(meta, "occupied_thresh", path, 0.65)
    free = _number(meta, "free_thresh", path, 0.25)
    if not 0 <= free <= occupied <= 1:
        raise MapError(path, "free_thresh", f"need 0 <= free_thresh ({free}) <= "
                       f"occupied_thresh ({occupied}) <= 1")  # fmt: skip
    image = path.parent / str(meta["image"])
    try:
        with Image.open(image) as im:
            pixels = np.asarray(im.convert("L"), np.float64)
    except (OSError, ValueError) as exc:
        raise MapError(path, "image", f"cannot read {image}: {exc}") from None
    pixels = pixels[::-1]  # the image's first row is the map's top (largest y)
    if mode == "raw":
        data = pixels.astype(np.int16).clip(-1, 100).astype(np.int8)
    else:
        p = pixels / 255.0 if negate else (255.0 - pixels) / 255.0
        data = np.full(p.shape, UNKNOWN, np.int8)
        data[p > occupied] = OCCUPIED
        data[p < free] = FREE
        if mode == "scale":  # between the thresholds: the occupancy, 0..100
            between = (p >= free) & (p <= occupied)
            data[between] = np.round(99 * (p[between] - free) / (occupied - free)).astype(np.int8)
    return MapFile(Grid(data, resolution, (ox, oy)), path)


def save_map(grid: Grid, path: str | Path) -> Path:
    """Write `grid` as map_saver does: a trinary PGM (occupied 0, free 254, unknown 205)
    beside a YAML of the same stem, with free_thresh 0.196 (ROS 1 map_saver's), under which
    205 reads back as unknown (at 0.25 map_server would read it as free). Returns the
    YAML's path."""
    from PIL import Image

    path = Path(path)
    pixels = np.full(grid.data.shape, 205, np.uint8)
    pixels[grid.data == FREE] = 254
    pixels[grid.data >= 65] = 0  # occupied_thresh 0.65 of map_saver
    pixels[(grid.data > FREE) & (grid.data < 65)] = 205
    image = path.with_suffix(".pgm")
    Image.fromarray(pixels[::-1]).save(image)
    meta = {"image": image.name, "mode": "trinary", "resolution": grid.resolution,
            "origin": [float(grid.origin[0]), float(grid.origin[1]), 0.0], "negate": 0,
            "occupied_thresh": 0.65, "free_thresh": 0.196}  # fmt: skip
    path.write_text(yaml.safe_dump(meta, sort_keys=False))
    return path


def occupied_rectangles(occupied: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Cover the True cells exactly with rectangles (row0, row1, col0, col1), end
    exclusive: each row's runs, extended down over the rows below with the same run."""
    rects: list[tuple[int, int, int, int]] = []
    open_runs: dict[tuple[int, int], int] = {}  # (col0, col1) -> first row
    rows = len(occupied)
    for r in range(rows + 1):
        runs: set[tuple[int, int]] = set()
        if r < rows:
            line = np.concatenate([[False], occupied[r], [False]]).astype(np.int8)
            edges = np.flatnonzero(np.diff(line))
            runs = {(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)}
        for run in list(open_runs):
            if run not in runs:
                rects.append((open_runs.pop(run), r, *run))
        for run in runs:
            open_runs.setdefault(run, r)
    return rects


def world_from_map(grid: Grid, name: str, height: float = 0.5) -> dict:
    """A `hybridnav-world/1` document for the map: its extent as the arena (in the map's
    own frame), each merged rectangle of occupied cells a box, spawns anywhere free."""
    res, (ox, oy) = grid.resolution, grid.origin
    w, h = grid.width * res, grid.height * res
    boxes = [
        {"id": f"m{k}", "type": "box",
         "center": [round(ox + (c0 + c1) * res / 2, 6), round(oy + (r0 + r1) * res / 2, 6)],
         "size": [round((c1 - c0) * res, 6), round((r1 - r0) * res, 6)], "yaw": 0.0,
         "height": height}
        for k, (r0, r1, c0, c1) in enumerate(occupied_rectangles(grid.data >= OCCUPIED / 2))
    ]  # fmt: skip
    m = min(0.1, w / 4, h / 4)  # inside the arena whatever the rounding of its bounds
    region = [{"type": "rect", "x": [ox + m, ox + w - m], "y": [oy + m, oy + h - m]}]
    return {
        "format": "hybridnav-world/1",
        "name": name,
        "arena": {"size": [w, h], "center": [ox + w / 2, oy + h / 2], "wall_thickness": 0.05,
                  "wall_height": height},
        "walls": [],
        "static_obstacles": boxes,
        "moving_obstacles": [],
        "random_obstacles": [],
        "spawn": {"robot": {"regions": region, "clearance": 0.3},
                  "goal": {"regions": region, "clearance": 0.3, "min_start_distance": 1.0}},
    }  # fmt: skip
