"""Robots behind one protocol: the simulator now, ROS later."""

from dialnav.robots.check import check_robot
from dialnav.robots.protocol import Robot
from dialnav.robots.sim import SimRobot

__all__ = ["Robot", "SimRobot", "check_robot"]
