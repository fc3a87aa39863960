"""Global path planning on a :class:`Costmap` (the move_base global planner role).

:class:`MCPPlanner` runs scikit-image's minimum-cost-path search (``MCP_Geometric``: Dijkstra on
the 8-connected grid, each step weighted by its length) from the start cell and stops as soon as
the goal is reached, so nearby goals are cheap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from dialnav._optional import require
from dialnav.errors import NavigationError
from dialnav.navigation.config import PlannerConfig
from dialnav.navigation.costmap import Costmap
from dialnav.types import FloatArray

__all__ = ["MCPPlanner", "Path", "Planner", "path_cost", "polyline_length"]


def polyline_length(points: FloatArray) -> float:
    """Length in metres of an ``(N, 2)`` polyline."""
    if points.shape[0] < 2:
        return 0.0
    return float(np.hypot(*np.diff(points, axis=0).T).sum())


@dataclass(frozen=True, slots=True, eq=False)
class Path:
    """A global path in the map frame: ``points`` ``(N, 2)`` rows of ``(x, y)``, start first.

    ``cost`` is the accumulated costmap cost; ``exact_goal`` is False when the goal itself was
    impassable and the path ends at the cheapest passable cell near it instead.
    """

    points: FloatArray = field(repr=False)
    cost: float
    exact_goal: bool = True

    @property
    def length(self) -> float:
        """Length of the path in metres."""
        return polyline_length(self.points)


def path_cost(costmap: Costmap, points: FloatArray) -> float:
    """Cost of following the ``(N, 2)`` polyline on ``costmap``: each segment's length times the
    mean cost of its ends' cells (``inf`` if a point is impassable or off the costmap)."""
    rows = np.floor((points[:, 1] - costmap.origin_y) / costmap.resolution).astype(np.intp)
    cols = np.floor((points[:, 0] - costmap.origin_x) / costmap.resolution).astype(np.intp)
    height, width = costmap.shape
    if not ((rows >= 0) & (rows < height) & (cols >= 0) & (cols < width)).all():
        return math.inf
    cost = costmap.cost[rows, cols]
    if points.shape[0] < 2:
        return 0.0 if np.isfinite(cost).all() else math.inf
    lengths = np.hypot(*np.diff(points, axis=0).T)
    return float((0.5 * (cost[1:] + cost[:-1]) * lengths).sum())


class Planner(Protocol):
    """A global planner: the cheapest collision-free path on a costmap, or ``None``.

    ``plan`` must return a path whose first point is ``start`` and whose cells all have finite
    cost (except escape cells next to the start, see :attr:`Costmap.escape_cost`), ending at
    ``goal`` or, when the goal cell is impassable, at a passable cell near it. It returns ``None``
    when no such path exists (the goal is unreachable on this map); it never blocks or loops.
    Points outside the costmap raise :class:`~dialnav.errors.NavigationError`.
    """

    def plan(
        self, costmap: Costmap, start: tuple[float, float], goal: tuple[float, float]
    ) -> Path | None:
        """The path from ``start`` to ``goal`` (map frame, metres), or ``None``."""
        ...


class MCPPlanner:
    """Dijkstra on the costmap with scikit-image's ``MCP_Geometric``."""

    def __init__(self, config: PlannerConfig | None = None) -> None:
        self.config = config or PlannerConfig()

    def _cell(self, costmap: Costmap, point: tuple[float, float], what: str) -> tuple[int, int]:
        row, col = costmap.world_to_cell(*point)
        if not costmap.contains(row, col):
            raise NavigationError(
                f"{what} ({point[0]:.2f}, {point[1]:.2f}) is outside the costmap, which covers "
                f"x from {costmap.origin_x:.2f} and y from {costmap.origin_y:.2f} over "
                f"{costmap.shape[1] * costmap.resolution:.2f} x "
                f"{costmap.shape[0] * costmap.resolution:.2f} m"
            )
        return row, col

    @staticmethod
    def _relax(
        cost: FloatArray, costmap: Costmap, centre: tuple[int, int], radius: float, clear: float
    ) -> None:
        """Give the impassable inflation cells within ``radius`` (m) of ``centre`` that are at
        least ``clear`` m from obstacles the escape cost, in place; obstacles stay impassable."""
        reach = math.ceil(radius / costmap.resolution)
        r0, c0 = max(0, centre[0] - reach), max(0, centre[1] - reach)
        rows = slice(r0, centre[0] + reach + 1)
        cols = slice(c0, centre[1] + reach + 1)
        window = cost[rows, cols]
        rr, cc = np.mgrid[0 : window.shape[0], 0 : window.shape[1]]
        near = np.hypot(rr + r0 - centre[0], cc + c0 - centre[1]) <= reach
        near &= ~costmap.obstacle[rows, cols] & (costmap.distance[rows, cols] >= clear)
        window[near & ~np.isfinite(window)] = costmap.escape_cost

    def _relaxed_costs(
        self, costmap: Costmap, start: tuple[int, int], goal: tuple[int, int]
    ) -> FloatArray:
        """Costs that let a robot standing too close to a wall leave it, and let the path reach
        a goal that is inside the inflation but where the robot still fits (if needed)."""
        cost = costmap.cost
        start_ok, goal_ok = math.isfinite(cost[start]), math.isfinite(cost[goal])
        if start_ok and goal_ok:
            return cost
        cost = cost.copy()
        if not start_ok:
            self._relax(cost, costmap, start, costmap.lethal_radius + costmap.resolution, 0.0)
            cost[start] = costmap.escape_cost
        if not goal_ok and costmap.distance[goal] >= costmap.inscribed_radius:
            radius = max(self.config.goal_search_radius, costmap.resolution)
            self._relax(cost, costmap, goal, radius, costmap.inscribed_radius)
        return cost

    def _goal_cells(
        self, costmap: Costmap, cost: FloatArray, goal: tuple[int, int]
    ) -> list[tuple[int, int]]:
        """The goal cell, or the passable cells within the search radius of an impassable goal."""
        if math.isfinite(cost[goal]):
            return [goal]
        reach = int(self.config.goal_search_radius / costmap.resolution)
        r0, c0 = max(0, goal[0] - reach), max(0, goal[1] - reach)
        window = cost[r0 : goal[0] + reach + 1, c0 : goal[1] + reach + 1]
        rows, cols = np.nonzero(np.isfinite(window))
        near = np.hypot(rows + r0 - goal[0], cols + c0 - goal[1]) <= reach
        return [(int(r) + r0, int(c) + c0) for r, c in zip(rows[near], cols[near], strict=True)]

    def plan(
        self, costmap: Costmap, start: tuple[float, float], goal: tuple[float, float]
    ) -> Path | None:
        """The cheapest path from ``start`` to ``goal``, or ``None`` when there is none."""
        graph = require("skimage.graph", "sim")
        start_cell = self._cell(costmap, start, "start")
        goal_cell = self._cell(costmap, goal, "goal")
        cost = self._relaxed_costs(costmap, start_cell, goal_cell)
        ends = self._goal_cells(costmap, cost, goal_cell)
        if not ends:
            return None
        mcp = graph.MCP_Geometric(cost, fully_connected=True)
        cumulative, _ = mcp.find_costs([start_cell], ends, find_all_ends=False)
        reached = [cumulative[end] for end in ends]
        best = int(np.argmin(reached))
        if not math.isfinite(reached[best]):
            return None
        cells = np.asarray(mcp.traceback(ends[best]), dtype=np.intp)
        points = costmap.cells_to_world(cells)
        points[0] = start
        exact = ends[best] == goal_cell
        if exact:
            points[-1] = goal
        return Path(points=points, cost=float(reached[best]), exact_goal=exact)
