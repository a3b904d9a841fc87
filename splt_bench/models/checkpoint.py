"""Checkpoints: a folder of safetensors weights plus JSON; loading never unpickles.

    model.safetensors   weights and normalisation buffers
    config.json         {"kind": ..., "model": {...}, "train": {...}}
    train_meta.json     dataset id and manifest sha256, training seed, versions, loss history

Training states for resume live in ``checkpoints/step-NNNNNN/`` (model, optimiser and sampler
state, written into a temp folder that is renamed when complete).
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
from safetensors.torch import load_file, save_file

from splt_bench.errors import SpltBenchError
from splt_bench.io import atomic_write, atomic_write_json, read_json

TRAINING_STATES = "checkpoints"
FILES = ("model.safetensors", "config.json", "train_meta.json")


class CheckpointError(SpltBenchError):
    pass


def model_kinds() -> dict[str, tuple[type, type]]:
    """kind -> (model class, config dataclass)."""
    from splt_bench.models.bc import BC, BCConfig
    from splt_bench.models.dt import DT, DTConfig
    from splt_bench.models.iql import IQL, IQLConfig
    from splt_bench.models.splt import SPLT, SPLTConfig
    from splt_bench.models.tt import TT, TTConfig

    return {"splt": (SPLT, SPLTConfig), "bc": (BC, BCConfig), "dt": (DT, DTConfig),
            "tt": (TT, TTConfig), "iql": (IQL, IQLConfig)}


def _state(model: torch.nn.Module) -> dict[str, torch.Tensor]:
    return {k: v.detach().contiguous().clone() for k, v in model.state_dict().items()}


def save(out: Path, model: torch.nn.Module, kind: str, extra: dict[str, Any],
         meta: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / "model.safetensors", lambda tmp: save_file(_state(model), str(tmp)))
    atomic_write_json(out / "config.json", {"kind": kind, "model": model.config_dict(), **extra})
    atomic_write_json(out / "train_meta.json", meta)


def build(kind: str, model_cfg: dict[str, Any], where: str) -> torch.nn.Module:
    kinds = model_kinds()
    if kind not in kinds:
        raise CheckpointError(f"{where}: field 'kind' = {kind!r} is not one of "
                              f"{', '.join(kinds)}")
    model_cls, cfg_cls = kinds[kind]
    names = {f.name for f in dataclasses.fields(cfg_cls)}
    unknown = sorted(set(model_cfg) - names)
    if unknown:
        raise CheckpointError(f"{where}: unknown model config field '{unknown[0]}' for {kind}")
    try:
        return model_cls(cfg_cls(**model_cfg))
    except (TypeError, ValueError, AssertionError) as e:
        raise CheckpointError(f"{where}: bad model config ({e})") from None


def load(path: Path) -> tuple[torch.nn.Module, dict[str, Any], dict[str, Any]]:
    """(model in eval mode, config.json, train_meta.json) of a checkpoint folder."""
    path = Path(path)
    for name in FILES:
        if not (path / name).is_file():
            raise CheckpointError(f"{path / name}: missing from the checkpoint folder")
    config = read_json(path / "config.json", "checkpoint config")
    if not isinstance(config.get("model"), dict):
        raise CheckpointError(f"{path / 'config.json'}: field 'model' is missing")
    model = build(config.get("kind"), config["model"], str(path / "config.json"))
    try:
        weights = load_file(str(path / "model.safetensors"))
    except Exception as e:
        raise CheckpointError(f"{path / 'model.safetensors'}: unreadable ({e})") from None
    expected = model.state_dict()
    for key, tensor in expected.items():
        if key not in weights:
            raise CheckpointError(f"{path / 'model.safetensors'}: tensor '{key}' is missing")
        if weights[key].shape != tensor.shape:
            raise CheckpointError(f"{path / 'model.safetensors'}: tensor '{key}' has shape "
                                  f"{tuple(weights[key].shape)}, the config gives "
                                  f"{tuple(tensor.shape)}")
    extra = sorted(set(weights) - set(expected))
    if extra:
        raise CheckpointError(f"{path / 'model.safetensors'}: unexpected tensor '{extra[0]}'")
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


def latest_training_state(out: Path) -> Path | None:
    states = sorted((out / TRAINING_STATES).glob("step-*")) if out.exists() else []
    return states[-1] if states else None


def load_training_state(path: Path, model: torch.nn.Module, optimiser: torch.optim.Optimizer,
                        sampler: torch.Generator, kind: str,
                        identity: dict[str, Any]) -> tuple[int, list[dict[str, Any]]]:
    state = json.loads((path / "state.json").read_text())
    if state["kind"] != kind or state["identity"] != identity:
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
