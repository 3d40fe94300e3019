"""The resolved layer layout of a variant (what ``architecture.resolve`` derives from a configuration).

Its own module so that the networks it describes (``fusion``, ``backbone``) and the rules that derive it
(``architecture``, which counts the backbone's parameters) import it in one direction.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..config import UNetSpec

__all__ = ["Architecture"]


@dataclass(frozen=True)
class Architecture:
    """Resolved layout.

    rv_convs / bev_convs: convs of each per-sweep temporal network (sequential), or of the one per-view
    network (one-shot); 0 where the view takes no part in temporal fusion.
    rv_unet / bev_unet: the backbone U-Nets, None where the view is not in the backbone.
    bev_context_convs: BEV convs before the detector when there is no BEV U-Net, else 0.
    """

    rv_convs: int
    bev_convs: int
    rv_unet: UNetSpec | None
    bev_unet: UNetSpec | None
    bev_context_convs: int
