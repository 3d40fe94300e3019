"""Evaluating MVFuseNet: running it over a dataset, the predictions file, scoring, the paper's tables.

``mvfusenet eval`` = ``runner.predict`` + ``metrics.evaluate``; ``mvfusenet score`` =
``predictions.read_predictions`` + ``scoring.score_predictions`` (docs/evaluation.md). The names below
load on first use (``score`` needs no torch).
"""

from importlib import import_module

_EXPORTS = {
    "ModelPredictions": "runner",
    "Predictions": "predictions",
    "PredictionsError": "predictions",
    "PredictionsHeader": "predictions",
    "check_compatible": "runner",
    "dataset_ground_truth": "scoring",
    "evaluation_json": "results",
    "evenly_spaced": "runner",
    "format_table": "results",
    "manifest_sha256": "scoring",
    "predict": "runner",
    "predictions_header": "runner",
    "read_predictions": "predictions",
    "score_predictions": "scoring",
    "write_predictions": "predictions",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(f".{_EXPORTS[name]}", __name__), name)
