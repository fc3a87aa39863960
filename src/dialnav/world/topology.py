"""Extract the hallway graph of a map: ``extract_topology(world)`` → :class:`HallwayGraph`.

1. Free space is cleaned (obstacle specks smaller than ``speckle_m2`` inside free space are SLAM
   noise) and eroded by ``robot_radius_m``: rooms behind doors narrower than the robot needs, and
   shallow alcoves, drop out. The largest remaining region is the hallway network.
2. Its skeleton (scikit-image) is traced into a pixel graph (:mod:`dialnav.world.skeleton`).
3. Short spurs are pruned (a branch counts only if it reaches ``min_branch_m`` beyond the
   junction's clearance), junctions closer than their clearances are merged (a 4-way crossing
   traced as two T's, a lobby traced as many), chains of pass-through pixels become one edge, and
   edges are split where they bend by more than ``elbow_deg`` (elbows).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dialnav._optional import require
from dialnav.errors import ConfigError, MapFormatError
from dialnav.types import FloatArray, OccupancyGrid, Pose2D
from dialnav.world.graph import Edge, HallwayGraph, Node, kind_of
from dialnav.world.skeleton import PixelGraph, trace_skeleton
from dialnav.world.world import BoolArray, World

__all__ = ["TopologyConfig", "extract_topology", "hallway_core"]


@dataclass(frozen=True, slots=True)
class TopologyConfig:
    """Parameters of the hallway-graph extraction (metres and degrees)."""

    robot_radius_m: float = 0.45  # free space closer than this to an obstacle is not hallway
    speckle_m2: float = 0.05  # obstacle blobs smaller than this inside free space are noise
    min_branch_m: float = 1.5  # a spur must reach this far past its junction's clearance
    merge_factor: float = 1.0  # merge junctions closer than factor × (sum of clearances)
    elbow_deg: float = 40.0  # a hallway bending more than this gets an elbow node
    bend_window_m: float = 1.5  # headings for bends are measured over this length either side
    loop_factor: float = 8.0  # self-loops shorter than factor × clearance are dropped

    def __post_init__(self) -> None:
        for name in self.__slots__:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ConfigError(f"TopologyConfig.{name} must be a positive number, got {value}")


def hallway_core(world: World, cfg: TopologyConfig) -> tuple[BoolArray, FloatArray]:
    """The eroded hallway region (largest component) and the clearance map in metres."""
    ndimage = require("scipy.ndimage", "sim")
    free = world.free_mask()
    blocked = ~free
    labels, n = ndimage.label(blocked)
    if n:
        sizes = np.bincount(labels.ravel())
        border = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
        speck = sizes * world.resolution**2 < cfg.speckle_m2
        speck[0] = False
        speck[border] = False
        free = free | speck[labels]
    clear = ndimage.distance_transform_edt(free) * world.resolution
    core = clear > cfg.robot_radius_m
    labels, n = ndimage.label(core, structure=np.ones((3, 3), bool))
    if n == 0:
        raise MapFormatError(
            f"{world.name}: no free space is wider than the robot "
            f"(2 × {cfg.robot_radius_m} m); no hallways to extract"
        )
    biggest = int(np.argmax(np.bincount(labels.ravel())[1:])) + 1
    return labels == biggest, clear


class _Work:
    """A mutable multigraph used while cleaning up the traced skeleton."""

    def __init__(self, pg: PixelGraph, clear: FloatArray, world: World):
        self.res = world.resolution
        self.origin = (world.grid.origin.x, world.grid.origin.y)
        self.clear_map = clear
        self.pos: dict[int, FloatArray] = {}
        self.clear: dict[int, float] = {}
        self.edges: dict[int, list[object]] = {}
        for i, cluster in enumerate(pg.nodes):
            best = max(cluster, key=lambda p: clear[p])
            self.pos[i] = self._xy([best])[0]
            self.clear[i] = float(clear[best])
        for k, (u, v, px) in enumerate(pg.paths):
            pts = np.vstack([self.pos[u][None], self._xy(list(px)), self.pos[v][None]])
            self.edges[k] = [u, v, pts]
        self.next_node, self.next_edge = len(pg.nodes), len(pg.paths)

    # -- basic queries ------------------------------------------------------------------------
    def _xy(self, px: list[tuple[int, int]]) -> FloatArray:
        if not px:
            return np.zeros((0, 2))
        a = np.asarray(px, dtype=np.float64)
        return np.stack(
            [
                self.origin[0] + (a[:, 1] + 0.5) * self.res,
                self.origin[1] + (a[:, 0] + 0.5) * self.res,
            ],
            axis=1,
        )

    def ends(self, e: int) -> tuple[int, int]:
        u, v, _ = self.edges[e]
        return int(u), int(v)  # type: ignore[call-overload]

    def pts(self, e: int) -> FloatArray:
        pts: FloatArray = self.edges[e][2]  # type: ignore[assignment]
        return pts

    def length(self, e: int) -> float:
        return float(np.hypot(*np.diff(self.pts(e), axis=0).T).sum())

    def incident(self) -> dict[int, list[int]]:
        inc: dict[int, list[int]] = {n: [] for n in self.pos}
        for e in self.edges:
            u, v = self.ends(e)
            inc[u].append(e)
            inc[v].append(e)
        return inc

    # -- edits ----------------------------------------------------------------------------------
    def drop_isolated(self) -> None:
        inc = self.incident()
        for n in [n for n, es in inc.items() if not es]:
            del self.pos[n], self.clear[n]

    def keep_largest(self) -> None:
        """Keep the connected component with the most hallway length."""
        inc, seen, best = self.incident(), set[int](), (0.0, set[int]())
        for start in self.pos:
            if start in seen:
                continue
            comp, todo, total = {start}, [start], 0.0
            while todo:
                for e in inc[todo.pop()]:
                    total += self.length(e) / 2
                    for m in self.ends(e):
                        if m not in comp:
                            comp.add(m)
                            todo.append(m)
            seen |= comp
            if total > best[0] or not best[1]:
                best = (total, comp)
        for e in [e for e in self.edges if self.ends(e)[0] not in best[1]]:
            del self.edges[e]
        for n in [n for n in self.pos if n not in best[1]]:
            del self.pos[n], self.clear[n]

    def prune_spurs(self, min_branch: float) -> bool:
        inc, changed = self.incident(), False
        spurs = []
        for e in self.edges:
            u, v = self.ends(e)
            for leaf, hub in ((u, v), (v, u)):
                if leaf != hub and len(inc[leaf]) == 1 and len(inc[hub]) >= 3:
                    spurs.append((self.length(e) - self.clear[hub], e, leaf, hub))
        for excess, e, leaf, hub in sorted(spurs):
            if excess < min_branch and e in self.edges and len(inc[hub]) >= 3:
                del self.edges[e]
                inc[hub].remove(e)
                inc[leaf].remove(e)
                changed = True
        self.drop_isolated()
        return changed

    def merge_close(self, factor: float, min_degree: int = 3) -> bool:
        """Contract the shortest edge whose ends (both of ``min_degree`` or more) lie within
        ``factor`` × their summed clearances; the roomier node survives."""
        inc = self.incident()
        cands = []
        for e in self.edges:
            u, v = self.ends(e)
            if u != v and len(inc[u]) >= min_degree and len(inc[v]) >= min_degree:
                length = self.length(e)
                if length < factor * (self.clear[u] + self.clear[v]):
                    cands.append((length, e))
        if not cands:
            return False
        _, e = min(cands)
        u, v = self.ends(e)
        keep, drop = (u, v) if self.clear[u] >= self.clear[v] else (v, u)
        del self.edges[e]
        for f in list(self.edges):
            a, b, pts = self.edges[f]
            if drop in (a, b):
                pts = np.asarray(pts).copy()
                if a == drop:
                    a, pts[0] = keep, self.pos[keep]
                if b == drop:
                    b, pts[-1] = keep, self.pos[keep]
                self.edges[f] = [a, b, pts]
        del self.pos[drop], self.clear[drop]
        return True

    def fix_loops(self, factor: float) -> None:
        for e in list(self.edges):
            u, v = self.ends(e)
            if u != v:
                continue
            if self.length(e) < factor * self.clear[u]:
                del self.edges[e]
                continue
            pts = self.pts(e)
            mid = len(pts) // 2
            m = self.next_node
            self.next_node += 1
            self.pos[m] = pts[mid].copy()
            r, c = self._cell(pts[mid])
            self.clear[m] = float(self.clear_map[r, c])
            self.edges[e] = [u, m, pts[: mid + 1]]
            self.edges[self.next_edge] = [m, u, pts[mid:]]
            self.next_edge += 1
        self.drop_isolated()

    def _cell(self, p: FloatArray) -> tuple[int, int]:
        return (
            int((p[1] - self.origin[1]) / self.res),
            int((p[0] - self.origin[0]) / self.res),
        )

    def dissolve_chains(self) -> None:
        """Join the two edges of every node that has exactly two (unless that makes a loop)."""
        inc = self.incident()
        for n in list(inc):
            es = inc[n]
            if len(es) == 2 and es[0] != es[1]:
                e1, e2 = es
                a1, b1 = self.ends(e1)
                a2, b2 = self.ends(e2)
                p1 = self.pts(e1) if b1 == n else self.pts(e1)[::-1]
                far1 = a1 if b1 == n else b1
                p2 = self.pts(e2) if a2 == n else self.pts(e2)[::-1]
                far2 = b2 if a2 == n else a2
                if far1 == far2:
                    continue
                del self.edges[e2]
                self.edges[e1] = [far1, far2, np.vstack([p1, p2[1:]])]
                inc[far2] = [e1 if f == e2 else f for f in inc[far2]]
                del self.pos[n], self.clear[n], inc[n]

    def split_bends(self, elbow_deg: float, window: float, min_branch: float) -> None:
        """Put an elbow node where an edge bends; a bend just before a dead end is a hook (the
        skeleton running into a corner) and is cut off instead."""
        inc = self.incident()
        leaves = {n for n, es in inc.items() if len(es) == 1}
        for e in list(self.edges):
            self._split_edge(e, math.radians(elbow_deg), window, (leaves, min_branch))

    def _split_edge(
        self, e: int, limit: float, window: float, hook: tuple[set[int], float]
    ) -> None:
        pts = self.pts(e)
        cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        total = float(cum[-1])
        if total < 3 * window:
            return
        step = 0.1
        s = np.arange(window, total - window + 1e-9, step)
        here = np.stack([np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])], axis=1)
        before = np.stack(
            [np.interp(s - window, cum, pts[:, 0]), np.interp(s - window, cum, pts[:, 1])], 1
        )
        after = np.stack(
            [np.interp(s + window, cum, pts[:, 0]), np.interp(s + window, cum, pts[:, 1])], 1
        )
        h1 = np.arctan2(*(here - before).T[::-1])
        h2 = np.arctan2(*(after - here).T[::-1])
        turn = np.abs((h2 - h1 + np.pi) % (2 * np.pi) - np.pi)
        bent = turn > limit
        if not bent.any():
            return
        i = int(np.argmax(np.where(bent, turn, -1.0)))
        cut = int(np.argmin(np.abs(cum - s[i])))
        if cut <= 0 or cut >= len(pts) - 1:
            return
        u, v = self.ends(e)
        r, c = self._cell(pts[cut])
        clear = float(self.clear_map[r, c])
        leaves, min_branch = hook
        if v in leaves and total - cum[cut] - clear < min_branch:
            self.pos[v] = pts[cut].copy()
            self.edges[e] = [u, v, pts[: cut + 1]]
            self._split_edge(e, limit, window, hook)
            return
        if u in leaves and cum[cut] - clear < min_branch:
            self.pos[u] = pts[cut].copy()
            self.edges[e] = [u, v, pts[cut:]]
            self._split_edge(e, limit, window, hook)
            return
        m = self.next_node
        self.next_node += 1
        self.pos[m], self.clear[m] = pts[cut].copy(), clear
        self.edges[e] = [u, m, pts[: cut + 1]]
        f = self.next_edge
        self.next_edge += 1
        self.edges[f] = [m, v, pts[cut:]]
        self._split_edge(e, limit, window, hook)
        self._split_edge(f, limit, window, hook)


def _simplify(pts: FloatArray, tol: float) -> FloatArray:
    """Ramer–Douglas–Peucker simplification keeping both ends."""
    if len(pts) <= 2:
        return pts
    a, b = pts[0], pts[-1]
    d = b - a
    norm = math.hypot(*d)
    rel = pts - a
    dist = np.abs(d[0] * rel[:, 1] - d[1] * rel[:, 0]) / norm if norm > 0 else np.hypot(*rel.T)
    i = int(np.argmax(dist))
    if dist[i] <= tol:
        return np.vstack([a, b])
    return np.vstack([_simplify(pts[: i + 1], tol)[:-1], _simplify(pts[i:], tol)])


def _freeze(w: _Work, elbow_deg: float) -> HallwayGraph:
    ids = {n: i for i, n in enumerate(sorted(w.pos))}
    eids = {e: i for i, e in enumerate(sorted(w.edges))}
    edges = []
    for e, k in eids.items():
        u, v = w.ends(e)
        raw = w.pts(e)
        cells = np.array([w._cell(p) for p in raw])
        width = 2.0 * float(np.median(w.clear_map[cells[:, 0], cells[:, 1]]))
        edges.append(Edge(k, ids[u], ids[v], _simplify(raw, 0.05), width))
    inc: dict[int, list[tuple[int, float]]] = {i: [] for i in ids.values()}
    for edge in edges:
        for node, forward in ((edge.a, True), (edge.b, False)):
            n_old = next(n for n, i in ids.items() if i == node)
            reach = min(edge.length, max(1.0, w.clear[n_old] + 0.5))
            s = reach if forward else edge.length - reach
            x, y = edge.point_at(s)
            px, py = w.pos[n_old]
            inc[node].append((edge.id, math.atan2(y - py, x - px)))
    nodes = []
    for n_old, i in ids.items():
        branches = inc[i]
        bent = True
        if len(branches) == 2:
            d = abs((branches[0][1] - branches[1][1] + math.pi) % (2 * math.pi) - math.pi)
            bent = math.pi - d > math.radians(elbow_deg)
        x, y = w.pos[n_old]
        nodes.append(
            Node(
                i,
                float(x),
                float(y),
                kind_of(len(branches), bent),
                w.clear[n_old],
                tuple(b[0] for b in branches),
                tuple(b[1] for b in branches),
            )
        )
    return HallwayGraph(tuple(nodes), tuple(edges))


def _crop_to_free(world: World, pad: int = 2) -> World:
    """The same world cut down to the bounding box of its free space (plus ``pad`` cells)."""
    free = world.free_mask()
    rows, cols = np.nonzero(free.any(axis=1))[0], np.nonzero(free.any(axis=0))[0]
    if rows.size == 0:
        return world
    g = world.grid
    r0, r1 = max(int(rows[0]) - pad, 0), min(int(rows[-1]) + pad + 1, g.height)
    c0, c1 = max(int(cols[0]) - pad, 0), min(int(cols[-1]) + pad + 1, g.width)
    origin = Pose2D(g.origin.x + c0 * g.resolution, g.origin.y + r0 * g.resolution)
    sub = OccupancyGrid(g.data[r0:r1, c0:c1], g.resolution, origin, g.stamp)
    return World(world.name, sub, world.meta, world.junctions)


def extract_topology(world: World, cfg: TopologyConfig | None = None) -> HallwayGraph:
    """The hallway graph of ``world``'s free space (see the module docstring for the steps)."""
    cfg = cfg or TopologyConfig()
    morphology = require("skimage.morphology", "sim")
    world = _crop_to_free(world)
    core, clear = hallway_core(world, cfg)
    skel = morphology.skeletonize(core)
    work = _Work(trace_skeleton(skel), clear, world)
    work.keep_largest()
    for _ in range(1000):
        pruned = work.prune_spurs(cfg.min_branch_m)
        work.dissolve_chains()
        merged = work.merge_close(cfg.merge_factor)
        work.fix_loops(cfg.loop_factor)
        if not (pruned or merged):
            break
    work.split_bends(cfg.elbow_deg, cfg.bend_window_m, cfg.min_branch_m)
    while work.merge_close(cfg.merge_factor, min_degree=2):  # elbows found inside a junction
        work.fix_loops(cfg.loop_factor)
    return _freeze(work, cfg.elbow_deg)
