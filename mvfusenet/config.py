"""MVFuseNet configurations: grids, layer tables, losses, decoding, augmentation and the ablation variant.

Every configuration is a tree of frozen dataclasses, validated on construction: an inconsistent grid (a ROI
that is not a whole number of cells, an RV width the U-Net cannot halve exactly, ...) raises a ``ValueError``
that names the field. The paper's Figure 3 (the layer tables) is lost; our widths are in ``docs/mvfusenet.md``.

Named configurations (``get_config(name)``):

- ``nuscenes``: RV 32x1024, BEV 400x400 in (0.25 m), 200x200 out (0.5 m), 100 m ROI (paper, Sec. 4.2).
- ``highres``:  RV 64x2048, BEV 400x400 in and out (0.5 m), 200 m ROI (paper, internal data set).
- ``small``:    RV 32x512, BEV 128x128 in and out (0.5 m), 64 m ROI; trains on 2 CPU cores.
- ``tiny``:     RV 32x256, BEV 64x64 in (0.5 m), 32x32 out (1 m), 32 m ROI; for tests.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from simlidar.classes import Semantic
from simlidar.errors import InputError

__all__ = [
    "BOX_PARAMS",
    "CONFIGS",
    "DETECTION_CLASSES",
    "POINT_FEATURES",
    "AugmentSpec",
    "BEVSpec",
    "BackboneSpec",
    "DecodeSpec",
    "FusionSpec",
    "HeadSpec",
    "LossSpec",
    "MVFuseNetConfig",
    "RVSpec",
    "StageSpec",
    "SweepNetSpec",
    "TrajectorySpec",
    "UNetSpec",
    "Variant",
    "get_config",
]

# The detector's classes, in the order of the heatmap channels.
DETECTION_CLASSES: tuple[Semantic, ...] = (Semantic.VEHICLE, Semantic.PEDESTRIAN, Semantic.BICYCLE)

# Box parameters regressed at an object's centre cell: the paper's BEV box [dx / c, dy / c, log l, log w,
# cos yaw, sin yaw] (centre offset in cells, log size, orientation), then the vertical extent [z, log h]
# (box centre height in the sensor frame, log height) so that detections are whole 3D boxes.
BOX_PARAMS = 8

# Per-point features of Section 3.1, in channel order of an input RV image. The model reads the
# point coordinates back from channels 0:3 (own frame) and 3:6 (reference frame): keep them raw.
POINT_FEATURES: tuple[str, ...] = ("x", "y", "z", "x_ref", "y_ref", "z_ref", "intensity")

VIEWS = ("rv", "bev", "both")
STRATEGIES = ("sequential", "one-shot")
CENTRE_TARGETS = ("cell", "gaussian")


def _positive(name: str, value: float) -> None:
    if not value > 0:
        raise ValueError(f"{name} must be positive, got {value!r}")


def _per_class(name: str, values) -> tuple[float, ...]:  # one float per detection class (a loaded dict: a list)
    if len(values) != len(DETECTION_CLASSES):
        raise ValueError(f"{name} needs one value per detection class ({len(DETECTION_CLASSES)}), got {len(values)}")
    return tuple(float(v) for v in values)


def _whole(name: str, numerator: float, denominator: float) -> int:
    """numerator / denominator as an int, or a ValueError when it is not (close to) a whole number."""
    ratio = numerator / denominator
    n = round(ratio)
    if n < 1 or abs(ratio - n) > 1e-6 * max(1.0, ratio):
        raise ValueError(f"{name}: {numerator} is not a whole multiple of {denominator} (ratio {ratio:.6g})")
    return n


@dataclass(frozen=True)
class Variant:
    """Which views and which fusion strategy a model uses (the paper's ablations, Tables 2-4).

    temporal: views of the temporal fusion network (Fig. 2a): "rv", "bev" or "both".
    backbone: views of the backbone network (Fig. 2b): "rv", "bev" or "both".
    strategy: "sequential" (the paper's) or "one-shot" (all sweeps warped to the reference at once).
    rroi:     vehicles' trajectories from a rotated ROI (True) or from their centre cell (False; the
              pre-training stage of Sec. 4.2).
    """

    temporal: str = "both"
    backbone: str = "both"
    strategy: str = "sequential"
    rroi: bool = True

    def __post_init__(self) -> None:
        if self.temporal not in VIEWS:
            raise ValueError(f"temporal must be one of {VIEWS}, got {self.temporal!r}")
        if self.backbone not in VIEWS:
            raise ValueError(f"backbone must be one of {VIEWS}, got {self.backbone!r}")
        if self.strategy not in STRATEGIES:
            raise ValueError(f"strategy must be one of {STRATEGIES}, got {self.strategy!r}")

    @property
    def temporal_rv(self) -> bool:
        return self.temporal in ("rv", "both")

    @property
    def temporal_bev(self) -> bool:
        return self.temporal in ("bev", "both")

    @property
    def backbone_rv(self) -> bool:
        return self.backbone in ("rv", "both")

    @property
    def backbone_bev(self) -> bool:
        return self.backbone in ("bev", "both")

    @property
    def name(self) -> str:
        return f"temporal={self.temporal},backbone={self.backbone},strategy={self.strategy},rroi={self.rroi}"


@dataclass(frozen=True)
class RVSpec:
    """The model's range-view grid: ``height`` rows (one per beam of the sensor) by ``width`` columns.

    The rows follow the sensor's beam elevation table (given to the model, not part of the config);
    the columns follow the conventions.md azimuth mapping with this ``width``.
    """

    height: int
    width: int

    def __post_init__(self) -> None:
        _positive("rv.height", self.height)
        _positive("rv.width", self.width)


@dataclass(frozen=True)
class BEVSpec:
    """The BEV grids: a square ROI of ``roi_m`` metres centred on the reference sensor.

    in_cell_m:  cell of the input grid (temporal fusion, map raster, BEV backbone input).
    out_cell_m: cell of the output grid (backbone output, heads, targets).
    """

    roi_m: float
    in_cell_m: float
    out_cell_m: float

    def __post_init__(self) -> None:
        _positive("bev.roi_m", self.roi_m)
        _positive("bev.in_cell_m", self.in_cell_m)
        _positive("bev.out_cell_m", self.out_cell_m)
        _whole("bev.roi_m / bev.in_cell_m", self.roi_m, self.in_cell_m)
        _whole("bev.roi_m / bev.out_cell_m", self.roi_m, self.out_cell_m)
        ratio = _whole("bev.out_cell_m / bev.in_cell_m", self.out_cell_m, self.in_cell_m)
        if ratio & (ratio - 1):
            raise ValueError(f"bev.out_cell_m / bev.in_cell_m must be a power of two, got {ratio}")

    @property
    def n_in(self) -> int:
        return round(self.roi_m / self.in_cell_m)

    @property
    def n_out(self) -> int:
        return round(self.roi_m / self.out_cell_m)

    @property
    def out_stride(self) -> int:
        """Input cells per output cell along one side (1, 2, 4, ...)."""
        return round(self.out_cell_m / self.in_cell_m)


@dataclass(frozen=True)
class SweepNetSpec:
    """A plain conv stack (Fig. 3a and 3b): ``convs`` times Conv 3x3 / 1, ``channels`` (conv + BN + ReLU)."""

    channels: int
    convs: int

    def __post_init__(self) -> None:
        _positive("channels", self.channels)
        if self.convs < 1:
            raise ValueError(f"convs must be at least 1, got {self.convs}")


@dataclass(frozen=True)
class StageSpec:
    """One encoder stage of an asymmetric U-Net: ``blocks`` residual blocks of ``channels``; the first
    block has stride ``stride`` (in RV, along the width only)."""

    channels: int
    blocks: int
    stride: int

    def __post_init__(self) -> None:
        _positive("stage.channels", self.channels)
        if self.blocks < 1:
            raise ValueError(f"stage.blocks must be at least 1, got {self.blocks}")
        if self.stride not in (1, 2):
            raise ValueError(f"stage.stride must be 1 or 2, got {self.stride}")


@dataclass(frozen=True)
class UNetSpec:
    """Asymmetric U-Net (Fig. 3c): encoder ``stages``; the decoder up-samples bilinearly and merges each
    skip level with a Conv 3x3 of ``decoder_channels`` until it reaches the output level, so it has fewer
    layers than the encoder (hence "asymmetric") and may stop above full resolution (BEV 400 -> 200)."""

    stages: tuple[StageSpec, ...]
    decoder_channels: int

    def __post_init__(self) -> None:
        if len(self.stages) < 2:
            raise ValueError("a U-Net needs at least two stages")
        if self.stages[0].stride != 1:
            raise ValueError("the first U-Net stage must be unstrided (Fig. 3c: the first conv is not strided)")
        _positive("decoder_channels", self.decoder_channels)

    @property
    def total_stride(self) -> int:
        return math.prod(s.stride for s in self.stages)

    def level_strides(self) -> tuple[int, ...]:
        """Cumulative stride at the output of each stage."""
        out, acc = [], 1
        for s in self.stages:
            acc *= s.stride
            out.append(acc)
        return tuple(out)

    def with_extra_blocks(self, other: UNetSpec) -> UNetSpec:
        """This U-Net with ``other``'s residual blocks added stage by stage (the paper's "moving the
        convolutions from one view to another" for the single-view backbones)."""
        if len(other.stages) != len(self.stages):
            raise ValueError("moving blocks between U-Nets needs the same number of stages in both")
        stages = tuple(
            dataclasses.replace(a, blocks=a.blocks + b.blocks) for a, b in zip(self.stages, other.stages, strict=True)
        )
        return dataclasses.replace(self, stages=stages)


@dataclass(frozen=True)
class FusionSpec:
    """Temporal fusion (Fig. 2a): one per-sweep network per sweep and view (no weight sharing).

    rv / bev:            per-sweep network of each view (Fig. 3a).
    projection_channels: output width of the RV->BEV point MLP (linear + BN + ReLU).
    """

    rv: SweepNetSpec
    bev: SweepNetSpec
    projection_channels: int

    def __post_init__(self) -> None:
        _positive("fusion.projection_channels", self.projection_channels)


@dataclass(frozen=True)
class BackboneSpec:
    """Multi-view backbone (Fig. 2b): RV U-Net, map network, BEV U-Net.

    projection_channels: width of the RV->BEV projection of the RV U-Net's features.
    rv_only_convs:       BEV convs added to the detector when the backbone has no BEV network (Sec. 4.4.2:
                         "two extra convolutional layers to aggregate some BEV context").
    """

    rv_unet: UNetSpec
    bev_unet: UNetSpec
    map_net: SweepNetSpec
    projection_channels: int
    rv_only_convs: int = 2

    def __post_init__(self) -> None:
        _positive("backbone.projection_channels", self.projection_channels)
        if self.rv_only_convs < 1:
            raise ValueError("backbone.rv_only_convs must be at least 1 (the RV-only backbone's BEV context)")
        if len(self.rv_unet.stages) != len(self.bev_unet.stages):
            raise ValueError("rv_unet and bev_unet must have the same number of stages (blocks move between them)")


@dataclass(frozen=True)
class HeadSpec:
    """Dense single-stage detection header: ``convs`` Conv 3x3 of ``channels``, then 1x1 per-class centre
    logits and per-class box parameters."""

    channels: int
    convs: int
    prior: float = 0.01  # initial centre probability (RetinaNet's prior; keeps the focal loss stable)

    def __post_init__(self) -> None:
        _positive("head.channels", self.channels)
        if self.convs < 0:
            raise ValueError("head.convs must be non-negative")
        if not 0.0 < self.prior < 1.0:
            raise ValueError(f"head.prior must be in (0, 1), got {self.prior}")


@dataclass(frozen=True)
class TrajectorySpec:
    """Trajectory heads: T Laplace waypoints (position + scale) per actor.

    horizon:        number of future waypoints (30 at 10 Hz = 3 s).
    hidden:         width of the MLPs.
    rroi_m:         side of the rotated ROI around each vehicle (60 m in the paper).
    rroi_cells:     samples per side of the ROI (bilinear, from the backbone output).
    rroi_channels:  1x1-conv reduction of the backbone features before sampling.
    rroi_convs:     stride-2 Conv 3x3 layers on the ROI before its MLP.
    actor_frame:    per detection class: the centre-cell head forecasts in the actor's box frame (its
                    heading, as the rotated ROI does) rather than the sensor's axes (the default). The
                    paper does not say; 300 steps of `small` in the actor's frame gave no better L2 and
                    lower AP on the default scenario, and at inference a wrong box yaw turns the forecast.
    speed_scale_mps: per class, > 0: waypoint k is the head's output times this speed times (k + 1) sweep
                    periods, numbers near 1 at every horizon; 0 (default): raw metres (BENCHMARKS.md).
    """

    horizon: int = 30
    hidden: int = 128
    rroi_m: float = 60.0
    rroi_cells: int = 30
    rroi_channels: int = 32
    rroi_convs: int = 3
    actor_frame: tuple[bool, ...] = (False, False, False)
    speed_scale_mps: tuple[float, ...] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for name in ("horizon", "hidden", "rroi_m", "rroi_cells", "rroi_channels"):
            _positive(f"trajectory.{name}", getattr(self, name))
        object.__setattr__(self, "speed_scale_mps", _per_class("trajectory.speed_scale_mps", self.speed_scale_mps))
        if min(self.speed_scale_mps) < 0:
            raise ValueError("trajectory.speed_scale_mps must be non-negative")
        if len(self.actor_frame) != len(DETECTION_CLASSES):
            raise ValueError(f"trajectory.actor_frame needs one flag per detection class ({len(DETECTION_CLASSES)})")
        if self.rroi_convs < 0:
            raise ValueError("trajectory.rroi_convs must be non-negative")


@dataclass(frozen=True)
class LossSpec:
    """Sec. 3.5: L = L_cls + lambda L_reg + L_traj.

    gt_laplace_scale: scale (m) of the ground-truth Laplace of every waypoint, both axes. The labels are
    exact, so this is the resolution asked of a forecast; it also keeps the KL finite (a delta has none).
    centre_target:    "cell": the centre cell is 1, every other cell 0 (the paper's wording), sigmoid
                      focal loss with ``focal_alpha``; "gaussian": the centre cell is 1 and the cells
                      around it carry a Gaussian of the object's size that only lowers their weight as
                      negatives (CenterNet's penalty-reduced focal loss, the "centerdet" the paper cites).
    gaussian_overlap: the Gaussian's radius is the largest centre shift that keeps this box IoU
                      (CornerNet's rule); at least ``gaussian_min_radius`` cells.
    smooth_l1_beta:   where the box loss turns from quadratic to linear: one for every class, or one per
                      detection class (BENCHMARKS.md, "Box regression").
    """

    focal_gamma: float = 2.0
    focal_alpha: float = 0.25
    box_weight: float = 0.2
    smooth_l1_beta: float | tuple[float, ...] = 1.0
    gt_laplace_scale: float = 0.1
    trajectory_weight: float = 1.0
    centre_target: str = "gaussian"
    gaussian_overlap: float = 0.1
    gaussian_min_radius: int = 1
    negative_power: float = 4.0

    def __post_init__(self) -> None:
        if self.focal_gamma < 0:
            raise ValueError("loss.focal_gamma must be non-negative")
        if not 0.0 <= self.focal_alpha <= 1.0:
            raise ValueError("loss.focal_alpha must be in [0, 1]")
        if isinstance(self.smooth_l1_beta, list | tuple):
            object.__setattr__(self, "smooth_l1_beta", _per_class("loss.smooth_l1_beta", self.smooth_l1_beta))
        for beta in self.smooth_l1_beta if isinstance(self.smooth_l1_beta, tuple) else (self.smooth_l1_beta,):
            _positive("loss.smooth_l1_beta", beta)
        _positive("loss.gt_laplace_scale", self.gt_laplace_scale)
        if self.centre_target not in CENTRE_TARGETS:
            raise ValueError(f"loss.centre_target must be one of {CENTRE_TARGETS}, got {self.centre_target!r}")
        if not 0.0 < self.gaussian_overlap < 1.0:
            raise ValueError("loss.gaussian_overlap must be in (0, 1)")
        if self.gaussian_min_radius < 0:
            raise ValueError("loss.gaussian_min_radius must be non-negative")


@dataclass(frozen=True)
class DecodeSpec:
    """Heatmap peaks -> boxes -> rotated NMS (per class)."""

    score_threshold: float = 0.1
    pre_nms_top_k: int = 200
    max_detections: int = 100
    nms_iou: tuple[float, ...] = (0.1, 0.1, 0.1)  # per detection class; actors do not overlap in BEV

    def __post_init__(self) -> None:
        if not 0.0 <= self.score_threshold < 1.0:
            raise ValueError("decode.score_threshold must be in [0, 1)")
        _positive("decode.pre_nms_top_k", self.pre_nms_top_k)
        _positive("decode.max_detections", self.max_detections)
        if len(self.nms_iou) != len(DETECTION_CLASSES):
            raise ValueError(f"decode.nms_iou needs one threshold per class ({len(DETECTION_CLASSES)})")


@dataclass(frozen=True)
class AugmentSpec:
    """Sec. 4.2: uniform translation (+-xy_m, +-z_m) and rotation about z (+-yaw_rad)."""

    xy_m: float = 1.0
    z_m: float = 0.2
    yaw_rad: float = math.pi / 4

    def __post_init__(self) -> None:
        if min(self.xy_m, self.z_m, self.yaw_rad) < 0:
            raise ValueError("augmentation ranges must be non-negative")


@dataclass(frozen=True)
class MVFuseNetConfig:
    """A whole model: grids, layer tables, losses, decoding, augmentation and the ablation variant.

    num_sweeps:   K + 1 input sweeps (the last is the reference).
    map_channels: raster channels of the HD map (one per map layer of the dataset).
    signal_channel: one more map input channel after those: the reference frame's traffic signals at
                  their stop lines (1 red, 0.5 amber, 0 green or no signal; ``data.build.signal_raster``).
                  Off by default: configurations and checkpoints from before it are unchanged.
    min_points:   an actor becomes a target / ground truth only with at least this many LiDAR points in
                  the reference sweep ("objects observed in the current sweep", Sec. 3.4).
    """

    name: str
    rv: RVSpec
    bev: BEVSpec
    fusion: FusionSpec
    backbone: BackboneSpec
    head: HeadSpec
    trajectory: TrajectorySpec
    loss: LossSpec = field(default_factory=LossSpec)
    decode: DecodeSpec = field(default_factory=DecodeSpec)
    augment: AugmentSpec = field(default_factory=AugmentSpec)
    variant: Variant = field(default_factory=Variant)
    num_sweeps: int = 5
    sweep_period_s: float = 0.1
    map_channels: int = 5
    min_points: int = 1
    signal_channel: bool = False

    def __post_init__(self) -> None:
        if self.num_sweeps < 1:
            raise ValueError(f"num_sweeps must be at least 1, got {self.num_sweeps}")
        _positive("map_channels", self.map_channels)
        _positive("sweep_period_s", self.sweep_period_s)
        rv_stride = self.backbone.rv_unet.total_stride
        if self.rv.width % rv_stride:
            raise ValueError(
                f"rv.width {self.rv.width} is not divisible by the RV U-Net's width down-sampling {rv_stride}"
            )
        bev_stride = self.backbone.bev_unet.total_stride
        if self.bev.n_in % bev_stride:
            raise ValueError(
                f"BEV input grid {self.bev.n_in} cells is not divisible by the BEV U-Net's down-sampling {bev_stride}"
            )
        if self.bev.out_stride not in self.backbone.bev_unet.level_strides():
            raise ValueError(
                f"BEV output stride {self.bev.out_stride} (out cell / in cell) is not the stride of any BEV U-Net "
                f"stage {self.backbone.bev_unet.level_strides()}"
            )

    @property
    def map_inputs(self) -> int:
        """Channels of the model's map input: the map layers, and the signal channel where it is on."""
        return self.map_channels + int(self.signal_channel)

    @property
    def num_classes(self) -> int:
        return len(DETECTION_CLASSES)

    @property
    def out_level(self) -> int:
        """Index of the BEV U-Net stage whose resolution is the output grid's."""
        return self.backbone.bev_unet.level_strides().index(self.bev.out_stride)

    def with_variant(self, **changes) -> MVFuseNetConfig:
        """The same configuration with some variant fields changed (temporal=..., backbone=..., ...)."""
        return dataclasses.replace(self, variant=dataclasses.replace(self.variant, **changes))

    def to_dict(self) -> dict:
        """Plain nested dicts/lists of numbers and strings (loads with torch.load(weights_only=True))."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> MVFuseNetConfig:
        def unet(u: dict) -> UNetSpec:
            return UNetSpec(stages=tuple(StageSpec(**s) for s in u["stages"]), decoder_channels=u["decoder_channels"])

        fusion = d["fusion"]
        backbone = d["backbone"]
        decode = dict(d["decode"])
        decode["nms_iou"] = tuple(decode["nms_iou"])
        trajectory = dict(d["trajectory"])
        trajectory["actor_frame"] = tuple(bool(f) for f in trajectory["actor_frame"])
        return cls(
            name=d["name"],
            rv=RVSpec(**d["rv"]),
            bev=BEVSpec(**d["bev"]),
            fusion=FusionSpec(
                rv=SweepNetSpec(**fusion["rv"]),
                bev=SweepNetSpec(**fusion["bev"]),
                projection_channels=fusion["projection_channels"],
            ),
            backbone=BackboneSpec(
                rv_unet=unet(backbone["rv_unet"]),
                bev_unet=unet(backbone["bev_unet"]),
                map_net=SweepNetSpec(**backbone["map_net"]),
                projection_channels=backbone["projection_channels"],
                rv_only_convs=backbone["rv_only_convs"],
            ),
            head=HeadSpec(**d["head"]),
            trajectory=TrajectorySpec(**trajectory),
            loss=LossSpec(**d["loss"]),
            decode=DecodeSpec(**decode),
            augment=AugmentSpec(**d["augment"]),
            variant=Variant(**d["variant"]),
            num_sweeps=d["num_sweeps"],
            sweep_period_s=d["sweep_period_s"],
            map_channels=d["map_channels"],
            min_points=d["min_points"],
            signal_channel=bool(d.get("signal_channel", False)),  # checkpoints from before it: off
        )


def _unet(widths: tuple[int, ...], blocks: tuple[int, ...], decoder: int) -> UNetSpec:
    strides = (1,) + (2,) * (len(widths) - 1)
    return UNetSpec(
        stages=tuple(StageSpec(c, b, s) for c, b, s in zip(widths, blocks, strides, strict=True)),
        decoder_channels=decoder,
    )


def _paper_layers(name: str, rv: RVSpec, bev: BEVSpec) -> MVFuseNetConfig:
    # GPU-sized layer tables shared by the two paper configs (our choice; Figure 3 is lost).
    return MVFuseNetConfig(
        name=name,
        rv=rv,
        bev=bev,
        fusion=FusionSpec(rv=SweepNetSpec(32, 2), bev=SweepNetSpec(32, 2), projection_channels=32),
        backbone=BackboneSpec(
            rv_unet=_unet((32, 64, 128, 128), (1, 2, 2, 2), 64),
            bev_unet=_unet((32, 64, 128, 128), (1, 2, 2, 2), 64),
            map_net=SweepNetSpec(32, 3),
            projection_channels=64,
        ),
        head=HeadSpec(channels=64, convs=2),
        trajectory=TrajectorySpec(horizon=30, hidden=256, rroi_m=60.0, rroi_cells=30, rroi_channels=32, rroi_convs=3),
    )


CONFIGS: dict[str, MVFuseNetConfig] = {
    "nuscenes": _paper_layers("nuscenes", RVSpec(32, 1024), BEVSpec(roi_m=100.0, in_cell_m=0.25, out_cell_m=0.5)),
    "highres": _paper_layers("highres", RVSpec(64, 2048), BEVSpec(roi_m=200.0, in_cell_m=0.5, out_cell_m=0.5)),
    "small": MVFuseNetConfig(
        name="small",
        rv=RVSpec(32, 512),
        bev=BEVSpec(roi_m=64.0, in_cell_m=0.5, out_cell_m=0.5),
        fusion=FusionSpec(rv=SweepNetSpec(16, 2), bev=SweepNetSpec(16, 2), projection_channels=16),
        backbone=BackboneSpec(
            rv_unet=_unet((16, 32, 64, 64), (1, 1, 2, 1), 32),
            bev_unet=_unet((16, 32, 64, 64), (1, 1, 2, 1), 32),
            map_net=SweepNetSpec(16, 2),
            projection_channels=32,
        ),
        head=HeadSpec(channels=32, convs=2),
        trajectory=TrajectorySpec(horizon=30, hidden=128, rroi_m=60.0, rroi_cells=20, rroi_channels=16, rroi_convs=3),
    ),
    "tiny": MVFuseNetConfig(
        name="tiny",
        rv=RVSpec(32, 256),
        bev=BEVSpec(roi_m=32.0, in_cell_m=0.5, out_cell_m=1.0),
        fusion=FusionSpec(rv=SweepNetSpec(8, 1), bev=SweepNetSpec(8, 1), projection_channels=8),
        backbone=BackboneSpec(
            rv_unet=_unet((8, 16, 32), (1, 1, 1), 16),
            bev_unet=_unet((8, 16, 32), (1, 1, 1), 16),
            map_net=SweepNetSpec(8, 1),
            projection_channels=16,
        ),
        head=HeadSpec(channels=16, convs=1),
        trajectory=TrajectorySpec(horizon=30, hidden=64, rroi_m=20.0, rroi_cells=8, rroi_channels=8, rroi_convs=2),
    ),
}


def get_config(name: str, **variant) -> MVFuseNetConfig:
    """A named configuration, optionally with variant fields changed (temporal=..., backbone=..., ...)."""
    try:
        config = CONFIGS[name]
    except KeyError:
        raise InputError(f"unknown config {name!r}; known: {', '.join(CONFIGS)}") from None
    return config.with_variant(**variant) if variant else config
