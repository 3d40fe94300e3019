"""Evaluating MVFuseNet: running it over a dataset, the predictions file, scoring, the paper's tables.

``mvfusenet eval`` = ``runner.predict`` + ``metrics.evaluate``; ``mvfusenet score`` =
``predictions.read_predictions`` + ``scoring.score_predictions`` (docs/evaluation.md). The names below
load on first use (``score`` needs no torch).
"""

from .._lazy import lazy_exports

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


__getattr__ = lazy_exports(__name__, _EXPORTS)
