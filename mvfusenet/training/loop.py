"""``train(options)``: the paper's recipe (Sec. 4.2) from datasets to checkpoints.

1. Every dataset is opened and checked against the model before any compute; the run directory must be
   new, or hold the run being resumed with the same options.
2. The training datasets' frames are cached once (``frame_cache``), and windows are drawn in the order of
   ``sampling.GlobalBatches`` by DataLoader workers, augmented by the paper's random rigid transform.
3. Two phases when ``rroi``: the detector without the rotated ROI for ``pretrain_fraction`` of the steps,
   then the RROI model warm-started from it (every tensor but the vehicle trajectory head), each phase
   with its own cosine schedule lr -> end_lr and a fresh Adam.
4. Scalars every 10 steps to metrics.csv and TensorBoard; validation (AP, L2 on the ``val`` dataset)
   every ``val_every`` steps and at the end of each phase; ``best.pt`` at the best ``val/mean_ap``;
   ``last.pt`` (model, optimiser, scaler, step, plan, RNG, options) every ``checkpoint_every`` steps,
   at the end and on SIGINT/SIGTERM; with ``keep_every``, the model of every such step in ``steps/``.

A run resumed from last.pt continues exactly: the data order and augmentation are functions of the seed
and the step, every state is restored, and on the CPU with the same world size the final weights equal
those of a run never interrupted, bit for bit.

With ``minutes`` the step count is not known in advance: the first ``PROBE_STEPS`` steps run at the
starting learning rate while their pace (loader included, the first two left out) and that of a
validation batch are measured;
the steps that then fit the budget are fixed (and stored in last.pt), and the cosine spans the rest.
The budget counts the training steps and validations; the one-time frame caching is before it.
"""

from __future__ import annotations

import math
import signal
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

import simlidar.dataset
from simlidar.errors import InputError

from ..checkpoint import load_checkpoint, model_from, save_checkpoint, warm_start
from ..config import MVFuseNetConfig
from ..data import WindowDataset, collate
from ..evaluation.runner import check_compatible, evenly_spaced, predict
from ..metrics import Evaluation, evaluate
from ..model.mvfusenet import MVFuseNet
from .distributed import Distributed
from .frame_cache import FrameCache
from .metrics_log import MetricsLog
from .options import TrainOptions
from .sampling import GlobalBatches
from .step import CosineSchedule, make_optimizer, train_step, unwrap

__all__ = ["PROBE_STEPS", "Phase", "TrainSummary", "train", "validation_scalars"]

PROBE_STEPS = 10
PROBE_WARMUP = 2
LOG_EVERY = 10
STATE_KIND = "mvfusenet-training-state"


@dataclass(frozen=True)
class Phase:
    """name: "pretrain", "rroi" or "train"; config: its model's; start, stop: its global steps."""

    name: str
    config: MVFuseNetConfig
    start: int
    stop: int


@dataclass(frozen=True)
class TrainSummary:
    """run: RUN; step: the last step done; total_steps; interrupted: stopped before total_steps;
    best: {"metric", "value", "step"} of best.pt (None before any validation); last: the last validation
    (rank 0's); main: this process is rank 0."""

    run: Path
    step: int
    total_steps: int
    interrupted: bool
    best: dict | None
    last: Evaluation | None
    main: bool = True


class TrainingWindows(torch.utils.data.Dataset):
    """The windows of several datasets as one, keyed ``(epoch, k)`` (``sampling.GlobalBatches``)."""

    def __init__(self, parts: Sequence[WindowDataset]):
        self.parts = list(parts)
        self.offsets = np.cumsum([0] + [len(p) for p in self.parts])

    def __len__(self) -> int:
        return int(self.offsets[-1])

    def __getitem__(self, key):
        epoch, k = key
        d = int(np.searchsorted(self.offsets, k, side="right") - 1)
        return self.parts[d][(epoch, k - int(self.offsets[d]))]


def _ignore_sigint(_worker: int) -> None:
    # Ctrl-C goes to the whole process group; the main process saves and stops, the workers carry on.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def validation_scalars(evaluation: Evaluation) -> dict[str, float]:
    """``val/{class}/ap@{iou}``, ``val/{class}/l2@{t}s`` (m) and ``val/mean_ap`` (NaN values left out)."""
    out = {}
    for semantic, m in evaluation.classes.items():
        name = semantic.name.lower()
        out |= {f"val/{name}/ap@{t:g}": v for t, v in m.ap.items()}
        out |= {f"val/{name}/l2@{h:g}s": v for h, v in m.l2.items()}
    out["val/mean_ap"] = evaluation.mean_ap()
    return {k: v for k, v in out.items() if not math.isnan(v)}


class _Interrupt:
    """SIGINT / SIGTERM set a flag the loop checks between steps; a second SIGINT stops at once."""

    def __init__(self) -> None:
        self.flag = False
        self._old = {}

    def __enter__(self) -> _Interrupt:
        for sig in (signal.SIGINT, signal.SIGTERM):
            self._old[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, _frame) -> None:
        if self.flag and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.flag = True

    def __exit__(self, *exc) -> None:
        for sig, old in self._old.items():
            signal.signal(sig, old)


class _Trainer:
    def __init__(self, opts: TrainOptions, dist: Distributed):
        self.opts, self.dist = opts, dist
        self.config = opts.model_config()
        self.out = Path(opts.out)
        self.train_sets = [simlidar.dataset.open(p) for p in opts.data]
        self.val_set = simlidar.dataset.open(opts.val)
        elevation = self.train_sets[0].sensor.elevation
        for path, ds in [*zip(opts.data, self.train_sets, strict=True), (opts.val, self.val_set)]:
            check_compatible(self.config, ds, str(path))
            if not np.allclose(ds.sensor.elevation, elevation, atol=1e-9):
                raise InputError(f"{path}: its beam elevations differ from {opts.data[0]}'s (one model, one sensor)")
        self.elevation = np.asarray(elevation, dtype=np.float64)
        self.state = None
        last = self.out / "last.pt"
        if opts.resume:
            if not last.is_file():
                raise InputError(f"--resume: {self.out} holds no last.pt to resume from")
            ckpt = load_checkpoint(last)
            if ckpt.extra.get("kind") != STATE_KIND:
                raise InputError(f"{last}: not a training state (a model checkpoint without the run's state)")
            differ = opts.differences(ckpt.extra["options"])
            if differ:
                raise InputError(f"--resume: {self.out} was started with other {', '.join(differ)}")
            self.state = ckpt
        elif self.out.exists() and (not self.out.is_dir() or any(self.out.iterdir())):
            # A run stopped before its first checkpoint left only its options and logs: start it afresh.
            started_only = (self.out / "options.json").is_file() and not any(
                (self.out / name).exists() for name in ("last.pt", "best.pt")
            )
            if not started_only:
                raise InputError(
                    f"{self.out} exists and is not empty: pass --resume to continue its run, or a new --out"
                )
        self.val_windows = WindowDataset(self.val_set, self.elevation, self.config)
        if len(self.val_windows) == 0:
            raise InputError(f"{opts.val}: no window of {self.config.num_sweeps} consecutive frames to validate on")
        self.val_keys = evenly_spaced(len(self.val_windows), opts.val_frames)
        self.log: MetricsLog | None = None
        self.best = None if self.state is None else self.state.extra.get("best")
        self.last_eval: Evaluation | None = None
        self.started = time.perf_counter()
        self.elapsed_before = 0.0 if self.state is None else float(self.state.extra["elapsed_s"])

    # -- set-up --------------------------------------------------------------------------------------------

    def windows(self) -> TrainingWindows:
        caches = []
        for k, ds in enumerate(self.train_sets):
            # rank 0 builds, the others then open what it built
            if not self.dist.is_main:
                self.dist.barrier()
            bar = self._bar(len(ds), f"caching frames of {self.opts.data[k]}") if self.dist.is_main else None
            cache = FrameCache.open_or_build(ds, self.opts.cache, self.opts.workers, bar.update if bar else None)
            if bar is not None:
                bar.close()
            if self.dist.is_main:
                self.dist.barrier()
            caches.append(cache)
        parts = [WindowDataset(c, self.elevation, self.config, augment=True, seed=self.opts.seed) for c in caches]
        windows = TrainingWindows(parts)
        if len(windows) < self.opts.batch_size:
            raise InputError(f"{len(windows)} training windows cannot fill one batch of {self.opts.batch_size}")
        return windows

    def _bar(self, total: int, desc: str):
        from tqdm import tqdm

        return tqdm(total=total, desc=desc, unit="frame", dynamic_ncols=True, disable=self.opts.quiet, file=sys.stderr)

    def phases(self, total: int) -> list[Phase]:
        if not self.opts.rroi:
            return [Phase("train", self.config, 0, total)]
        split = min(max(round(self.opts.pretrain_fraction * total), 1), total - 1) if total > 1 else total
        return [
            Phase("pretrain", self.config.with_variant(rroi=False), 0, split),
            Phase("rroi", self.config, split, total),
        ]

    def build_model(self, phase: Phase, previous: MVFuseNet | None) -> MVFuseNet:
        # Seeded per phase, so a resumed run initialises exactly as the uninterrupted one did.
        torch.manual_seed(self.opts.seed + (0 if phase.start == 0 else 1))
        model = MVFuseNet(phase.config, self.elevation)
        if previous is not None:
            warm_start(model, previous.state_dict())
        return model

    # -- checkpoints ---------------------------------------------------------------------------------------

    def save_last(self, model, optimizer, scaler, step: int, plan: dict) -> None:
        if not self.dist.is_main:
            return
        extra = {
            "kind": STATE_KIND,
            "optimizer": optimizer.state_dict(),
            "scaler": scaler.state_dict() if scaler is not None else None,
            "plan": plan,
            "rng": {"torch": torch.get_rng_state()},
            "best": self.best,
            "options": self.opts.to_json(),
            "elapsed_s": self.elapsed(),
        }
        save_checkpoint(self.out / "last.pt", unwrap(model), step, extra)

    def keep(self, model, step: int, phase: Phase) -> None:
        """The model of global step ``step`` as ``steps/step-NNNNNN.pt`` (weights and config only)."""
        if self.dist.is_main:
            (self.out / "steps").mkdir(exist_ok=True)
            extra = {"kind": "mvfusenet-step", "phase": phase.name}
            save_checkpoint(self.out / "steps" / f"step-{step:06d}.pt", unwrap(model), step, extra)

    def elapsed(self) -> float:
        return self.elapsed_before + time.perf_counter() - self.started

    # -- validation ----------------------------------------------------------------------------------------

    def validate(self, model, step: int, phase: Phase) -> None:
        if self.dist.is_main:
            m = unwrap(model)
            result = predict(
                m, self.val_windows, self.val_keys, batch_size=self.opts.batch_size, workers=self.opts.workers,
                device=self.dist.device, precision=self.opts.resolved_precision,
            )  # fmt: skip
            ev = evaluate(result.detections, result.ground_truth, dt=m.config.sweep_period_s)
            self.last_eval = ev
            scalars = validation_scalars(ev)
            self.log.log(step, phase.name, self.elapsed(), scalars)
            value = scalars.get("val/mean_ap", float("nan"))
            if not math.isnan(value) and (self.best is None or value > self.best["value"]):
                self.best = {"metric": "val/mean_ap", "value": value, "step": step, "phase": phase.name}
                extra = {"kind": "mvfusenet-best", "best": self.best, "val_frames": len(self.val_keys)}
                save_checkpoint(self.out / "best.pt", m, step, extra)
        self.dist.barrier()

    # -- the run -------------------------------------------------------------------------------------------

    def run(self) -> TrainSummary:
        opts, dist = self.opts, self.dist
        if dist.is_main:
            self.out.mkdir(parents=True, exist_ok=True)
            if self.state is None:
                (self.out / "options.json").write_text(opts.to_json() + "\n", encoding="utf-8")
        windows = self.windows()
        step = 0 if self.state is None else self.state.step
        plan = self.state.extra["plan"] if self.state is not None else None
        if plan is None and opts.steps is not None:
            plan = {"total_steps": opts.steps, "probe_steps": 0}
        self.log = MetricsLog(self.out, enabled=dist.is_main, resume_step=None if self.state is None else step)
        self.started = time.perf_counter()
        precision = opts.resolved_precision
        scaler = torch.amp.GradScaler("cuda") if precision == "fp16" else None
        # Until a minutes budget is planned the loader runs open-ended; the loop stops consuming it.
        stop = plan["total_steps"] if plan is not None else sys.maxsize
        sampler = GlobalBatches(len(windows), opts.batch_size, opts.seed, step, stop, dist.rank, dist.world)
        loader = torch.utils.data.DataLoader(
            windows, batch_sampler=sampler, num_workers=opts.workers, collate_fn=collate,
            pin_memory=dist.device.type == "cuda", worker_init_fn=_ignore_sigint,
            prefetch_factor=4 if opts.workers else None,
        )  # fmt: skip
        batches = iter(loader)
        previous = None
        interrupted = False
        bar = self._progress(step, plan["total_steps"] if plan else None)
        with _Interrupt() as interrupt:
            while plan is None or step < plan["total_steps"]:
                phase = self._phase_at(step, plan)
                model, optimizer = self._phase_model(phase, step, previous)
                tick, seen, wait = time.perf_counter(), 0, 0.0
                while step < phase.stop:
                    if dist.any_flag(interrupt.flag) or (opts.stop_after is not None and step >= opts.stop_after):
                        interrupted = True
                        break
                    t0 = time.perf_counter()
                    batch = next(batches).to(dist.device, non_blocking=True)
                    wait += time.perf_counter() - t0
                    lr = self._lr(step, phase, plan)
                    result = train_step(model, optimizer, batch, lr=lr, precision=precision, scaler=scaler)
                    step += 1
                    seen += opts.batch_size
                    if bar is not None:
                        bar.update(1)
                        rate = seen / max(time.perf_counter() - tick, 1e-9)
                        bar.set_postfix(
                            loss=f"{float(result.losses.total):.3f}", lr=f"{lr:.2e}", samples_s=f"{rate:.2f}"
                        )
                    if step % LOG_EVERY == 0 or step == 1:
                        span = max(time.perf_counter() - tick, 1e-9)
                        losses = result.losses
                        self.log.log(step, phase.name, self.elapsed(), {
                            "loss/total": losses.total, "loss/classification": losses.classification,
                            "loss/box": losses.box, "loss/trajectory": losses.trajectory, "train/lr": lr,
                            "train/grad_norm": result.grad_norm, "train/samples_per_s": seen / span,
                            "train/data_wait": wait / span,
                        })  # fmt: skip
                        tick, seen, wait = time.perf_counter(), 0, 0.0
                    if plan is None and step == PROBE_WARMUP:
                        probe_start = time.perf_counter()
                    if plan is None and step == PROBE_STEPS:
                        plan = self._plan(step, model, (time.perf_counter() - probe_start) / (step - PROBE_WARMUP))
                        phase = self._phase_at(step - 1, plan)
                        if bar is not None:
                            bar.total = plan["total_steps"]
                            bar.refresh()
                    at_end = step == phase.stop
                    checkpoint = plan is not None and (at_end or step % opts.checkpoint_every == 0)
                    if at_end or (opts.val_every and step % opts.val_every == 0):
                        if checkpoint:  # the steps are safe before validation, whatever happens there
                            self.save_last(model, optimizer, scaler, step, plan)
                        self.validate(model, step, phase)
                    if checkpoint:
                        self.save_last(model, optimizer, scaler, step, plan)
                    if self.opts.keep_every and step % self.opts.keep_every == 0:
                        self.keep(model, step, phase)
                if interrupted:
                    if plan is not None:
                        self.save_last(model, optimizer, scaler, step, plan)
                    break
                previous = unwrap(model)
        if bar is not None:
            bar.close()
        del batches
        self.log.close()
        total = plan["total_steps"] if plan is not None else step
        return TrainSummary(self.out, step, total, interrupted, self.best, self.last_eval, dist.is_main)

    def _phase_at(self, step: int, plan: dict | None) -> Phase:
        """The phase that runs step ``step`` (0-based); before a minutes budget is planned, the first phase
        without an end."""
        if plan is None:
            first = self.phases(2)[0]
            return Phase(first.name, first.config, 0, sys.maxsize)
        return next(p for p in self.phases(plan["total_steps"]) if p.start <= step < p.stop)

    def _lr(self, step: int, phase: Phase, plan: dict | None) -> float:
        """The start rate during the probe steps, then the phase's cosine over its remaining steps."""
        if plan is None or step < plan["probe_steps"]:
            return self.opts.lr
        first = max(phase.start, plan["probe_steps"])
        return CosineSchedule(max(phase.stop - first, 1), self.opts.lr, self.opts.end_lr)(step - first)

    def _progress(self, step: int, total: int | None):
        if not self.dist.is_main or self.opts.quiet:
            return None
        from tqdm import tqdm

        return tqdm(total=total, initial=step, desc=f"training {self.out}", unit="step", dynamic_ncols=True,
                    file=sys.stderr)  # fmt: skip

    def _phase_model(self, phase: Phase, step: int, previous: MVFuseNet | None):
        """The phase's model and optimiser at ``step``: restored from last.pt, or new (warm-started from the
        previous phase's model at a phase boundary)."""
        opts, dist = self.opts, self.dist
        optimizer_state = None
        if self.state is not None:
            saved = model_from(self.state, self.out / "last.pt")
            if saved.config == phase.config:
                model, optimizer_state = saved, self.state.extra["optimizer"]
            else:  # last.pt holds the pre-trained model of the phase before: warm-start from it
                model = self.build_model(phase, saved)
            self.state = None
        else:
            model = self.build_model(phase, previous)
        model = model.to(dist.device)
        optimizer = make_optimizer(model, opts.lr)
        if optimizer_state is not None:
            optimizer.load_state_dict(optimizer_state)
        if dist.active:
            model = torch.nn.parallel.DistributedDataParallel(
                model, device_ids=[dist.local_rank] if dist.device.type == "cuda" else None,
                find_unused_parameters=True,  # a batch without bikes leaves the bike head idle
            )  # fmt: skip
        if opts.compile:
            inner = unwrap(model)
            inner.encode = torch.compile(inner.encode)
        return model, optimizer

    def _plan(self, step: int, model, per_step: float) -> dict:
        """The step count that fits ``minutes``, from the pace of the probe steps (after the first
        ``PROBE_WARMUP``, which start the loader and warm the kernels; loader and logging included) and
        of a validation batch."""
        opts = self.opts
        m = unwrap(model)
        t0 = time.perf_counter()
        keys = self.val_keys[: opts.batch_size]
        predict(m, self.val_windows, keys, batch_size=opts.batch_size, device=self.dist.device,
                precision=opts.resolved_precision)  # fmt: skip
        per_val_window = (time.perf_counter() - t0) / len(keys)
        remaining = opts.minutes * 60.0 - self.elapsed()
        total = step + max(int(remaining / per_step), 0)
        for _ in range(3):  # validations cost steps, and fewer steps mean fewer validations
            validations = (2 if opts.rroi else 1) + (total // opts.val_every if opts.val_every else 0)
            total = step + max(int((remaining - validations * len(self.val_keys) * per_val_window) / per_step), 0)
        # the probe steps must lie in the first phase, and every phase needs a step
        least = math.ceil((step + 1) / opts.pretrain_fraction) + 1 if opts.rroi else step + 1
        total = self.dist.min_int(max(total, least))
        self.log.log(step, "plan", self.elapsed(), {"plan/total_steps": total, "plan/seconds_per_step": per_step,
                                                    "plan/seconds_per_val_frame": per_val_window})  # fmt: skip
        return {"total_steps": total, "probe_steps": step}


def train(options: TrainOptions) -> TrainSummary:
    """Run (or resume) a training run; see the module docstring."""
    if options.threads:
        torch.set_num_threads(options.threads)
    dist = Distributed.from_env(options.device)
    try:
        summary = _Trainer(options, dist).run()
        # Every rank leaves together: a rank that tore its process group down while rank 0 still wrote
        # last.pt was seen to abort at exit (gloo's threads, "terminate called without an active exception").
        dist.barrier()
        return summary
    finally:
        dist.close()
