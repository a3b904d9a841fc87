"""The shared training loop: it only calls ``model.loss(batch)``.

AdamW with weight decay on Linear weights only, global-norm gradient clipping, a linear warmup
followed by a constant or cosine learning rate that is written into the optimiser at every update
(the reference computed a warmup but never applied it), optional bf16 autocast, a progress bar,
periodic checkpoints (``checkpoints/step-NNNNNN``, each written to a temp folder and renamed), and
resume from the latest one.
"""

from __future__ import annotations

import json
import shutil
import time
from collections.abc import Callable
from dataclasses import asdict, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from splt_bench.core.io import read_json
from splt_bench.models import checkpoint
from splt_bench.models.checkpoint import config_of
from splt_bench.models.config import (
    LEGACY_TRAIN,
    RUNTIME_ONLY,
    SAME_DISTRIBUTION,
    TrainConfig,
    with_defaults,
)
from splt_bench.models.gpt import param_groups, use_dropout_masks


def native_bf16() -> bool:
    """Whether this CPU computes bf16 natively (AVX512-BF16 or AMX). Elsewhere torch emulates
    bf16 autocast, and measured 7x slower than fp32 on an AVX2 machine (``bench planner``)."""
    cpu = getattr(torch, "cpu", None)
    return any(bool(getattr(cpu, name, lambda: False)())
               for name in ("_is_avx512_bf16_supported", "_is_amx_tile_supported"))


def _resume_identity(cfg: TrainConfig) -> dict[str, Any]:
    d = {k: v for k, v in asdict(cfg).items() if k not in (*RUNTIME_ONLY, "updates")}
    d["betas"] = list(d["betas"])
    return d


def _run_identity(model: torch.nn.Module, cfg: TrainConfig) -> dict[str, Any]:
    """What a training state must match to be resumed: the model config and the optimisation."""
    return json.loads(json.dumps({"model": config_of(model), **_resume_identity(cfg)}))


def finished_run(out: Path, model: torch.nn.Module, kind: str, cfg: TrainConfig,
                 meta: dict[str, Any]) -> dict[str, Any] | None:
    """The metadata of a finished run of these settings in ``out``; None when there is none.

    A finished checkpoint trained with other settings (model, optimisation, seed or dataset) is
    an error: training over it would lose it; one that differs only in ``SAME_DISTRIBUTION``
    settings (its dropout masks) is a finished run of this configuration. ``fit`` calls this
    before it builds the windows.
    """
    config_file, meta_file = out / "config.json", out / "train_meta.json"
    if not (config_file.is_file() and meta_file.is_file()):
        return None
    done_config = read_json(config_file, "checkpoint config")
    done_meta = read_json(meta_file, "checkpoint metadata")
    wanted = json.loads(json.dumps({"kind": kind, "model": config_of(model),
                                    "train": {**_resume_identity(cfg), "updates": cfg.updates},
                                    "dataset": meta.get("dataset")}))
    done_train = {k: v for k, v in {**LEGACY_TRAIN, **done_config.get("train", {})}.items()
                  if k not in (*RUNTIME_ONLY, *SAME_DISTRIBUTION)}
    wanted["train"] = {k: v for k, v in wanted["train"].items() if k not in SAME_DISTRIBUTION}
    found = {"kind": done_config.get("kind"),
             "model": with_defaults(type(model.cfg), done_config.get("model")),
             "train": done_train, "dataset": done_meta.get("dataset")}
    differing = [key for key in wanted if wanted[key] != found[key]]
    if differing:
        raise checkpoint.CheckpointError(
            f"{out}: already holds a finished checkpoint with another '{differing[0]}' "
            f"setting; pass another --out or remove it")
    return done_meta


Evaluate = Callable[[int, torch.nn.Module, dict[str, Any]], None]


def _evaluate(evaluate: Evaluate, done: int, model: torch.nn.Module, meta: dict[str, Any]
              ) -> None:
    state = torch.get_rng_state()
    model.eval()
    try:
        evaluate(done, model, meta)
    finally:
        model.train()
        torch.set_rng_state(state)


def train(model: torch.nn.Module, kind: str, windows: dict[str, np.ndarray], cfg: TrainConfig,
          out: Path, meta: dict[str, Any], progress: bool = True,
          evaluate: Evaluate | None = None, eval_every: int = 0, keep_every: int = 0
          ) -> dict[str, Any]:
    """Train ``model`` on ``windows`` and save the final checkpoint folder ``out``.

    ``evaluate(updates_done, model, meta)`` is called every ``eval_every`` updates and after
    the last one, with the model in eval mode; torch's global random state is restored after
    it, so the weights are those of a run without evaluations. ``keep_every`` keeps the weights
    every N updates before the last in ``out/snapshots/`` (for a curve scored afterwards).
    """
    if cfg.threads:
        torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    data = {k: torch.as_tensor(v) for k, v in windows.items()}
    n = len(data["mask"])
    optimiser = torch.optim.AdamW(param_groups(model, cfg.weight_decay), lr=cfg.lr,
                                  betas=cfg.betas)
    sampler = torch.Generator().manual_seed(cfg.seed)
    start, history = 0, []
    latest = checkpoint.latest_training_state(out)
    if latest is not None:     # an interrupted run continues with the dropout masks it began with
        stored = checkpoint.training_state_identity(latest)
        cfg = replace(cfg, **{k: stored[k] for k in SAME_DISTRIBUTION})
        start, history = checkpoint.load_training_state(
            latest, model, optimiser, sampler, kind, _run_identity(model, cfg))
    use_dropout_masks(model, cfg.dropout_masks)
    model.train()
    bar = tqdm(total=cfg.updates, initial=start, desc=f"train {kind}", unit="upd",
               disable=not progress, dynamic_ncols=True)
    started, logs = time.perf_counter(), {}
    for update in range(start, cfg.updates):
        lr = cfg.lr_at(update)
        for group in optimiser.param_groups:
            group["lr"] = lr
        idx = torch.randint(0, n, (cfg.batch_size,), generator=sampler)
        batch = {k: v[idx] for k, v in data.items()}
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=cfg.bf16):
            loss, logs = model.loss(batch)
        optimiser.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
        optimiser.step()
        if hasattr(model, "after_update"):       # e.g. IQL's soft target update
            model.after_update()
        logs["lr"] = optimiser.param_groups[0]["lr"]    # the learning rate the step used
        if update % 50 == 0 or update == cfg.updates - 1:
            history.append({"update": update, **logs})
            bar.set_postfix(loss=f"{logs['loss']:.3f}", lr=f"{lr:.1e}")
        bar.update(1)
        done = update + 1
        if evaluate is not None and eval_every and (done % eval_every == 0
                                                    or done == cfg.updates):
            _evaluate(evaluate, done, model, meta)
        if keep_every and done % keep_every == 0 and done < cfg.updates:
            checkpoint.save_snapshot(out, done, model)
        if done % cfg.checkpoint_every == 0 and done < cfg.updates:
            checkpoint.save_training_state(out, done, model, optimiser, sampler, kind,
                                           _run_identity(model, cfg), history)
    bar.close()
    model.eval()
    wall = time.perf_counter() - started
    meta = {**meta, "updates": cfg.updates, "train_wall_s_this_run": round(wall, 1),
            "final_logs": logs, "loss_history": history}
    checkpoint.save(out, model, kind, {"train": asdict(cfg)}, meta)
    shutil.rmtree(out / checkpoint.TRAINING_STATES, ignore_errors=True)
    return meta
