"""SUMO below the scenario: reading a ``.net.xml`` with sumolib (:mod:`.roadnet`) and finding
and running SUMO's command-line tools (:mod:`.tools`).

Nothing here knows the scenario records, and nothing loads libsumo, so that both the scenario
checks and the traffic simulation can build on it: ``sumonet`` <- ``scenario`` <- ``traffic``.
"""

from .roadnet import RoadNet
from .tools import SumoToolError, replace_generated_header, run_tool, tool_path

__all__ = ["RoadNet", "SumoToolError", "replace_generated_header", "run_tool", "tool_path"]
