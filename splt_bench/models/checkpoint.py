"""Checkpoints: a folder of safetensors weights plus JSON; loading never unpickles.

    model.safetensors   weights and normalisation buffers
    config.json         {"kind": ..., "model": {...}, "train": {...}}
    train_meta.json     dataset id and manifest sha256, training seed, versions, loss history

Training states for resume live in ``checkpoints/step-NNNNNN/`` (model, optimiser and sampler
state, written into a temp folder that is renamed when complete). ``train --keep-every N`` also
keeps the weights every N updates in ``snapshots/step-NNNNNNN.safetensors``, for a learning curve
scored afterwards (``splt-bench curve``).
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.io import atomic_write, atomic_write_json, read_json
from splt_bench.models import registry
from splt_bench.models.config import LEGACY_TRAIN

TRAINING_STATES = "checkpoints"
SNAPSHOTS = "snapshots"
# bounds on a checkpoint's config, checked before anything is allocated (configs are untrusted)
MAX_INT_FIELD = 65536          # any integer model setting (dims, layers, window, bins, ...)
MAX_PARAMETERS = 500_000_000   # 2 GB of float32
MAX_CANDIDATES = 4096          # SPLT's c^(n_w + n_pi) latent pairs decoded per decision
FILES = ("model.safetensors", "config.json", "train_meta.json")


class CheckpointError(SpltBenchError):
    pass


def _state(model: torch.nn.Module) -> dict[str, torch.Tensor]:
    return {k: v.detach().contiguous().clone() for k, v in model.state_dict().items()}


def config_of(model: torch.nn.Module) -> dict[str, Any]:
    """A model's config as stored in config.json."""
    return dataclasses.asdict(model.cfg)


def save(out: Path, model: torch.nn.Module, kind: str, extra: dict[str, Any],
         meta: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / "model.safetensors", lambda tmp: save_file(_state(model), str(tmp)))
    atomic_write_json(out / "config.json", {"kind": kind, "model": config_of(model), **extra})
    atomic_write_json(out / "train_meta.json", meta)


def build(kind: str, model_cfg: dict[str, Any], where: str,
          expected_shapes: dict[str, tuple[int, ...]] | None = None,
          weights_file: str = "") -> torch.nn.Module:
    """The model of a config, after its bounds and (if given) the weight file's tensor shapes
    have been checked on the meta device, so a hostile config allocates nothing."""
    if kind not in registry.KINDS:
        raise CheckpointError(f"{where}: field 'kind' = {kind!r} is not one of "
                              f"{', '.join(registry.KINDS)}")
    model_cls, cfg_cls = registry.KINDS[kind].classes()
    names = {f.name for f in dataclasses.fields(cfg_cls)}
    unknown = sorted(set(model_cfg) - names)
    if unknown:
        raise CheckpointError(f"{where}: unknown model config field '{unknown[0]}' for {kind}")
    for name, value in model_cfg.items():
        if isinstance(value, bool) or not isinstance(value, int | float):
            continue
        if isinstance(value, float) and not abs(value) < 1e12:
            raise CheckpointError(f"{where}: model config field '{name}' = {value} is not a "
                                  "finite number")
        if isinstance(value, int) and not 0 <= value <= MAX_INT_FIELD:
            raise CheckpointError(f"{where}: model config field '{name}' = {value} should be "
                                  f"in [0, {MAX_INT_FIELD}]")
    if kind == "splt":
        c, n = model_cfg.get("c", 2), model_cfg.get("n_w", 2) + model_cfg.get("n_pi", 3)
        if c ** n > MAX_CANDIDATES:
            raise CheckpointError(f"{where}: c^(n_w + n_pi) = {c}^{n} latent pairs, more than "
                                  f"{MAX_CANDIDATES}")
    try:
        cfg = cfg_cls(**model_cfg)
        with torch.device("meta"):              # shapes and sizes without allocating
            shapes = {k: tuple(v.shape) for k, v in model_cls(cfg).state_dict().items()}
    except (TypeError, ValueError, AssertionError, RuntimeError) as e:
        raise CheckpointError(f"{where}: bad model config ({e})") from None
    count = sum(int(torch.Size(s).numel()) for s in shapes.values())
    if count > MAX_PARAMETERS:
        raise CheckpointError(f"{where}: the config gives {count:,} parameters, more than "
                              f"{MAX_PARAMETERS:,}")
    if expected_shapes is not None:
        for key, shape in shapes.items():
            if key not in expected_shapes:
                raise CheckpointError(f"{weights_file}: tensor '{key}' is missing")
            if expected_shapes[key] != shape:
                raise CheckpointError(f"{weights_file}: tensor '{key}' has shape "
                                      f"{expected_shapes[key]}, the config gives {shape}")
        extra = sorted(set(expected_shapes) - set(shapes))
        if extra:
            raise CheckpointError(f"{weights_file}: unexpected tensor '{extra[0]}'")
    return model_cls(cfg)


def load(path: Path, weights: Path | None = None
         ) -> tuple[torch.nn.Module, dict[str, Any], dict[str, Any]]:
    """(model in eval mode, config.json, train_meta.json) of a checkpoint folder; ``weights``
    loads another weights file of the same run (a snapshot) instead of its final weights."""
    path = Path(path)
    for name in FILES:
        if not (path / name).is_file():
            raise CheckpointError(f"{path / name}: missing from the checkpoint folder")
    if weights is not None and not Path(weights).is_file():
        raise CheckpointError(f"{weights}: no such weights file")
    config = read_json(path / "config.json", "checkpoint config")
    if not isinstance(config, dict) or not isinstance(config.get("model"), dict):
        raise CheckpointError(f"{path / 'config.json'}: field 'model' is missing")
    weights_file = str(path / "model.safetensors" if weights is None else weights)
    try:
        with safe_open(weights_file, "pt") as f:       # the header only: no tensor is read
            shapes = {k: tuple(f.get_slice(k).get_shape()) for k in f.keys()}  # noqa: SIM118
    except Exception as e:
        raise CheckpointError(f"{weights_file}: unreadable ({str(e)[:200]})") from None
    model = build(config.get("kind"), config["model"], str(path / "config.json"), shapes,
                  weights_file)
    try:
        weights = load_file(weights_file)
    except Exception as e:
        raise CheckpointError(f"{weights_file}: unreadable ({str(e)[:200]})") from None
    model.load_state_dict(weights)
    model.eval()
    return model, config, read_json(path / "train_meta.json", "checkpoint metadata")


def _optimiser_tensors(optimiser: torch.optim.Optimizer) -> tuple[dict[str, torch.Tensor],
                                                                   dict[str, Any]]:
    state = optimiser.state_dict()
    tensors = {f"{pid}.{name}": value.contiguous() for pid, entry in state["state"].items()
               for name, value in entry.items() if torch.is_tensor(value)}
    return tensors, {"param_groups": state["param_groups"]}


def save_training_state(out: Path, update: int, model: torch.nn.Module,
                        optimiser: torch.optim.Optimizer, sampler: torch.Generator, kind: str,
                        identity: dict[str, Any], history: list[dict[str, Any]]) -> None:
    root = out / TRAINING_STATES
    root.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".step-", dir=root))
    try:
        save_file(_state(model), str(tmp / "model.safetensors"))
        tensors, groups = _optimiser_tensors(optimiser)
        tensors["sampler_state"] = sampler.get_state()
        tensors["torch_rng_state"] = torch.get_rng_state()
        save_file(tensors, str(tmp / "optimiser.safetensors"))
        (tmp / "state.json").write_text(json.dumps(
            {"update": update, "kind": kind, "identity": identity, "history": history, **groups}))
        os.replace(tmp, root / f"step-{update:07d}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for old in sorted(root.glob("step-*"))[:-2]:
        shutil.rmtree(old, ignore_errors=True)


def save_snapshot(out: Path, update: int, model: torch.nn.Module) -> None:
    """Keep the weights after ``update`` updates in ``out/snapshots/`` (atomic)."""
    atomic_write(out / SNAPSHOTS / f"step-{update:07d}.safetensors",
                 lambda tmp: save_file(_state(model), str(tmp)))


def snapshots(out: Path) -> list[tuple[int, Path]]:
    """(updates, weights file) of a run's snapshots, in order of updates."""
    found = []
    for path in sorted((Path(out) / SNAPSHOTS).glob("step-*.safetensors")):
        digits = path.name[len("step-"):-len(".safetensors")]
        if not digits.isdigit():
            raise CheckpointError(f"{path}: not a snapshot name (step-NNNNNNN.safetensors)")
        found.append((int(digits), path))
    return found


def latest_training_state(out: Path) -> Path | None:
    states = sorted((out / TRAINING_STATES).glob("step-*")) if out.exists() else []
    return states[-1] if states else None


def _identity(state: Any, path: Path) -> dict[str, Any]:
    identity = state.get("identity") if isinstance(state, dict) else None
    if not isinstance(identity, dict):
        raise CheckpointError(f"{path}: a training state without its settings; use another "
                              "--out or delete the folder")
    return {**LEGACY_TRAIN, **identity}


def training_state_identity(path: Path) -> dict[str, Any]:
    """The settings a training state was saved under (model config and optimisation), with the
    settings that older states lack at the values they trained with (``LEGACY_TRAIN``)."""
    return _identity(read_json(path / "state.json", "training state"), path)


def load_training_state(path: Path, model: torch.nn.Module, optimiser: torch.optim.Optimizer,
                        sampler: torch.Generator, kind: str,
                        identity: dict[str, Any]) -> tuple[int, list[dict[str, Any]]]:
    state = json.loads((path / "state.json").read_text())
    if state["kind"] != kind or _identity(state, path) != identity:
        raise CheckpointError(f"{path}: a training run with another config; use another --out "
                              "or delete the folder")
    model.load_state_dict(load_file(str(path / "model.safetensors")))
    tensors = load_file(str(path / "optimiser.safetensors"))
    sampler.set_state(tensors.pop("sampler_state"))
    torch.set_rng_state(tensors.pop("torch_rng_state"))
    per_param: dict[int, dict[str, torch.Tensor]] = {}
    for key, value in tensors.items():
        pid, name = key.split(".", 1)
        per_param.setdefault(int(pid), {})[name] = value
    optimiser.load_state_dict({"state": per_param, "param_groups": state["param_groups"]})
    return state["update"], state["history"]
