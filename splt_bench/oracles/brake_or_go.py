"""IDM car-following autopilots for brake-or-go (reference ``autopilot()`` in toy_car.py).

IDM with v0 = 10 m/s, T = 1.5 s, a = b = 1 m/s^2, delta = 4, s0 = 2 m; the headway is scaled by
the aggressiveness ``z_p`` (``T_eff = 1.5 z_p``; small z_p = aggressive) and the gap is measured to
the 5 m crash bubble. The acceleration is clipped to +-0.99. ``autopilot:z_p=0.4`` is the
paper's IDM(t), the best controller of the data distribution.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from splt_bench.core.agents import BatchAction
from splt_bench.core.seeding import Stream, reference_uniforms, stream
from splt_bench.tasks.spec import DatasetRecipe, TaskSpec

V0, HEADWAY, A_MAX, B_COMF, DELTA, S0 = 10.0, 1.5, 1.0, 1.0, 4.0, 2.0
ACTION_CLIP = 0.99


def idm_acceleration(obs: np.ndarray, z_p: np.ndarray, crash_distance: float = 5.0) -> np.ndarray:
    """IDM acceleration for observations (N, 4) = [ego_x, ego_v, lead_x, lead_v] and z_p (N,)."""
    ego_x, ego_v, lead_x, lead_v = (obs[:, i].astype(np.float64) for i in range(4))
    gap = np.maximum(lead_x - ego_x - crash_distance, 1e-6)   # only <= 0 at or after a crash
    s_star = S0 + ego_v * HEADWAY * z_p + ego_v * (ego_v - lead_v) / (2 * np.sqrt(A_MAX * B_COMF))
    acc = A_MAX * (1 - (ego_v / V0) ** DELTA - (s_star / gap) ** 2)
    return np.clip(acc, -ACTION_CLIP, ACTION_CLIP)


class IDMPolicy:
    """Batched IDM: one z_p per slot, optional Gaussian action noise drawn per slot."""

    batched = True

    def __init__(self, z_p: float | None = None, noise: float = 0.0,
                 crash_distance: float = 5.0) -> None:
        if z_p is not None and not (np.isfinite(z_p) and z_p >= 0):
            raise ValueError(f"z_p = {z_p!r} should be a finite number >= 0")
        if not np.isfinite(noise) or noise < 0:
            raise ValueError(f"noise = {noise!r} should be a finite number >= 0")
        self.fixed_z_p, self.noise, self.crash_distance = z_p, noise, crash_distance
        self.z_p, self.eps = np.zeros(0), np.zeros((0, 0))
        self.preset, self.t = False, 0

    def configure(self, z_p: np.ndarray, noise_rngs: Sequence[np.random.Generator],
                  max_steps: int) -> None:
        """Per-slot z_p and noise streams, kept by the next ``reset_batch`` (data collection)."""
        self.z_p = np.asarray(z_p, np.float64)
        self.eps = np.stack([rng.standard_normal(max_steps) for rng in noise_rngs])
        self.preset, self.t = True, 0

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        """Scoring: a fixed z_p, or else the reference behaviour mix for evaluation seeds.

        The reference test protocol draws z_p = 7 u3 from ``RandomState(seed)`` after the
        leader's speed and position, so ``autopilot`` without z_p replays its behaviour mix.
        """
        self.t = 0
        self.col = [task.feature(name) for name in ("ego_x", "ego_v", "lead_x", "lead_v")]
        if self.preset:
            if len(self.z_p) != len(seeds):
                raise ValueError(f"configured for {len(self.z_p)} episodes, got {len(seeds)}")
            return
        if self.fixed_z_p is not None:
            self.z_p = np.full(len(seeds), self.fixed_z_p)
        else:
            self.z_p = np.array([7.0 * reference_uniforms(s, 3)[2] for s in seeds])
        self.eps = np.stack([stream(s, Stream.BRAKE_OR_GO_ORACLE).standard_normal(task.max_steps)
                             for s in seeds]) if self.noise > 0 else np.zeros((len(seeds), 0))

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        acc = idm_acceleration(observations[:, self.col], self.z_p, self.crash_distance)
        if self.noise > 0:
            acc = np.clip(acc + self.noise * self.eps[:, self.t], -ACTION_CLIP, ACTION_CLIP)
        self.t += 1
        return BatchAction(acc[:, None].astype(np.float32))


def autopilot(spec: TaskSpec, z_p: float | None = None, noise: float = 0.0) -> IDMPolicy:
    """The built-in ``autopilot[:z_p=..][:noise=..]`` agent (no z_p: the behaviour mix)."""
    return IDMPolicy(z_p=z_p, noise=noise, crash_distance=spec.params["crash_distance"])


def dataset_policy(spec: TaskSpec, recipe: DatasetRecipe,
                   oracle_rngs: Sequence[np.random.Generator],
                   noise_rngs: Sequence[np.random.Generator]
                   ) -> tuple[IDMPolicy, list[dict[str, Any]]]:
    """The reference data mix: z_p ~ U(z_p_low, z_p_high) per episode, N(0, noise^2) noise."""
    p = recipe.params
    z_p = np.array([rng.uniform(p["z_p_low"], p["z_p_high"]) for rng in oracle_rngs])
    policy = IDMPolicy(noise=p["action_noise"], crash_distance=spec.params["crash_distance"])
    policy.configure(z_p, noise_rngs, spec.max_steps)
    return policy, [{"oracle": "idm", "z_p": float(z)} for z in z_p]

# The best controller of the data distribution (the paper's IDM(t)): DT(e)'s reference.
EXPERT = {"z_p": 0.4}
