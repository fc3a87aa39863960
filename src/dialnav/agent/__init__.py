"""The agent: asks the way, then drives there (``Agent.default().follow(...)``)."""

from dialnav.agent.agent import Agent, AgentConfig, Drive, DriveTick, ScriptedPerson
from dialnav.agent.run import AgentRun, Person, RobotReport

__all__ = [
    "Agent",
    "AgentConfig",
    "AgentRun",
    "Drive",
    "DriveTick",
    "Person",
    "RobotReport",
    "ScriptedPerson",
]
