"""Parameters, multiply-accumulates and forward latency of configurations and variants.

The measured forward is the network itself, ``model(inputs, queries)`` in eval mode without gradients:
temporal fusion, backbone, detection head and the trajectory heads of a fixed set of actors
(``BENCH_ACTORS`` per sample: vehicles, pedestrians, bikes), on ``synthetic_inputs`` (90 % of the RV
pixels hold a point). MACs are ``FlopCounterMode``'s FLOPs / 2 (it counts convolutions and matrix
products; scatters, sampling and element-wise work are not MACs). Latency is the median of ``repeats``
timed runs after ``warmup`` untimed ones. With ``backward`` the timed pass is a training step's
forward, loss (against ``synthetic_targets``) and backward in train mode (no optimiser step); MACs stay
those of the forward.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass

import torch
from torch.utils.flop_counter import FlopCounterMode

from simlidar.errors import InputError

from .config import MVFuseNetConfig
from .data.synthetic import synthetic_inputs, synthetic_queries, synthetic_targets, uniform_elevation
from .losses import mvfusenet_loss
from .model.mvfusenet import MVFuseNet
from .model.variants import count_parameters

__all__ = ["BENCH_ACTORS", "BenchResult", "bench"]

BENCH_ACTORS = (20, 10, 10)


@dataclass(frozen=True)
class BenchResult:
    config: str
    temporal: str
    backbone: str
    strategy: str
    params: int
    macs: int
    latency_ms: float
    device: str
    backward: bool = False
    precision: str = "fp32"


def _sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def bench(
    config: MVFuseNetConfig,
    device: str = "cpu",
    batch_size: int = 1,
    warmup: int = 2,
    repeats: int = 5,
    backward: bool = False,
    precision: str = "fp32",
) -> BenchResult:
    """Measure one configuration (with its variant) on one device, in float32 or under bfloat16 / float16
    autocast (``precision``; the loss in float32, as in training)."""
    if repeats < 1 or warmup < 0 or batch_size < 1:
        raise InputError("repeats and batch_size must be at least 1, warmup at least 0")
    if precision not in ("fp32", "bf16", "fp16"):
        raise InputError(f"precision must be fp32, bf16 or fp16, got {precision!r}")
    dtype = {"bf16": torch.bfloat16, "fp16": torch.float16}.get(precision)
    dev = torch.device(device)
    torch.manual_seed(0)
    model = MVFuseNet(config, uniform_elevation(config.rv.height)).to(dev).eval()
    inputs = synthetic_inputs(config, batch_size).to(dev)
    queries = synthetic_queries(config, batch_size, BENCH_ACTORS).to(dev)
    with torch.no_grad():
        counter = FlopCounterMode(display=False)
        with counter:
            model(inputs, queries)
        macs = counter.get_total_flops() // 2
    targets = synthetic_targets(config, queries.to("cpu"), batch_size).to(dev)

    def run() -> None:
        with torch.autocast(dev.type, dtype=dtype or torch.bfloat16, enabled=dtype is not None):
            if not backward:
                with torch.no_grad():
                    model(inputs, queries)
                return
            model.zero_grad(set_to_none=True)
            output = model(inputs, queries)
        mvfusenet_loss(output.float(), targets, config.loss).total.backward()

    model.train(backward)
    for _ in range(warmup):
        run()
    _sync(dev)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run()
        _sync(dev)
        times.append(time.perf_counter() - t0)
    v = config.variant
    return BenchResult(
        config=config.name,
        temporal=v.temporal,
        backbone=v.backbone,
        strategy=v.strategy,
        params=count_parameters(model),
        macs=int(macs),
        latency_ms=1000.0 * statistics.median(times),
        device=dev.type if dev.type == "cpu" else torch.cuda.get_device_name(dev),
        backward=backward,
        precision=precision,
    )
