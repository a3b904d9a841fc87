"""Training recipes (model size + optimisation) per model kind, and ``fit``, the body of
``splt-bench train``.

* ``paper``: the reference recipe: 4 layers x 8 heads x 128 per network, AdamW at a constant
  1e-4, batch 256, about 19.5k updates on the toy data (SPLT: about 10 hours on 2 CPU cores);
  IQL: AdamW 3e-4 for the same number of updates.
* ``cpu`` (default): tuned to reach the paper's toy results in minutes on 2 cores: a narrower,
  shallower stack, a higher learning rate with warmup and cosine decay, fewer updates, bf16.
"""

from __future__ import annotations

import dataclasses
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np

from splt_bench import __version__
from splt_bench.data import load
from splt_bench.errors import SpltBenchError
from splt_bench.models.train import TrainConfig, finished_run, train
from splt_bench.tasks.registry import get_spec

_SMALL = dict(n_layer=2, n_head=4, n_embd=64)
_CPU = TrainConfig(updates=3000, lr=1e-3, warmup=200, schedule="cosine", bf16=True)
RECIPES: dict[str, dict[str, tuple[dict[str, Any], TrainConfig]]] = {
    "splt": {"paper": ({}, TrainConfig()), "cpu": (_SMALL, _CPU)},
    "bc": {"paper": ({}, TrainConfig()), "cpu": (_SMALL, _CPU)},
    "dt": {"paper": ({}, TrainConfig()), "cpu": (_SMALL, _CPU)},
    "tt": {"paper": ({}, TrainConfig(lr=6e-4, warmup=1000, schedule="cosine")),
           "cpu": (_SMALL, _CPU)},
    "iql": {"paper": ({}, TrainConfig(lr=3e-4, weight_decay=0.0, betas=(0.9, 0.999))),
            "cpu": ({}, TrainConfig(updates=10_000, lr=3e-4, weight_decay=0.0,
                                    betas=(0.9, 0.999)))},
}


def model_config(kind: str, task_id: str, obs_dim: int, act_dim: int,
                 overrides: dict[str, Any]):
    from splt_bench.models.checkpoint import model_kinds
    from splt_bench.models.splt import TASK_DEFAULTS

    _, cfg_cls = model_kinds()[kind]
    spec = get_spec(task_id)
    defaults = TASK_DEFAULTS.get(spec.backend, {}) if kind == "splt" else {}
    return cfg_cls(obs_dim=obs_dim, act_dim=act_dim, **{**defaults, **overrides})


def fit(kind: str, dataset_path: Path, seed: int, out: Path, recipe: str = "cpu",
        updates: int | None = None, bf16: bool | None = None, threads: int | None = None,
        progress: bool = True) -> dict[str, Any]:
    """Train ``kind`` on a dataset into ``out``; on a finished run of the same settings, return
    its metadata with ``already_trained`` (before the windows are built)."""
    from splt_bench.models.checkpoint import build

    if kind not in RECIPES:
        raise SpltBenchError(f"unknown model '{kind}' (known: {', '.join(RECIPES)})")
    if recipe not in RECIPES[kind]:
        raise SpltBenchError(f"unknown recipe '{recipe}' (known: {', '.join(RECIPES[kind])})")
    overrides, base = RECIPES[kind][recipe]
    changes: dict[str, Any] = {"seed": seed}
    if updates is not None:
        changes["updates"] = updates
    if bf16 is not None:
        changes["bf16"] = bf16
    if threads is not None:
        changes["threads"] = threads
    cfg = dataclasses.replace(base, **changes)
    dataset = load(dataset_path)
    spec = get_spec(dataset.task_id)
    mcfg = model_config(kind, spec.id, spec.obs_dim, spec.action_dim, overrides)
    import torch

    torch.manual_seed(seed)
    model = build(kind, dataclasses.asdict(mcfg), kind)
    returns = np.asarray(dataset.episode_table.column("return"))
    meta = {"kind": kind, "recipe": recipe, "task_id": spec.id, "task_sha256": spec.sha256,
            "dataset": {"id": dataset.dataset_id, "manifest_sha256": dataset.sha256,
                        "path": str(dataset_path)},
            "dataset_max_return": float(returns.max()),
            "training_seed": seed, "splt_bench_version": __version__,
            "torch_version": torch.__version__, "machine": platform.machine(),
            "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    done = finished_run(out, model, kind, cfg, meta)
    if done is not None:
        return {**done, "already_trained": True}
    windows = dataset.windows(mcfg.window, mcfg.gamma)
    if kind == "tt":
        model.fit_discretiser(windows)
    else:
        model.norm.set(dataset.stats(mcfg.gamma))
    return train(model, kind, windows, cfg, out, meta, progress)
