"""Seeded families of worlds, for training across worlds and for held-out suites.

A policy trained in one world learns that world (issue 26); the strongest open learned
navigators train on many procedurally varied ones. Each family here draws the layout of a
kind of place real robots drive in, from a seed and a difficulty in [0, 1]:

- `cluttered`: a field of small cylinders and boxes between a start side and a goal side
  (the cluttered-field benchmarks), obstacles apart by at least the passage width;
- `rooms`: a grid of rooms, each wall between two with a door, some furniture;
- `corridors`: a corridor with dead-end alcoves off it, the start at one of its ends, the
  goal at the other or in an alcove;
- `aisles`: warehouse shelves in rows, aisles between them, carts patrolling the aisles;
- `plaza`: an open square with benches and planters, and people walking across it (one
  in two stops half way, waits and goes on).

Difficulty narrows the passages (1.2 m at 0 down to 0.5 m at 1), adds obstacles and
movers and speeds the movers up. A world is returned as the `hybridnav-world/1`
document (a dict, what the YAML file holds) and is only drawn here: whether its
scenarios can be placed and its goals reached (A* at the robot's collision distance) is
checked by `scripts/generate_worlds.py`, which draws again with the next seed when not.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np

from hybridnav.world.world_file import FORMAT

Doc = dict[str, object]
FAMILIES = ("cluttered", "rooms", "corridors", "aisles", "plaza")
WALL = 0.15  # interior wall thickness [m]


def passage_width(difficulty: float) -> float:
    """The narrowest gap [m] a world of this difficulty leaves for the robot."""
    return 1.2 - 0.7 * difficulty


def generate(family: str, seed: int, difficulty: float) -> Doc:
    """The world of `family` for `seed` (the same seed, the same world)."""
    if family not in FAMILIES:
        raise ValueError(f"unknown world family {family!r}: use one of {', '.join(FAMILIES)}")
    if not 0.0 <= difficulty <= 1.0:
        raise ValueError(f"difficulty must be in [0, 1], got {difficulty}")
    rng = np.random.default_rng([FAMILIES.index(family), seed, round(difficulty * 1000)])
    doc = _MAKERS[family](rng, difficulty)
    doc["name"] = f"{family}_d{round(difficulty * 100):03d}_s{seed}"
    return doc


# -- pieces -------------------------------------------------------------------------------
def _r(v: float) -> float:
    return round(float(v), 3)


def _rect(x0: float, x1: float, y0: float, y1: float) -> dict:
    return {"type": "rect", "x": [_r(x0), _r(x1)], "y": [_r(y0), _r(y1)]}


def _world(size: tuple[float, float], robot: list[dict], goal: list[dict], far: float) -> Doc:
    return {
        "format": FORMAT,
        "name": "",
        "arena": {"size": [_r(size[0]), _r(size[1])], "wall_thickness": 0.15, "wall_height": 0.5},
        "walls": [],
        "static_obstacles": [],
        "moving_obstacles": [],
        "random_obstacles": [],
        "spawn": {
            "robot": {"regions": robot, "clearance": 0.3},
            "goal": {"regions": goal, "clearance": 0.3, "min_start_distance": _r(far)},
        },
    }


def _wall(a: tuple[float, float], b: tuple[float, float]) -> dict:
    return {"from": [_r(a[0]), _r(a[1])], "to": [_r(b[0]), _r(b[1])], "thickness": WALL}


def _wall_with_doors(
    a: tuple[float, float], b: tuple[float, float], doors: list[tuple[float, float]]
) -> list[dict]:
    """The wall from a to b, open over each (centre, width) door (fractions along it)."""
    length = math.dist(a, b)
    cuts, s = [], 0.0
    for centre, width in sorted(doors):
        lo, hi = centre * length - width / 2, centre * length + width / 2
        if lo - s > 0.05:
            cuts.append((s, lo))
        s = max(s, hi)
    if length - s > 0.05:
        cuts.append((s, length))
    ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
    return [_wall((a[0] + ux * p, a[1] + uy * p), (a[0] + ux * q, a[1] + uy * q)) for p, q in cuts]


def _scatter(
    rng: np.random.Generator,
    region: tuple[float, float, float, float],
    count: int,
    gap: float,
    sizes: tuple[float, float],
    taken: list[tuple[float, float, float]],
    prefix: str,
) -> list[dict]:
    """Up to `count` cylinders and boxes in region (x0, x1, y0, y1), each at least `gap`
    from every other and from the circles in `taken` (x, y, r; grown as they are placed),
    drawn by rejection (Poisson-disc sampling)."""
    out: list[dict] = []
    x0, x1, y0, y1 = region
    for _ in range(count * 40):
        if len(out) == count:
            break
        half = rng.uniform(*sizes)
        box = rng.random() < 0.5
        reach = half * math.sqrt(2) if box else half  # the shape's bounding circle
        x, y = rng.uniform(x0 + reach, x1 - reach), rng.uniform(y0 + reach, y1 - reach)
        if any(math.dist((x, y), (ox, oy)) < reach + orr + gap for ox, oy, orr in taken):
            continue
        taken.append((x, y, reach))
        oid = f"{prefix}{len(out)}"
        if box:
            out.append({"id": oid, "type": "box", "center": [_r(x), _r(y)],
                        "size": [_r(2 * half), _r(2 * half)],
                        "yaw": _r(rng.uniform(0, math.pi / 2))})  # fmt: skip
        else:
            out.append({"id": oid, "type": "cylinder", "center": [_r(x), _r(y)],
                        "radius": _r(half)})  # fmt: skip
    return out


def _patrol(oid: str, points: list[tuple[float, float]], speed: float, loop: bool) -> dict:
    """A walker or cart along `points`: round and round with `loop`, else back and forth
    (it stops and reverses at each end)."""
    return {
        "id": oid,
        "shape": {"type": "cylinder", "radius": 0.15},
        "motion": {
            "type": "waypoints",
            "points": [[_r(x), _r(y)] for x, y in points],
            "speed": _r(speed),
            "loop": loop,
        },
    }


def _orbit(oid: str, centre: tuple[float, float], radius: float, omega: float, phase: float):
    return {
        "id": oid,
        "shape": {"type": "cylinder", "radius": 0.15},
        "motion": {"type": "orbit", "center": [_r(centre[0]), _r(centre[1])],
                   "radius": _r(radius), "angular_velocity": _r(omega), "phase": _r(phase)},
    }  # fmt: skip


def _walker(
    oid: str, a: tuple[float, float], b: tuple[float, float], speed: float, wait: float
) -> dict:
    """A person who walks from a to the middle, waits `wait` s, goes on to b, and comes back
    the same way (timed keyframes)."""
    mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    leg = math.dist(a, mid) / speed
    times = [0.0, leg, leg + wait, 2 * leg + wait]
    points = [[_r(t), _r(x), _r(y)] for t, (x, y) in zip(times, (a, mid, mid, b), strict=True)]
    return {
        "id": oid,
        "shape": {"type": "cylinder", "radius": 0.15},
        "motion": {"type": "keyframes", "points": points, "loop": "reverse"},
    }


def _mover_speed(rng: np.random.Generator, d: float) -> float:
    return rng.uniform(0.1, 0.15 + 0.3 * d)


def _boxes_that_appear(
    region: tuple[float, float, float, float], d: float, clearance: float = 0.6
) -> dict:
    """Boxes that appear during an episode (a dropped parcel, a parked cart): the route
    the robot planned may close behind or ahead of it."""
    x0, x1, y0, y1 = region
    return {
        "id": "appearing",
        "shape": {"type": "box", "size": [0.3, 0.3]},
        "count": [0, 1 + round(2 * d)],
        "regions": [_rect(x0, x1, y0, y1)],
        "clearance": clearance,
        "appear": {"mode": "during_episode", "window": [3.0, 20.0]},
    }


# -- the families -------------------------------------------------------------------------
def _cluttered(rng: np.random.Generator, d: float) -> Doc:
    length = _r(rng.uniform(7.0, 9.0))
    h = length / 2
    side = 1.2  # the start and goal strips
    doc = _world(
        (length, length),
        [_rect(-h + 0.3, -h + side, -h + 0.4, h - 0.4)],
        [_rect(h - side, h - 0.3, -h + 0.4, h - 0.4)],
        length - 2 * side,
    )
    field = (-h + side + 0.3, h - side - 0.3, -h + 0.2, h - 0.2)
    area = (field[1] - field[0]) * (field[3] - field[2])
    count = round(area * (0.25 + 0.55 * d))
    doc["static_obstacles"] = _scatter(rng, field, count, passage_width(d), (0.1, 0.3), [], "c")
    walkers = []  # across the field, from one wall to the other and back
    for i in range(round(3 * d)):
        ends = [(rng.uniform(*field[:2]), -h + 0.5), (rng.uniform(*field[:2]), h - 0.5)]
        walkers.append(_patrol(f"walker{i}", ends, _mover_speed(rng, d), loop=False))
    doc["moving_obstacles"] = walkers
    return doc


def _rooms(rng: np.random.Generator, d: float) -> Doc:
    cols, rows = int(rng.integers(2, 4)), 2
    room = rng.uniform(3.0, 3.8)
    w, hgt = cols * room, rows * room
    hx, hy = w / 2, hgt / 2
    inside = [_rect(-hx + 0.4, hx - 0.4, -hy + 0.4, hy - 0.4)]
    doc = _world((w, hgt), inside, inside, 0.6 * min(w, hgt))
    door = passage_width(d) + WALL  # the opening, wall ends included
    walls: list[dict] = []
    for c in range(1, cols):  # walls between columns of rooms, a door into each room
        x = -hx + c * room
        doors = [((r + rng.uniform(0.3, 0.7)) / rows, door) for r in range(rows)]
        walls += _wall_with_doors((x, -hy), (x, hy), doors)
    y = 0.0  # the wall between the two rows, a door into each column's room
    doors = [((c + rng.uniform(0.3, 0.7)) / cols, door) for c in range(cols)]
    walls += _wall_with_doors((-hx, y), (hx, y), doors)
    doc["walls"] = walls
    furniture: list[dict] = []
    for c in range(cols):
        for r in range(rows):
            x0, y0 = -hx + c * room, -hy + r * room
            area = (x0 + 0.9, x0 + room - 0.9, y0 + 0.9, y0 + room - 0.9)
            furniture += _scatter(rng, area, round(1 + 2 * d), 0.9, (0.15, 0.35), [],
                                  f"f{c}{r}_")  # fmt: skip
    doc["static_obstacles"] = furniture
    doc["moving_obstacles"] = [
        _orbit(f"person{i}", (-hx + (i % cols + 0.5) * room, -hy + (i // cols % rows + 0.5) * room),
               rng.uniform(0.6, 1.0), rng.choice([-1, 1]) * rng.uniform(0.15, 0.2 + 0.3 * d),
               rng.uniform(0, 2 * math.pi))
        for i in range(round(2 * d))
    ]  # fmt: skip
    return doc


def _corridors(rng: np.random.Generator, d: float) -> Doc:
    length, width = rng.uniform(9.0, 11.0), passage_width(d) + 0.6
    depth = rng.uniform(1.5, 2.5)  # the alcoves' depth
    w, hgt = length, width + 2 * depth
    hx, hy = w / 2, hgt / 2
    lo, hi = -width / 2, width / 2  # the corridor's sides
    ends = [_rect(-hx + 0.3, -hx + 1.0, lo + 0.25, hi - 0.25),
            _rect(hx - 1.0, hx - 0.3, lo + 0.25, hi - 0.25)]  # fmt: skip
    anywhere = [_rect(-hx + 0.3, hx - 0.3, -hy + 0.3, hy - 0.3)]  # the far end or an alcove
    doc = _world((w, hgt), ends, anywhere, 0.5 * length)
    walls: list[dict] = []
    for side, y in ((-1, lo), (1, hi)):  # each side: a wall with openings into alcoves
        n = int(rng.integers(2, 4))
        openings = sorted(rng.uniform(0.15, 0.85, n))
        walls += _wall_with_doors(
            (-hx, y), (hx, y), [(o, passage_width(d) + 0.3) for o in openings]
        )
        edge = side * hy
        # the alcoves' side walls, half way between openings: each alcove has one way in
        for a, b in itertools.pairwise(openings):
            x = -hx + (a + b) / 2 * length
            walls.append(_wall((x, y), (x, edge)))
    doc["walls"] = walls
    doc["moving_obstacles"] = [
        _patrol(f"walker{i}", [(-hx + 1.2, rng.uniform(lo + 0.3, hi - 0.3)),
                               (hx - 1.2, rng.uniform(lo + 0.3, hi - 0.3))],
                _mover_speed(rng, d), loop=False)
        for i in range(round(2 * d))
    ]  # fmt: skip
    return doc


def _aisles(rng: np.random.Generator, d: float) -> Doc:
    shelves, aisle = int(rng.integers(3, 5)), passage_width(d) + 0.3
    depth, run = 0.6, rng.uniform(4.0, 6.0)
    w = shelves * depth + (shelves + 1) * aisle
    hgt = run + 2 * 1.6  # cross aisles at both ends
    hx, hy = w / 2, hgt / 2
    doc = _world(
        (w, hgt),
        [_rect(-hx + 0.3, hx - 0.3, -hy + 0.3, -hy + 1.2)],
        [_rect(-hx + 0.3, hx - 0.3, hy - 1.2, hy - 0.3)],
        run,
    )
    doc["static_obstacles"] = [
        {"id": f"shelf{i}", "type": "box",
         "center": [_r(-hx + aisle + depth / 2 + i * (depth + aisle)), 0.0],
         "size": [depth, _r(run)]}
        for i in range(shelves)
    ]  # fmt: skip
    carts = []  # each up and down an aisle of its own
    for i, k in enumerate(rng.permutation(shelves + 1)[: round(3 * d)]):
        x = -hx + aisle / 2 + k * (depth + aisle)
        carts.append(
            _patrol(f"cart{i}", [(x, -hy + 0.8), (x, hy - 0.8)], _mover_speed(rng, d), False)
        )
    doc["moving_obstacles"] = carts
    # in the aisles: one may close, and the route goes round by the next
    doc["random_obstacles"] = [
        _boxes_that_appear((-hx + 0.4, hx - 0.4, -run / 2, run / 2), d, clearance=0.25)
    ]
    return doc


def _plaza(rng: np.random.Generator, d: float) -> Doc:
    length = _r(rng.uniform(8.0, 10.0))
    h = length / 2
    everywhere = [_rect(-h + 0.4, h - 0.4, -h + 0.4, h - 0.4)]
    doc = _world((length, length), everywhere, everywhere, 0.5 * length)
    square = (-h + 1.0, h - 1.0, -h + 1.0, h - 1.0)
    doc["static_obstacles"] = _scatter(
        rng, square, round(3 + 5 * d), max(passage_width(d), 1.0), (0.2, 0.5), [], "p"
    )
    walkers = []
    for i in range(1 + round(4 * d)):
        a = rng.uniform(0, 2 * math.pi)
        cross = [(0.8 * h * math.cos(a), 0.8 * h * math.sin(a)),
                 (-0.8 * h * math.cos(a), -0.8 * h * math.sin(a))]  # fmt: skip
        speed = _mover_speed(rng, d)
        if i % 2:  # one in two stops half way, waits, and goes on
            walkers.append(_walker(f"walker{i}", *cross, speed, rng.uniform(1.0, 4.0)))
        else:
            walkers.append(_patrol(f"walker{i}", cross, speed, loop=False))
    doc["moving_obstacles"] = walkers
    doc["random_obstacles"] = [_boxes_that_appear(square, d)]
    return doc


_MAKERS: dict[str, Callable[[np.random.Generator, float], Doc]] = {
    "cluttered": _cluttered,
    "rooms": _rooms,
    "corridors": _corridors,
    "aisles": _aisles,
    "plaza": _plaza,
}
