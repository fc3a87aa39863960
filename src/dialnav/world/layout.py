"""Sample the hallway layout of an office floor in metres (no raster yet).

The layout is a lattice of hallway lines; a random subset of lattice segments is kept so that the
floor stays connected, which leaves T-junctions, 4-way crossings, elbows and dead ends. Dead-end
stubs, lobbies and alcoves are added on top. Everything is axis-aligned in a frame whose origin is
the floor's bottom-left corner.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from dialnav.world.config import BuildingConfig
from dialnav.world.world import Junction

__all__ = ["Hall", "Layout", "Rect", "sample_layout"]

# Unit steps of the four lattice directions: east, north, west, south.
_STEPS = ((1, 0), (0, 1), (-1, 0), (0, -1))


@dataclass(frozen=True, slots=True)
class Rect:
    """An axis-aligned rectangle ``[x0, x1] × [y0, y1]`` in metres."""

    x0: float
    y0: float
    x1: float
    y1: float


@dataclass(frozen=True, slots=True)
class Hall:
    """A straight hallway from ``(xa, ya)`` to ``(xb, yb)`` (axis-aligned), ``width`` metres.

    ``extend_a``/``extend_b`` say whether the hallway rectangle reaches half a width past that end
    (so corners close); a stub's free end does not.
    """

    xa: float
    ya: float
    xb: float
    yb: float
    width: float
    extend_a: bool = True
    extend_b: bool = True

    @property
    def horizontal(self) -> bool:
        """Whether the hallway runs along x."""
        return abs(self.yb - self.ya) < abs(self.xb - self.xa)

    @property
    def length(self) -> float:
        """Centreline length in metres."""
        return abs(self.xb - self.xa) + abs(self.yb - self.ya)

    def rect(self) -> Rect:
        """The hallway's free rectangle."""
        h = self.width / 2
        ea, eb = (h if self.extend_a else 0.0), (h if self.extend_b else 0.0)
        if self.horizontal:
            lo, hi = (
                (self.xa - ea, self.xb + eb) if self.xa <= self.xb else (self.xb - eb, self.xa + ea)
            )
            return Rect(lo, self.ya - h, hi, self.ya + h)
        lo, hi = (
            (self.ya - ea, self.yb + eb) if self.ya <= self.yb else (self.yb - eb, self.ya + ea)
        )
        return Rect(self.xa - h, lo, self.xa + h, hi)


@dataclass(frozen=True, slots=True)
class Layout:
    """The hallway geometry of one floor: a ``width × height`` metre canvas."""

    width: float
    height: float
    halls: tuple[Hall, ...]  # lattice segments first, then stubs
    n_lattice: int  # how many of ``halls`` are lattice segments (rooms and clutter go there)
    squares: tuple[Rect, ...]  # junction squares (keep clutter and alcoves out)
    lobbies: tuple[Rect, ...]
    alcoves: tuple[Rect, ...]
    junctions: tuple[Junction, ...]


def _ints(rng: np.random.Generator, r: tuple[int, int]) -> int:
    return int(rng.integers(r[0], r[1] + 1))


def _uniform(rng: np.random.Generator, r: tuple[float, float]) -> float:
    return float(rng.uniform(r[0], r[1]))


def _connected(nodes: set[tuple[int, int]], edges: Iterable[tuple[tuple[int, int], ...]]) -> bool:
    adj: dict[tuple[int, int], list[tuple[int, int]]] = {n: [] for n in nodes}
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    if not adj:
        return False
    start = next(iter(adj))
    seen, todo = {start}, [start]
    while todo:
        for m in adj[todo.pop()]:
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return len(seen) == len(adj)


def _lattice_edges(
    cols: int, rows: int, keep: float, rng: np.random.Generator
) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """Lattice segments kept after removing a random share while the floor stays connected."""
    edges = [((i, j), (i + 1, j)) for j in range(rows) for i in range(cols - 1)]
    edges += [((i, j), (i, j + 1)) for i in range(cols) for j in range(rows - 1)]
    target = round((1.0 - keep) * len(edges))
    kept = list(edges)
    for idx in rng.permutation(len(edges)):
        if target == 0:
            break
        trial = [e for e in kept if e != edges[idx]]
        nodes = {n for e in trial for n in e}
        if _connected(nodes, trial):
            kept, target = trial, target - 1
    return kept


def _kind(dirs: set[int]) -> str | None:
    if len(dirs) == 1:
        return "dead-end"
    if len(dirs) == 2:
        return None if dirs in ({0, 2}, {1, 3}) else "elbow"
    return "T" if len(dirs) == 3 else "4-way"


def sample_layout(cfg: BuildingConfig, rng: np.random.Generator) -> Layout:
    """Draw one floor's hallway layout from ``cfg``."""
    margin = cfg.room_depth_m[1] + 2 * cfg.wall_m + 1.5  # offices outside the outer hallways

    def positions(n: int) -> list[float]:
        pos = [margin]
        for _ in range(n - 1):
            nxt = pos[-1] + _uniform(rng, cfg.spacing_m)
            if nxt + margin > cfg.max_size_m:
                break
            pos.append(nxt)
        return pos

    xs, ys = positions(_ints(rng, cfg.lines)), positions(_ints(rng, cfg.lines))
    wx = [_uniform(rng, cfg.hall_width_m) for _ in xs]  # width of each vertical line
    wy = [_uniform(rng, cfg.hall_width_m) for _ in ys]  # width of each horizontal line
    width, height = xs[-1] + margin, ys[-1] + margin
    kept = _lattice_edges(len(xs), len(ys), cfg.keep_fraction, rng)

    def xy(n: tuple[int, int]) -> tuple[float, float]:
        return xs[n[0]], ys[n[1]]

    def line_width(a: tuple[int, int], b: tuple[int, int]) -> float:
        return wy[a[1]] if a[1] == b[1] else wx[a[0]]

    dirs: dict[tuple[int, int], set[int]] = {}
    halls: list[Hall] = []
    for a, b in kept:
        halls.append(Hall(*xy(a), *xy(b), line_width(a, b)))
        d = 0 if a[1] == b[1] else 1
        dirs.setdefault(a, set()).add(d)
        dirs.setdefault(b, set()).add(d + 2)
    n_lattice = len(halls)
    node_w = {n: max(wx[n[0]] if d % 2 else wy[n[1]] for d in ds) for n, ds in dirs.items()}

    base = {n: w / 2 for n, w in node_w.items()}  # stubs start at a square's or lobby's edge
    lobbies = []
    hubs = [n for n in sorted(dirs) if len(dirs[n]) >= 3]
    for k in rng.permutation(len(hubs))[: _ints(rng, cfg.lobbies)]:
        n = hubs[k]
        gaps = [abs(xs[i + 1] - xs[i]) for i in range(len(xs) - 1)]
        gaps += [abs(ys[j + 1] - ys[j]) for j in range(len(ys) - 1)]
        side = min(_uniform(rng, cfg.lobby_size_m), min(gaps) - 5.0)
        if side <= node_w[n] + 1.0:
            continue
        x, y = xy(n)
        sx, sy = side * float(rng.uniform(0.8, 1.2)), side
        lobbies.append(Rect(x - sx / 2, y - sy / 2, x + sx / 2, y + sy / 2))
        base[n] = max(sx, sy) / 2

    junctions: list[Junction] = []
    stub_slots = [(n, d) for n in sorted(dirs) for d in range(4) if d not in dirs[n]]
    n_stubs = min(_ints(rng, cfg.stubs), len(stub_slots))
    blocked: set[tuple[tuple[int, int], int]] = set()  # slots facing a stub already placed
    for k in rng.permutation(len(stub_slots))[: 4 * n_stubs]:
        if n_stubs == 0:
            break
        n, d = stub_slots[k]
        if d in dirs[n] or (n, d) in blocked:
            continue
        ni, nj = n[0] + _STEPS[d][0], n[1] + _STEPS[d][1]
        inside = 0 <= ni < len(xs) and 0 <= nj < len(ys)
        room = (abs(xs[ni] - xs[n[0]]) + abs(ys[nj] - ys[n[1]]) - 4.0) if inside else margin - 1.0
        # A stub must be longer than the hallway is wide to read as a hallway, not a recess.
        shortest = cfg.stub_length_m[0] + node_w[n] / 2
        beyond = min(max(_uniform(rng, cfg.stub_length_m), shortest), room - base[n])
        if beyond < shortest:
            continue
        if inside:
            blocked.add(((ni, nj), (d + 2) % 4))
        length = base[n] + beyond
        x0, y0 = xy(n)
        end = (x0 + _STEPS[d][0] * length, y0 + _STEPS[d][1] * length)
        w = min(wy[n[1]] if d % 2 == 0 else wx[n[0]], node_w[n])
        halls.append(Hall(x0, y0, *end, w, extend_b=False))
        back = length - w / 2  # a dead end's node sits half a width before its end wall
        junctions.append(Junction(x0 + _STEPS[d][0] * back, y0 + _STEPS[d][1] * back, "dead-end"))
        dirs[n].add(d)
        n_stubs -= 1

    for n in sorted(dirs):
        kind = _kind(dirs[n])
        if kind is not None:
            junctions.append(Junction(*xy(n), kind))
    squares = []
    for n, w in node_w.items():
        x, y = xy(n)
        squares.append(Rect(x - w / 2, y - w / 2, x + w / 2, y + w / 2))

    clear = max(node_w.values()) / 2 + 2.0  # alcoves stay this far from a hallway's ends
    alcoves = [a for h in halls[:n_lattice] for a in _alcoves(h, clear, cfg, rng)]
    return Layout(
        width,
        height,
        tuple(halls),
        n_lattice,
        tuple(squares),
        tuple(lobbies),
        tuple(alcoves),
        tuple(junctions),
    )


def _alcoves(hall: Hall, clear: float, cfg: BuildingConfig, rng: np.random.Generator) -> list[Rect]:
    """Recesses in the walls of one lattice hallway, ``clear`` metres from its end junctions."""
    out = []
    for _ in range(int(rng.poisson(hall.length * cfg.alcoves_per_m))):
        w, depth = _uniform(rng, cfg.alcove_width_m), _uniform(rng, cfg.alcove_depth_m)
        if hall.length - 2 * clear < w:
            continue
        t = float(rng.uniform(clear, hall.length - clear - w))
        side = 1.0 if rng.random() < 0.5 else -1.0
        h = hall.width / 2
        if hall.horizontal:
            x0 = min(hall.xa, hall.xb) + t
            y_in, y_out = hall.ya + side * (h - 0.05), hall.ya + side * (h + depth)
            out.append(Rect(x0, min(y_in, y_out), x0 + w, max(y_in, y_out)))
        else:
            y0 = min(hall.ya, hall.yb) + t
            x_in, x_out = hall.xa + side * (h - 0.05), hall.xa + side * (h + depth)
            out.append(Rect(min(x_in, x_out), y0, max(x_in, x_out), y0 + w))
    return out
