"""``splt-bench bench``: throughput figures and ratios (a command, never a timed unit test)."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from splt_bench.data.generate import generate
from splt_bench.oracles.brake_or_go import idm_acceleration
from splt_bench.seeding import episode_streams
from splt_bench.tasks.brake_or_go import BrakeOrGoEnv
from splt_bench.tasks.registry import get_spec

TOY = "brake-or-go-v1"


def plain_loop_steps_per_s(seconds: float = 2.0) -> tuple[float, int]:
    """A plain per-step Python loop over the single Gymnasium env with the same IDM oracle."""
    spec = get_spec(TOY)
    env = BrakeOrGoEnv(spec)
    steps, episode, started = 0, 0, time.perf_counter()
    while time.perf_counter() - started < seconds:
        _, oracle_rng, noise_rng = episode_streams(0, episode)
        z_p = np.array([oracle_rng.uniform(0.0, 7.0)])
        obs, _ = env.reset(seed=episode)
        done = False
        while not done:
            a = idm_acceleration(obs[None], z_p)[0] + 0.01 * noise_rng.standard_normal()
            obs, _, terminated, truncated, _ = env.step(np.clip([a], -0.99, 0.99))
            done = terminated or truncated
            steps += 1
        episode += 1
    return steps / (time.perf_counter() - started), steps


def bench_generate(steps: int = 100_000) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as tmp:
        generate(TOY, 100, 0, Path(tmp) / "warm-up", progress=False)   # imports, caches
        started = time.perf_counter()
        manifest = generate(TOY, steps, 0, Path(tmp) / "data", progress=False)
        wall = time.perf_counter() - started
    rate = manifest["totals"]["rows"] / wall
    loop_rate, loop_steps = plain_loop_steps_per_s()
    return {"steps": manifest["totals"]["rows"], "generate_wall_s": round(wall, 3),
            "generate_steps_per_s": round(rate), "plain_loop_steps_per_s": round(loop_rate),
            "plain_loop_steps_measured": loop_steps, "ratio": round(rate / loop_rate, 1)}
