"""THE model registry: every model kind's network, config, training recipes and agent.

A kind's config dataclass holds the paper's values as defaults; a task adjusts them with its
``[models.<kind>]`` table (:attr:`~splt_bench.tasks.spec.TaskSpec.model_defaults`), and a recipe
with its own overrides. ``agent`` names the builder (``module:function``, in
:mod:`splt_bench.agents`) that turns a loaded checkpoint of the kind into a batched agent; it is a
name, not an import, because agents sit above models in the pipeline.

Recipes:

* ``paper``: the reference recipe: 4 layers x 8 heads x 128 per network, AdamW at a constant
  1e-4, batch 256, about 19.5k updates on the toy data (SPLT: about 10 hours on 2 CPU cores);
  IQL: AdamW 3e-4 for the same number of updates.
* ``cpu`` (default): tuned to reach the paper's toy results in minutes on 2 cores: a narrower,
  shallower stack, a higher learning rate with warmup and cosine decay, fewer updates, bf16
  autocast where the CPU computes bf16 natively (AVX512-BF16 or AMX; ``native_bf16``), else
  fp32: emulated bf16 trained 7x slower than fp32 on an AVX2 machine (``benchmarks/``). A run
  records the choice in its config; ``--bf16`` / ``--no-bf16`` force it. Dropout masks are
  ``lane-blocks`` (:func:`splt_bench.models.gpt.lane_dropout`: drawn 4 to a random 64-bit word;
  windows of 96 tokens or more attend block by block, recomputing the weights in the backward
  pass, :class:`splt_bench.models.gpt._BlockedAttention`); shorter windows train exactly as
  under ``lanes``, the recipe of 2026-12-20 (the toy table's models); runs whose config has no
  ``dropout_masks`` (every run before 2026-12-20) drew torch's per-element Bernoulli masks
  (``benchmarks/dropout-masks.json`` has the speed; the leaderboard puts all three in one row,
  ``--dropout-masks bernoulli`` or ``lanes`` retrains the older way).
* ``nocrash``: the ``cpu`` recipe with the NoCrash settings where they differ. BC trains for
  9,000 updates: its learning curve on the NoCrash v2 tuning seeds was still rising at the end of
  the 3,000-update ``cpu`` recipe (28 / 48 / 64 % success), and the 9,000-update run reached
  84-88 % by 3,000 of its updates and stayed there (``leaderboard/curves/README.md``). IQL uses
  the paper's NoCrash network and inverse temperature: 2 hidden layers of 256, ``temperature =
  1/3``. SPLT also trains for 9,000 updates (since 2026-12-19; runs before then trained 3,000,
  and their configs say so): on the tuning seeds its 9,000-update schedule scored 72 / 84 / 52 /
  68 / 72 % from 3,000 updates on (published data; 72 / 68 % at 3,000 / 4,500 on a
  regeneration), where the annealed 3,000-update model scored 16 %. DT and TT keep the ``cpu``
  budget: no NoCrash v2 curve of theirs exists yet. The v2 specs are frozen (their sha256 is in
  the published dataset's manifest), so this recipe cannot live in their ``[recipes]`` table.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.resolve import resolve
from splt_bench.models.config import TrainConfig

Recipe = tuple[dict[str, Any], TrainConfig]   # (model config overrides, optimisation)


@dataclass(frozen=True)
class ModelKind:
    model: str                   # "module:Class" of the nn.Module, built from its config
    config: str                  # "module:Class" of its config dataclass
    agent: str                   # "module:function" (model, meta, spec, **options) -> agent
    recipes: dict[str, Recipe]

    def classes(self) -> tuple[type, type]:
        """(model class, config class)."""
        return resolve(self.model), resolve(self.config)


_SMALL = dict(n_layer=2, n_head=4, n_embd=64)
_CPU = TrainConfig(updates=3000, lr=1e-3, warmup=200, schedule="cosine", bf16=True,
                   dropout_masks="lane-blocks")
_SEQUENCE = {"paper": ({}, TrainConfig()), "cpu": (_SMALL, _CPU), "nocrash": (_SMALL, _CPU)}
_NOCRASH_9K = dataclasses.replace(_CPU, updates=9000)   # BC's and SPLT's NoCrash v2 curves
_SEQUENCE_9K = {**_SEQUENCE, "nocrash": (_SMALL, _NOCRASH_9K)}
_IQL_CPU = TrainConfig(updates=10_000, lr=3e-4, weight_decay=0.0, betas=(0.9, 0.999))
_POLICY_AGENT = "splt_bench.agents.policy:from_checkpoint"

KINDS: dict[str, ModelKind] = {
    "splt": ModelKind("splt_bench.models.splt:SPLT", "splt_bench.models.splt:SPLTConfig",
                      "splt_bench.agents.splt_search:from_checkpoint", _SEQUENCE_9K),
    "bc": ModelKind("splt_bench.models.bc:BC", "splt_bench.models.bc:BCConfig",
                    _POLICY_AGENT, _SEQUENCE_9K),
    "dt": ModelKind("splt_bench.models.dt:DT", "splt_bench.models.dt:DTConfig",
                    "splt_bench.agents.policy:dt_from_checkpoint", _SEQUENCE),
    "tt": ModelKind("splt_bench.models.tt:TT", "splt_bench.models.tt:TTConfig",
                    "splt_bench.agents.tt_beam:from_checkpoint",
                    {**_SEQUENCE,
                     "paper": ({}, TrainConfig(lr=6e-4, warmup=1000, schedule="cosine"))}),
    "iql": ModelKind("splt_bench.models.iql:IQL", "splt_bench.models.iql:IQLConfig",
                     _POLICY_AGENT,
                     {"paper": ({}, TrainConfig(lr=3e-4, weight_decay=0.0, betas=(0.9, 0.999))),
                      "cpu": ({}, _IQL_CPU),
                      "nocrash": ({"hidden": 256, "layers": 2, "temperature": 1 / 3}, _IQL_CPU)}),
}


def kind(name: str) -> ModelKind:
    if name not in KINDS:
        raise SpltBenchError(f"unknown model '{name}' (known: {', '.join(KINDS)})")
    return KINDS[name]


def recipe(name: str, recipe_name: str) -> Recipe:
    recipes = kind(name).recipes
    if recipe_name not in recipes:
        raise SpltBenchError(f"unknown recipe '{recipe_name}' (known: {', '.join(recipes)})")
    return recipes[recipe_name]
