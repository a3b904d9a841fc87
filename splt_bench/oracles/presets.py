"""Autopilots with an aggressiveness knob: shared by the NoCrash and highway oracles.

Each episode's aggressiveness ``g`` in [0, 1] moves every parameter of ``PRESETS`` linearly from
its cautious value (g = 0) to its aggressive one (g = 1). Scoring uses one ``g`` for every
episode (default 0.5); data collection draws ``g ~ U(low, high)`` per episode and adds Gaussian
action noise from the episode's own noise stream.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np

from splt_bench.core.errors import SpecError
from splt_bench.core.seeding import Stream, stream
from splt_bench.tasks.spec import DatasetRecipe, TaskSpec


class PresetAutopilot:
    """Batched autopilot base: ``PRESETS`` {name: (cautious, aggressive)}; subclasses act."""

    batched = True
    PRESETS: ClassVar[dict[str, tuple[float, float]]] = {}

    def __init__(self, spec: TaskSpec, aggressiveness: float | None = None,
                 noise: float = 0.0) -> None:
        if aggressiveness is not None and not 0.0 <= aggressiveness <= 1.0:
            raise ValueError(f"aggressiveness = {aggressiveness!r} should be in [0, 1]")
        if not np.isfinite(noise) or noise < 0:
            raise ValueError(f"noise = {noise!r} should be a finite number >= 0")
        self.fixed, self.noise = aggressiveness, noise
        self.preset_g: np.ndarray | None = None
        self.setup(spec)

    def setup(self, spec: TaskSpec) -> None:
        """The task's constants the autopilot drives with (subclasses)."""

    @classmethod
    def preset(cls, g: np.ndarray) -> dict[str, np.ndarray]:
        g = np.clip(np.asarray(g, np.float64), 0.0, 1.0)
        return {k: lo + g * (hi - lo) for k, (lo, hi) in cls.PRESETS.items()}

    def configure(self, g: np.ndarray, noise_rngs: Sequence[np.random.Generator]) -> None:
        """Per-episode aggressiveness and noise streams for data collection, consumed in order
        by the following ``reset_batch`` calls."""
        self.preset_g, self.queue, self.offset = np.asarray(g, np.float64), list(noise_rngs), 0

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        n = len(seeds)
        if self.preset_g is not None:
            self.g = self.preset_g[self.offset:self.offset + n]
            self.rngs = self.queue[self.offset:self.offset + n]
            self.offset += n
        else:
            self.g = np.full(n, 0.5 if self.fixed is None else self.fixed)
            self.rngs = [stream(s, Stream.AUTOPILOT_NOISE) for s in seeds]
        self.params = self.preset(self.g)

    @classmethod
    def dataset_policy(cls, spec: TaskSpec, recipe: DatasetRecipe,
                       oracle_rngs: Sequence[np.random.Generator],
                       noise_rngs: Sequence[np.random.Generator]
                       ) -> tuple[PresetAutopilot, list[dict[str, Any]]]:
        """Data collection: aggressiveness ~ U(low, high) per episode from its oracle stream,
        and the recipe's Gaussian action noise from its noise stream."""
        p = recipe.params
        g = np.array([rng.uniform(p["aggressiveness_low"], p["aggressiveness_high"])
                      for rng in oracle_rngs])
        policy = cls(spec, noise=p["action_noise"])
        policy.configure(g, noise_rngs)
        return policy, [{"oracle": "autopilot", "aggressiveness": float(x)} for x in g]

    def action_noise(self, dims: int) -> np.ndarray:
        """This step's Gaussian noise, one row per episode (from its own stream)."""
        return self.noise * np.stack([r.standard_normal(dims) for r in self.rngs])


class Families:
    """A simulator's autopilot families, chosen by the spec's ``autopilot`` parameter (``None``:
    the key is absent, the v1 family). Its bound methods are the oracle module's ``family``,
    ``autopilot`` (the built-in agent) and ``dataset_policy`` (the data recipe's autopilots)."""

    def __init__(self, families: dict[str | None, type[PresetAutopilot]]) -> None:
        self.families = families

    def family(self, spec: TaskSpec) -> type[PresetAutopilot]:
        name = spec.params.get("autopilot")
        if name not in self.families:
            raise SpecError(f"{spec.id}: params.autopilot = {name!r} is not one of "
                            f"{', '.join(repr(k) for k in self.families if k)}")
        return self.families[name]

    def autopilot(self, spec: TaskSpec, **params: Any) -> PresetAutopilot:
        """The built-in ``autopilot[:aggressiveness=..][:noise=..]`` agent (default 0.5)."""
        return self.family(spec)(spec, **params)

    def dataset_policy(self, spec: TaskSpec, recipe: DatasetRecipe,
                       oracle_rngs: Sequence[np.random.Generator],
                       noise_rngs: Sequence[np.random.Generator]
                       ) -> tuple[PresetAutopilot, list[dict[str, Any]]]:
        """The data recipe's autopilots (see :meth:`PresetAutopilot.dataset_policy`)."""
        return self.family(spec).dataset_policy(spec, recipe, oracle_rngs, noise_rngs)
