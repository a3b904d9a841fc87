"""Resolve ``--agent`` strings into agents.

Forms, tried in this order:

* a built-in name with ``:key=value`` parameters: ``autopilot:z_p=0.4``, ``random``,
  ``constant:action=1.0`` (a comma list for several action dims);
* a trained checkpoint folder, or the name of a reference checkpoint shipped with the package
  (``splt-toy-reference``), with agent options: ``runs/splt-s0:planner=max``;
* ``d3rlpy:path=MODEL.d3`` or ``torchscript:path=POLICY.pt``: a policy saved by another tool
  (:mod:`splt_bench.agents.adapters`; loading it runs its author's code, like a factory);
* ``package.module:factory[:key=value...]``: ``factory(**params)`` returns a
  :class:`~splt_bench.core.agents.Agent` (called once per episode) or a batched agent.

This module builds the agent in the calling process. Checkpoint and factory agents are user
code and untrusted files: the harness builds them in its worker process
(:func:`splt_bench.harness.isolation.load_agent`, where :func:`is_user_agent`); built-in agents
run in the harness's process. Every numeric agent parameter with a known meaning is
range-checked here (:data:`PARAM_RANGES`).
"""

from __future__ import annotations

import importlib
import inspect
import math
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from splt_bench.agents.builtin import ADAPTER_NAMES, BUILTIN_NAMES, builder
from splt_bench.core.agents import PerEpisodeAgents
from splt_bench.core.errors import AgentSpecError
from splt_bench.tasks.spec import TaskSpec


@dataclass
class LoadedAgent:
    agent: Any                       # a BatchAgent
    spec: str                        # the string as given
    source: str                      # builtin | factory
    name: str
    params: dict[str, Any]
    label: str                       # leaderboard row; equal for runs that differ in train seed
    config: dict[str, Any] = field(default_factory=dict)
    dataset: dict[str, Any] | None = None
    training_seed: int | None = None


def parse_value(text: str) -> Any:
    if "," in text:
        return [parse_value(part) for part in text.split(",")]
    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    if lowered in ("none", "null"):
        return None
    for kind in (int, float):
        try:
            value = kind(text)
        except ValueError:
            continue
        return value if math.isfinite(value) else text   # "nan", "inf" stay strings
    return text


def parse_params(parts: list[str], where: str) -> dict[str, Any]:
    """``key=value`` parts; a part without ``=`` after one continues its value (cvar:0.1)."""
    raw: dict[str, str] = {}
    for part in parts:
        key, eq, value = part.partition("=")
        if eq and key:
            raw[key] = value
        elif raw and not eq:
            last = next(reversed(raw))
            raw[last] = f"{raw[last]}:{part}"
        else:
            raise AgentSpecError(f"agent '{where}': parameter '{part}' should be key=value")
    return {key: parse_value(value) for key, value in raw.items()}


# name -> (low, high, integer?): inclusive bounds of every numeric agent option splt-bench knows
PARAM_RANGES: dict[str, tuple[float, float, bool]] = {
    "horizon": (1, 64, True), "history": (1, 512, True), "beam_width": (1, 4096, True),
    "n_expand": (1, 64, True), "z_p": (0.0, 20.0, False), "noise": (0.0, 1.0, False),
    "aggressiveness": (0.0, 1.0, False), "action": (-1e6, 1e6, False),
}


def check_ranges(params: dict[str, Any], where: str) -> None:
    """One-line AgentSpecError for a known numeric option outside its range (or not finite)."""
    for key, value in params.items():
        values = value if isinstance(value, list) else [value]
        for v in values:
            if key in PARAM_RANGES and isinstance(v, str) and v.lower().lstrip("+-") in (
                    "nan", "inf", "infinity"):
                raise AgentSpecError(f"agent '{where}': {key} = {v} is not a finite number")
            if key not in PARAM_RANGES or isinstance(v, bool) or not isinstance(v, int | float):
                continue
            low, high, integer = PARAM_RANGES[key]
            if (integer and not isinstance(v, int)) or not low <= v <= high:
                kind = "an integer" if integer else "a number"
                raise AgentSpecError(f"agent '{where}': {key} = {v} should be {kind} in "
                                     f"[{low:g}, {high:g}]")


def parse_options(text: str | None, agent: bool = True) -> dict[str, Any]:
    """An option's ``k=v[:k=v]`` fields (empty for none or ''); with ``agent``, the known
    numeric agent options are range-checked (:func:`check_ranges`)."""
    fields = parse_params(text.split(":"), text) if text else {}
    if agent:
        check_ranges(fields, text or "")
    return fields


def _check_params(fn: Any, params: dict[str, Any], where: str) -> None:
    signature = inspect.signature(fn)
    if any(p.kind is p.VAR_KEYWORD for p in signature.parameters.values()):
        return
    known = [n for n in signature.parameters if n not in ("spec", "task")]
    for key in params:
        if key not in known:
            raise AgentSpecError(f"agent '{where}': unknown parameter '{key}' "
                                 f"(known: {', '.join(known) or 'none'})")


def _label(name: str, params: dict[str, Any]) -> str:
    return ":".join([name] + [f"{k}={_fmt(v)}" for k, v in sorted(params.items())])


def _fmt(value: Any) -> str:
    return ",".join(map(str, value)) if isinstance(value, list) else str(value)


def is_user_agent(text: str) -> bool:
    """Whether ``text`` names user code or files (a checkpoint, a factory, or an adapter's
    file: ``d3rlpy:path=...``, ``torchscript:path=...``), not a built-in."""
    head = text.split(":")[0]
    return head not in BUILTIN_NAMES or head in ADAPTER_NAMES


def parse_agent(text: str) -> tuple[str, list[str], dict[str, Any]]:
    """(head, the other ``:`` parts, checked parameters) of an agent string, or its one-line
    AgentSpecError (bad parameters, out-of-range values, an unknown form)."""
    head, *rest = text.split(":")
    params = parse_params(rest[1:] if _is_factory(head, rest) else rest, text)
    check_ranges(params, text)
    if head not in BUILTIN_NAMES and not (_is_checkpoint(head) or _is_factory(head, rest)):
        raise AgentSpecError(f"unknown agent '{text}': not a built-in "
                             f"({', '.join(BUILTIN_NAMES)}), a checkpoint folder nor "
                             "'package.module:factory'")
    return head, rest, params


def load_agent(text: str, spec: TaskSpec) -> LoadedAgent:
    """Resolve ``text`` into an agent built in this process."""
    head, rest, params = parse_agent(text)
    if head in BUILTIN_NAMES:
        make = builder(head, spec)
        _check_params(make, params, text)
        try:
            agent = make(spec, **params)
        except (TypeError, ValueError) as e:
            raise AgentSpecError(f"agent '{text}': {e}") from None
        source = "factory" if head in ADAPTER_NAMES else "builtin"   # user code, like one
        return LoadedAgent(agent, text, source, head, params, _label(head, params))
    if _is_checkpoint(head):
        return _load_checkpoint(text, reference_checkpoint(head) or Path(head), params, spec)
    return _load_factory(text, head, rest[0], params)


def _is_checkpoint(head: str) -> bool:
    folder = reference_checkpoint(head) or Path(head)
    return folder.is_dir() and (folder / "config.json").exists()


def is_checkpoint_folder(head: str) -> bool:
    """Whether an agent string's head is a checkpoint folder by path (not a built-in or a
    shipped reference checkpoint's name)."""
    return (head not in BUILTIN_NAMES and reference_checkpoint(head) is None
            and _is_checkpoint(head))


def _is_factory(head: str, rest: list[str]) -> bool:
    return head not in BUILTIN_NAMES and not _is_checkpoint(head) and bool(rest) and (
        "=" not in rest[0])


def reference_checkpoint(name: str) -> Path | None:
    """The folder of a reference checkpoint shipped in ``splt_bench/reference_models``."""
    folder = Path(__file__).resolve().parent.parent / "reference_models" / name
    return folder if name and "/" not in name and folder.is_dir() else None


def _load_checkpoint(text: str, folder: Path, params: dict[str, Any],
                     spec: TaskSpec) -> LoadedAgent:
    from splt_bench.agents.checkpoint import checkpoint_agent

    try:
        agent, config, meta = checkpoint_agent(folder, spec, **params)
    except (TypeError, ValueError) as e:
        raise AgentSpecError(f"agent '{text}': {e}") from None
    kind = config["kind"]
    return LoadedAgent(agent, text, "checkpoint", kind, params, _label(kind, params),
                       config=config, dataset=meta.get("dataset"),
                       training_seed=meta.get("training_seed"))


def _load_factory(text: str, module_name: str, attr: str, params: dict[str, Any]
                  ) -> LoadedAgent:
    if os.getcwd() not in sys.path:
        sys.path.insert(0, os.getcwd())   # as `python -m` does, so local modules import
    try:
        module = importlib.import_module(module_name)
    except ImportError as e:
        raise AgentSpecError(f"agent '{text}': cannot import module '{module_name}' "
                             f"({e})") from None
    factory = getattr(module, attr, None)
    if not callable(factory):
        raise AgentSpecError(f"agent '{text}': module '{module_name}' has no callable '{attr}'")
    _check_params(factory, params, text)
    try:
        first = factory(**params)
    except Exception as e:
        raise AgentSpecError(f"agent '{text}': factory raised {type(e).__name__}: {e}") from None
    if getattr(first, "batched", False):
        agent = first
    elif callable(getattr(first, "reset", None)) and callable(getattr(first, "act", None)):
        made = [first]

        def make() -> Any:
            return made.pop() if made else factory(**params)

        agent = PerEpisodeAgents(make)
    else:
        raise AgentSpecError(f"agent '{text}': factory returned {type(first).__name__}, which "
                             "has no reset(task, seed) and act(observation)")
    return LoadedAgent(agent, text, "factory", f"{module_name}:{attr}", params,
                       _label(f"{module_name}:{attr}", params))
