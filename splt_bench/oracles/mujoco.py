"""The SAC oracles of the MuJoCo control tasks: committed actor weights, read with torch.

Each task's oracles are snapshots of one SAC run (:mod:`splt_bench.oracles.sac`,
``splt-bench train-oracle TASK --seed S``): ``medium`` is the actor after the spec's
``medium_steps`` environment steps, ``expert`` (the stronger oracle, trained longer) after
``expert_steps``. Their weights live in ``splt_bench/reference_models/oracles/<task>/sac-s<S>/``
as ``actor-<steps>.safetensors`` (SB3's own pickled files are never kept or loaded). An actor is
SB3's deterministic SAC policy: a ReLU MLP (two hidden layers), a linear mean, ``tanh``.

* ``autopilot[:level=medium|expert][:noise=SIGMA]``: the built-in agent; with noise, episode
  ``seed`` seeds the Gaussian (``Stream.AUTOPILOT_NOISE``).
* ``dataset_policy``: each data episode's oracle is the expert with probability
  ``expert_share`` (the episode's oracle stream), else medium; Gaussian action noise of std
  ``action_noise`` from its noise stream, then clipped to the action bounds.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import torch
from safetensors import SafetensorError
from safetensors.torch import load_file
from torch import nn

from splt_bench.core.agents import BatchAction
from splt_bench.core.errors import SpecError
from splt_bench.core.seeding import Stream, stream
from splt_bench.tasks.spec import DatasetRecipe, TaskSpec

LEVELS = ("medium", "expert")
WEIGHTS = Path(__file__).resolve().parent.parent / "reference_models" / "oracles"


def oracle_steps(spec: TaskSpec, level: str) -> int:
    if level not in LEVELS:
        raise ValueError(f"level = {level!r} should be one of {', '.join(LEVELS)}")
    return int(spec.params[f"{level}_steps"])


def actor_path(spec: TaskSpec, level: str, root: Path | None = None) -> Path:
    """Where oracle ``level`` of the task is committed (under ``root``, default ``WEIGHTS``)."""
    seed = int(spec.params["oracle_seed"])
    name = f"actor-{oracle_steps(spec, level)}.safetensors"
    return (root or WEIGHTS) / spec.id / f"sac-s{seed}" / name


class Actor(nn.Module):
    """SB3's SAC actor, deterministic: tanh(mu(latent_pi(obs)))."""

    def __init__(self, obs_dim: int, act_dim: int, hidden: int) -> None:
        super().__init__()
        self.latent_pi = nn.Sequential(nn.Linear(obs_dim, hidden), nn.ReLU(),
                                       nn.Linear(hidden, hidden), nn.ReLU())
        self.mu = nn.Linear(hidden, act_dim)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:    # (N, obs_dim) -> (N, act_dim)
        return torch.tanh(self.mu(self.latent_pi(obs)))


def load_actor(path: Path, obs_dim: int, act_dim: int) -> Actor:
    """An actor file, checked: a bad or mismatched file is one line naming it."""
    try:
        tensors = load_file(str(path))
    except (OSError, SafetensorError) as e:
        raise SpecError(f"{path}: cannot read the oracle's actor ({e})") from None
    found = {k: tuple(v.shape) for k, v in tensors.items()}
    h = found.get("latent_pi.0.weight", (0,))[0]
    expected = {"latent_pi.0.weight": (h, obs_dim), "latent_pi.0.bias": (h,),
                "latent_pi.2.weight": (h, h), "latent_pi.2.bias": (h,),
                "mu.weight": (act_dim, h), "mu.bias": (act_dim,)}
    if found != expected or h < 1:
        raise SpecError(f"{path}: not a SAC actor for obs {obs_dim} / action {act_dim} "
                        f"(tensors {found})")
    actor = Actor(obs_dim, act_dim, h)
    actor.load_state_dict({k: v.float() for k, v in tensors.items()})
    return actor.eval()


def committed_actor(spec: TaskSpec, level: str) -> Path:
    """The committed actor file of oracle ``level``; one line where it is not there."""
    path = actor_path(spec, level)
    if not path.exists():
        raise SpecError(f"{path}: this oracle has not been trained and committed yet "
                        f"(splt-bench train-oracle {spec.id})")
    return path


@cache
def _actor(path: str, obs_dim: int, act_dim: int) -> Actor:
    return load_actor(Path(path), obs_dim, act_dim)


def oracle_actor(spec: TaskSpec, level: str) -> Actor:
    """Oracle ``level``'s actor, read once per file."""
    return _actor(str(committed_actor(spec, level)), spec.obs_dim, spec.action_dim)


class SACPolicy:
    """Batched oracle: one level (actor) and one noise stream per slot."""

    batched = True

    def __init__(self, spec: TaskSpec, level: str = "medium", noise: float = 0.0) -> None:
        if not np.isfinite(noise) or noise < 0:
            raise ValueError(f"noise = {noise!r} should be a finite number >= 0")
        self.spec, self.noise = spec, float(noise)
        self.actors = {level: oracle_actor(spec, level)}
        self.fixed = level
        self.levels: list[str] = []
        self.rngs: list[np.random.Generator] = []
        self.preset = False

    def configure(self, levels: Sequence[str], noise_rngs: Sequence[np.random.Generator]) -> None:
        """Per-slot levels and noise streams, kept by the next ``reset_batch`` (data)."""
        for lv in set(levels) - set(self.actors):
            self.actors[lv] = oracle_actor(self.spec, lv)
        self.levels, self.rngs, self.preset = list(levels), list(noise_rngs), True

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        if self.preset:
            if len(self.levels) != len(seeds):
                raise ValueError(f"configured for {len(self.levels)} episodes, got {len(seeds)}")
            return
        self.levels = [self.fixed] * len(seeds)
        self.rngs = [stream(s, Stream.AUTOPILOT_NOISE) for s in seeds]

    @torch.no_grad()
    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        obs = torch.as_tensor(np.asarray(observations, np.float32))
        actions = np.zeros((len(obs), self.spec.action_dim))
        for lv, actor in self.actors.items():
            rows = np.array([k for k, x in enumerate(self.levels) if x == lv], np.int64)
            if len(rows):
                actions[rows] = actor(obs[rows]).double().numpy()
        if self.noise > 0:
            eps = np.stack([rng.standard_normal(self.spec.action_dim) for rng in self.rngs])
            actions = np.clip(actions + self.noise * eps, -1.0, 1.0)
        return BatchAction(actions)


def autopilot(spec: TaskSpec, level: str = "medium", noise: float = 0.0) -> SACPolicy:
    """The built-in ``autopilot[:level=medium|expert][:noise=SIGMA]`` agent."""
    return SACPolicy(spec, level, noise)


def dataset_policy(spec: TaskSpec, recipe: DatasetRecipe,
                   oracle_rngs: Sequence[np.random.Generator],
                   noise_rngs: Sequence[np.random.Generator]
                   ) -> tuple[SACPolicy, list[dict[str, Any]]]:
    """Each episode's oracle (expert with probability ``expert_share``) and its noise."""
    p = recipe.params
    levels = ["expert" if rng.random() < p["expert_share"] else "medium" for rng in oracle_rngs]
    policy = SACPolicy(spec, levels[0] if levels else "medium", p["action_noise"])
    policy.configure(levels, noise_rngs)
    return policy, [{"oracle": f"sac-{lv}"} for lv in levels]


def identity(spec: TaskSpec) -> dict[str, str]:
    """The sha256 of the actor file of every level the spec's dataset recipe uses."""
    from splt_bench.core.io import sha256_file

    share = spec.dataset.params.get("expert_share", 0.0)
    levels = [lv for lv, used in (("medium", share < 1), ("expert", share > 0)) if used]
    out = {}
    for lv in levels:
        out[lv] = sha256_file(committed_actor(spec, lv))
    return out


def expert_params(spec: TaskSpec) -> dict[str, Any]:
    """The best controller of the task's data: the expert where the recipe uses it."""
    share = spec.dataset.params.get("expert_share", 0.0)
    return {"level": "expert" if share > 0 else "medium"}


EXPERT = {"level": "medium"}
