"""MVFuseNet in the loop: simlidar's rule-based planner driven by the model's detections and forecasts.

Registered as the ``planner-model`` policy (entry point group ``simlidar.policies``), so
``simlidar closed-loop --policy planner-model --checkpoint RUN`` finds it without simlidar importing torch.
"""

from .planner import ModelPlanner, detections_to_obstacles

__all__ = ["ModelPlanner", "detections_to_obstacles"]
