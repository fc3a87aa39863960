"""``dialnav world gen`` and ``dialnav world info``: make buildings, describe maps."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from dialnav._atomic import write_atomic
from dialnav.cli.common import print_json
from dialnav.cli.registry import Runner, command
from dialnav.errors import ConfigError
from dialnav.viz import render_map, save_png
from dialnav.world import (
    SUITES,
    HallwayGraph,
    World,
    extract_topology,
    load_map,
    make_world,
    save_map,
    suite_ids,
)

GEN_DESCRIPTION = """\
Generate buildings of a suite as map_server maps (YAML + PGM) with a PNG preview each, and a
manifest.json naming the suite, its configuration and every building written. Buildings are
deterministic: the same suite and index always give the same floor.

examples:
  dialnav world gen --suite office-test-v0 --out maps/test
  dialnav world gen --suite office-train-v0 --out maps/train --count 20
  dialnav world gen --suite office-test-v0 --out one --index 7 --graph
"""

INFO_DESCRIPTION = """\
Describe a map_server map: size, resolution, free area and its hallway graph (junctions by kind,
hallways and their length).

examples:
  dialnav world info ../shared/maps/willow_garage/willow.yaml
  dialnav world info maps/test/office-test-v0-0000.yaml --json --png graph.png
"""


def _write_json(path: Path, value: Any) -> None:
    write_atomic(path, json.dumps(value, indent=2) + "\n")


def describe(world: World, graph: HallwayGraph) -> dict[str, Any]:
    """The JSON-ready summary ``dialnav world info`` prints."""
    w, h = world.size_m
    return {
        "name": world.name,
        "size_m": [round(w, 3), round(h, 3)],
        "cells": [world.grid.width, world.grid.height],
        "resolution": world.resolution,
        "origin": [world.grid.origin.x, world.grid.origin.y],
        "free_area_m2": round(world.free_area_m2, 2),
        "junctions": graph.kind_counts(),
        "hallways": len(graph.edges),
        "hallway_length_m": round(graph.total_length, 1),
    }


def _nonneg(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a number >= 0, got {value}")
    return value


@command(
    "world",
    "gen",
    help="generate a suite's buildings as map_server maps",
    description=GEN_DESCRIPTION,
)
def _gen(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--suite", required=True, help=f"suite id ({', '.join(suite_ids())})")
    parser.add_argument("--out", required=True, type=Path, help="output directory")
    parser.add_argument("--count", type=_nonneg, default=1, help="how many buildings (default 1)")
    parser.add_argument("--index", type=_nonneg, default=0, help="first building index (default 0)")
    parser.add_argument("--graph", action="store_true", help="draw the hallway graph on previews")

    def run(args: argparse.Namespace) -> int:
        from rich.progress import Progress

        if args.suite not in SUITES:
            raise ConfigError(
                f"unknown suite {args.suite!r}; known suites: {', '.join(suite_ids())}"
            )
        out: Path = args.out
        out.mkdir(parents=True, exist_ok=True)
        suite = SUITES[args.suite]
        entries = []
        indices = range(args.index, args.index + args.count)
        with Progress(transient=True, disable=args.count < 2) as progress:
            task = progress.add_task(f"{suite.id}", total=len(indices))
            for index in indices:
                world = make_world(suite.id, index)
                graph = extract_topology(world) if args.graph else None
                yaml_path = save_map(world, out, world.name)
                save_png(render_map(world, graph), out / f"{world.name}.png")
                entries.append(
                    {
                        "index": index,
                        "name": world.name,
                        "yaml": yaml_path.name,
                        "size_m": [round(v, 2) for v in world.size_m],
                        "rotation_deg": world.meta["rotation_deg"],
                        "junctions": [[j.x, j.y, j.kind] for j in world.junctions],
                    }
                )
                progress.advance(task)
        manifest = {"suite": suite.id, "config": suite.config.to_dict(), "buildings": entries}
        _write_json(out / "manifest.json", manifest)
        print(f"wrote {len(entries)} building(s) of {suite.id} to {out}")
        return 0

    return run


@command(
    "world", "info", help="size, free area and junctions of a map", description=INFO_DESCRIPTION
)
def _info(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("map", type=Path, help="map_server YAML file")
    parser.add_argument("--json", action="store_true", help="print one line of JSON")
    parser.add_argument("--png", type=Path, help="also write a preview with the hallway graph")

    def run(args: argparse.Namespace) -> int:
        world = load_map(args.map)
        graph = extract_topology(world)
        info = describe(world, graph)
        if args.png:
            save_png(render_map(world, graph), args.png)
        if args.json:
            print_json(info)
            return 0
        w, h = info["size_m"]
        print(f"map:        {info['name']} ({args.map})")
        print(f"size:       {w:.1f} × {h:.1f} m ({info['cells'][0]} × {info['cells'][1]} cells)")
        print(f"resolution: {info['resolution']} m/cell")
        print(f"free area:  {info['free_area_m2']:.1f} m²")
        kinds = ", ".join(f"{k} {v}" for k, v in info["junctions"].items() if v)
        print(f"junctions:  {kinds or 'none'}")
        print(f"hallways:   {info['hallways']} ({info['hallway_length_m']:.1f} m)")
        return 0

    return run
