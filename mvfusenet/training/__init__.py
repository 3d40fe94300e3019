"""Training MVFuseNet on simlidar datasets: the loop, its data order, frame cache, logs and budget.

``train(TrainOptions(...)) -> TrainSummary`` is what ``mvfusenet train`` runs (docs/training.md). The
names below load on first use, so that ``mvfusenet --help`` and argument errors do not wait for torch.
"""

from .._lazy import lazy_exports

_EXPORTS = {
    "CosineSchedule": "step",
    "FrameCache": "frame_cache",
    "GlobalBatches": "sampling",
    "MetricsLog": "metrics_log",
    "StepResult": "step",
    "TrainOptions": "options",
    "TrainSummary": "loop",
    "default_cache_root": "frame_cache",
    "make_optimizer": "step",
    "read_metrics": "metrics_log",
    "train": "loop",
    "train_step": "step",
    "unwrap": "step",
    "validation_scalars": "loop",
}

__all__ = sorted(_EXPORTS)


__getattr__ = lazy_exports(__name__, _EXPORTS)
