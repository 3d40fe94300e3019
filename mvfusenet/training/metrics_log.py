"""Every scalar of a run, twice: TensorBoard event files (``RUN/tensorboard/``) and ``RUN/metrics.csv``.

metrics.csv is long format, one scalar per row, so that validation rows (every K steps) and training
rows (every few steps) share one file without empty columns:

    step,phase,elapsed_s,name,value
    10,pretrain,21.4,loss/total,5.9213

Names: ``loss/{total,classification,box,trajectory}``, ``train/{lr,grad_norm,samples_per_s,data_wait}``,
``val/{class}/ap@{iou}``, ``val/{class}/l2@{t}s`` (m), ``val/mean_ap``. A resumed run first drops the
rows after the step it resumes from, so the file reads as if the run had never stopped.
"""

from __future__ import annotations

import csv
from pathlib import Path

from simlidar.errors import InputError

__all__ = ["CSV_COLUMNS", "MetricsLog", "read_metrics"]

CSV_COLUMNS = ("step", "phase", "elapsed_s", "name", "value")


class MetricsLog:
    """Appends scalars to RUN/metrics.csv and RUN/tensorboard/; a no-op when ``enabled`` is False (the
    ranks other than 0)."""

    def __init__(self, run: Path, enabled: bool = True, resume_step: int | None = None):
        self.enabled = enabled
        self.path = Path(run) / "metrics.csv"
        self._writer = None
        if not enabled:
            return
        if resume_step is not None and self.path.is_file():
            rows = [r for r in read_metrics(self.path) if int(r["step"]) <= resume_step]
            self._rewrite(rows)
        elif not self.path.is_file() or resume_step is None:
            self._rewrite([])
        from torch.utils.tensorboard import SummaryWriter

        # purge_step hides the events written after the resumed step by the run that stopped
        self._writer = SummaryWriter(
            str(Path(run) / "tensorboard"), purge_step=None if resume_step is None else resume_step + 1
        )
        self._file = self.path.open("a", newline="", encoding="utf-8")
        self._csv = csv.writer(self._file)

    def _rewrite(self, rows: list[dict]) -> None:
        tmp = self.path.with_name(self.path.name + ".tmp")
        with tmp.open("w", newline="", encoding="utf-8") as f:
            w = csv.DictWriter(f, fieldnames=CSV_COLUMNS)
            w.writeheader()
            w.writerows(rows)
        tmp.replace(self.path)

    def log(self, step: int, phase: str, elapsed_s: float, scalars: dict[str, float]) -> None:
        if not self.enabled:
            return
        for name, value in scalars.items():
            self._csv.writerow([step, phase, f"{elapsed_s:.3f}", name, f"{float(value):.9g}"])
            self._writer.add_scalar(name, float(value), step)
        self._file.flush()

    def close(self) -> None:
        if self._writer is not None:
            self._writer.close()
            self._file.close()
            self._writer = None


def read_metrics(path: str | Path) -> list[dict]:
    """The rows of a metrics.csv as dicts (strings, as written)."""
    with Path(path).open(newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        if tuple(reader.fieldnames or ()) != CSV_COLUMNS:
            raise InputError(f"{path}: not a metrics.csv (columns {reader.fieldnames}, expected {list(CSV_COLUMNS)})")
        return list(reader)
