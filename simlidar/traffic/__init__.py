"""SUMO traffic: the scenario's SUMO inputs on disk, and a libsumo run read out every 0.1 s.

inputs = build_inputs(scenario, directory)     # network, routes, .sumocfg (deterministic)
with TrafficSim(inputs) as sim:                # libsumo, one per process
    for state in sim.states():                 # TrafficState every 0.1 s
        ...
"""

from ..sumonet import SumoToolError
from .classify import semantic_of_vclass, semantic_of_vclasses
from .events import EventKind, TrafficEvent, events_from_json, events_to_json
from .inputs import CONFIG_NAME, SumoInputs, build_inputs
from .sim import TrafficSim
from .state import EgoState, TrafficState

__all__ = [
    "CONFIG_NAME",
    "EgoState",
    "EventKind",
    "SumoInputs",
    "SumoToolError",
    "TrafficEvent",
    "TrafficSim",
    "TrafficState",
    "build_inputs",
    "events_from_json",
    "events_to_json",
    "semantic_of_vclass",
    "semantic_of_vclasses",
]
