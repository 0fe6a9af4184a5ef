"""One episode: the agent and the world in a closed loop at 25 Hz until the task is done or time
runs out."""
from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the agent is passed in; this module needs no part of it
    from skilligent.agent import Agent
    from skilligent.trace import Trace


def run_episode(agent: Agent, world, scenario, recorder=None, settle: float = 1.0) -> Trace:
    """Run one episode of ``scenario`` in ``world`` until the agent is done or time runs out."""
    if recorder is not None:
        world.sample_hooks.append(recorder)
    reading = world.read()
    driver = getattr(world, "scenario_driver", None)
    logged = 0
    done_at = None
    while reading.t < scenario.time_limit:
        events = ""
        if driver is not None and len(driver.log) > logged:
            events = "; ".join(str(e.get("event", e)) for e in driver.log[logged:])
            logged = len(driver.log)
        masked = scenario.mask(reading.entities)
        q, grip = agent.act(reading.t, reading.q, reading.ee_pos, reading.positions, masked, events, reading.gripper)
        world.command(q, grip / 2.0)
        reading = world.step()
        if agent.done:
            done_at = reading.t if done_at is None else done_at
            if reading.t - done_at >= settle:
                break
    return agent.trace
