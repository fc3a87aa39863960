"""World benchmark: building generation and hallway-graph extraction, per building.

Baseline (same process): loading the real UT GDC floor-2 map (1800 × 1400 cells) from
``../shared/maps`` when present, else saving and reloading a generated floor — the cost of
getting any map into memory, which a generated building should not dwarf.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from benchmarks.common import report_ratio
from dialnav.world import extract_topology, load_map, make_world, save_map

REAL = Path(__file__).resolve().parents[1] / "../shared/maps/ut_gdc_floor2/gdc2.yaml"
BUILDINGS = 10


def _mean_seconds(fn: object, args: list[tuple[object, ...]]) -> float:
    start = time.perf_counter()
    for a in args:
        fn(*a)  # type: ignore[operator]
    return (time.perf_counter() - start) / len(args)


def main() -> None:
    """Print per-building times (ms) and their ratio to loading one map."""
    with tempfile.TemporaryDirectory() as tmp:
        if REAL.is_file():
            base_name, path = "load gdc2 (real map)", REAL
        else:
            base_name = "load a saved office-test-v0 floor"
            path = save_map(make_world("office-test-v0", 0), tmp, "floor")
        load_map(path)  # warm the caches once
        baseline = _mean_seconds(load_map, [(path,)] * 3) * 1e3
    print(f"baseline: {base_name}: {baseline:.1f} ms")
    for suite in ("office-train-v0", "office-test-v0"):
        idx = [(suite, i) for i in range(BUILDINGS)]
        gen = _mean_seconds(make_world, idx) * 1e3
        worlds = [(make_world(*a),) for a in idx]
        topo = _mean_seconds(extract_topology, worlds) * 1e3
        report_ratio(f"{suite} generate (ms/building, lower is better)", gen, baseline, "ms")
        report_ratio(f"{suite} topology (ms/building, lower is better)", topo, baseline, "ms")
    if REAL.is_file():
        real = load_map(REAL)
        topo = _mean_seconds(extract_topology, [(real,)] * 2) * 1e3
        report_ratio("gdc2 topology (ms, lower is better)", topo, baseline, "ms")


if __name__ == "__main__":
    main()
