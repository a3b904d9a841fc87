"""``fit``, the body of ``splt-bench train``: a model kind's recipe (see
:mod:`splt_bench.models.registry`) on a dataset, with the task's model defaults."""

from __future__ import annotations

import dataclasses
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.io import exclusive
from splt_bench.core.versions import __version__
from splt_bench.data import load
from splt_bench.models import registry
from splt_bench.models.config import DROPOUT_MASKS, TrainConfig
from splt_bench.models.train import Evaluate, finished_run, native_bf16, train
from splt_bench.tasks.registry import get_spec


def model_config(kind: str, task_id: str, obs_dim: int, act_dim: int,
                 overrides: dict[str, Any]):
    _, cfg_cls = registry.kind(kind).classes()
    defaults = get_spec(task_id).model_defaults.get(kind, {})
    return cfg_cls(obs_dim=obs_dim, act_dim=act_dim, **{**defaults, **overrides})


def covering_window(mcfg, explicit: bool):
    """A config whose training windows cover what its agent reads at test time.

    SPLT's planner feeds its decoders ``history + horizon`` steps (``plan_steps``), with learned
    positions; positions past the training window never get a gradient, so a model trained on
    shorter windows plans its last steps on untrained positions. Training therefore uses
    ``window = max(window, history + horizon)`` unless ``--model window=`` sets it (how the
    checkpoints trained before this rule are reproduced); ``train`` then says so."""
    span = getattr(mcfg, "plan_steps", None)
    if span is None or mcfg.window >= span or explicit:
        return mcfg
    return dataclasses.replace(mcfg, window=span)


def return_range_scaled(mcfg, returns: np.ndarray, dataset_path: Path):
    """A config with ``reward_scale`` set from the data where it asks for a ``return_range``
    (IQL's D4RL rule: rewards x range / (max - min episode return))."""
    target = getattr(mcfg, "return_range", 0.0)
    if not target:
        return mcfg
    spread = float(returns.max() - returns.min()) if len(returns) else 0.0
    if not spread > 0.0:
        raise SpltBenchError(f"{dataset_path}: return_range = {target} needs episodes of "
                             "different returns (all have the same)")
    return dataclasses.replace(mcfg, reward_scale=target / spread)


def _checked_fields(kind: str, model_fields: dict[str, Any]) -> dict[str, Any]:
    """User-set model config fields: known, settable, and of their default's type (an integer
    is taken for a float)."""
    _, cfg_cls = registry.kind(kind).classes()
    known = {f.name: f.default for f in dataclasses.fields(cfg_cls)
             if f.name not in ("obs_dim", "act_dim")}
    checked = {}
    for name, value in model_fields.items():
        if name not in known:
            raise SpltBenchError(f"--model: '{name}' is not a {kind} model config field one can "
                                 f"set ({', '.join(sorted(known))})")
        want = type(known[name])
        if want is float and type(value) is int:
            value = float(value)
        if type(value) is not want:
            raise SpltBenchError(f"--model: {name} = {value!r} should be of type {want.__name__}")
        checked[name] = value
    return checked


def task_recipe(spec, kind: str, recipe: str, overrides: dict[str, Any], base: TrainConfig
                ) -> tuple[dict[str, Any], TrainConfig]:
    """A recipe with the task's ``[recipes.<recipe>.<kind>]`` settings on top: TrainConfig
    fields change the optimisation, the others the model config."""
    table = spec.recipe_overrides.get(recipe, {}).get(kind, {})
    train_fields = {f.name for f in dataclasses.fields(TrainConfig)} - {"seed", "extra"}
    try:
        base = dataclasses.replace(base, **{k: v for k, v in table.items() if k in train_fields})
    except TypeError as e:
        raise SpltBenchError(f"{spec.id}: recipes.{recipe}.{kind}: {e}") from None
    return {**overrides, **{k: v for k, v in table.items() if k not in train_fields}}, base


def fit(kind: str, dataset_path: Path, seed: int, out: Path, recipe: str = "cpu",
        updates: int | None = None, bf16: bool | None = None, threads: int | None = None,
        progress: bool = True, evaluate: Evaluate | None = None, eval_every: int = 0,
        model_fields: dict[str, Any] | None = None, dropout_masks: str | None = None,
        checkpoint_every: int | None = None, keep_every: int = 0) -> dict[str, Any]:
    """Train ``kind`` on a dataset into ``out``; on a finished run of the same settings, return
    its metadata with ``already_trained`` (before the windows are built). ``model_fields``
    override the model config (the task's ``[models.<kind>]`` values and the recipe's)."""
    from splt_bench.models.checkpoint import build

    overrides, base = registry.recipe(kind, recipe)
    dataset = load(dataset_path)
    spec = get_spec(dataset.task_id)
    overrides, base = task_recipe(spec, kind, recipe, overrides, base)
    user_fields = _checked_fields(kind, model_fields or {})
    overrides = {**overrides, **user_fields}
    changes: dict[str, Any] = {"seed": seed}
    if updates is not None:
        changes["updates"] = updates
    if bf16 is not None:
        changes["bf16"] = bf16
    elif base.bf16 and not native_bf16():
        changes["bf16"] = False     # a recipe's bf16 holds where the CPU computes it natively
    if threads is not None:
        changes["threads"] = threads
    if checkpoint_every is not None:     # runtime only: the run's result does not depend on it
        changes["checkpoint_every"] = checkpoint_every
    if dropout_masks is not None:
        if dropout_masks not in DROPOUT_MASKS:
            raise SpltBenchError(f"--dropout-masks {dropout_masks!r} should be one of "
                                 f"{', '.join(DROPOUT_MASKS)}")
        changes["dropout_masks"] = dropout_masks
    cfg = dataclasses.replace(base, **changes)
    mcfg = covering_window(model_config(kind, spec.id, spec.obs_dim, spec.action_dim, overrides),
                           "window" in user_fields)
    import torch

    returns = np.asarray(dataset.episode_table.column("return"))
    mcfg = return_range_scaled(mcfg, returns, dataset_path)
    torch.manual_seed(seed)
    model = build(kind, dataclasses.asdict(mcfg), kind)
    meta = {"kind": kind, "recipe": recipe, "task_id": spec.id, "task_sha256": spec.sha256,
            "dataset": {"id": dataset.dataset_id, "manifest_sha256": dataset.sha256,
                        "path": str(dataset_path)},
            "dataset_max_return": float(returns.max()),
            "training_seed": seed, "splt_bench_version": __version__,
            "torch_version": torch.__version__, "machine": platform.machine(),
            "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    if getattr(mcfg, "untrained_plan_steps", 0):
        meta["untrained_plan_steps"] = mcfg.untrained_plan_steps
    with exclusive(out, "training run"):
        done = finished_run(out, model, kind, cfg, meta)
        if done is not None:
            return {**done, "already_trained": True}
        windows = dataset.windows(mcfg.window, mcfg.gamma)
        if kind == "tt":
            model.fit_discretiser(windows)
        else:
            model.norm.set(dataset.stats(mcfg.gamma))
        return train(model, kind, windows, cfg, out, meta, progress, evaluate, eval_every,
                     keep_every)
