"""Worlds: generated office floors, real map_server maps, and their hallway graphs (SPEC §5).

from dialnav.world import make_world, load_map, save_map
world = make_world("office-test-v0", 3)        # deterministic building 3 of the test family
real = load_map("../shared/maps/willow_garage/willow.yaml")
"""

from dialnav.world.config import BuildingConfig
from dialnav.world.coverage import coverage_route, sample_goal, sample_start
from dialnav.world.generator import generate_building
from dialnav.world.graph import NODE_KINDS, Edge, HallwayGraph, Node, Projection
from dialnav.world.mapio import MapMetadata, load_map, read_map_yaml, save_map
from dialnav.world.routes import PlanOutcome, Trial, execute_plan, route_plan, sample_trial
from dialnav.world.suites import SUITES, Suite, make_world, suite_ids
from dialnav.world.topology import TopologyConfig, extract_topology
from dialnav.world.world import Junction, World

__all__ = [
    "NODE_KINDS",
    "SUITES",
    "BuildingConfig",
    "Edge",
    "HallwayGraph",
    "Junction",
    "MapMetadata",
    "Node",
    "PlanOutcome",
    "Projection",
    "Suite",
    "TopologyConfig",
    "Trial",
    "World",
    "coverage_route",
    "execute_plan",
    "extract_topology",
    "generate_building",
    "load_map",
    "make_world",
    "read_map_yaml",
    "route_plan",
    "sample_goal",
    "sample_start",
    "sample_trial",
    "save_map",
    "suite_ids",
]
