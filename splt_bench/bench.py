"""``splt-bench bench``: throughput figures and ratios (a command, never a timed unit test)."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from splt_bench.core.errors import OptionsError, UnknownTaskError
from splt_bench.core.seeding import episode_streams
from splt_bench.data.generate import generate
from splt_bench.oracles.brake_or_go import idm_acceleration
from splt_bench.rollout import episodes_at_once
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


def bench_generate(steps: int = 100_000, repeats: int = 3) -> dict[str, Any]:
    """Toy generation against the plain loop, each the best of ``repeats`` runs (a busy
    machine only ever slows a run down, so the best run is the least disturbed one)."""
    walls = []
    with tempfile.TemporaryDirectory() as tmp:
        generate(TOY, 100, 0, Path(tmp) / "warm-up", progress=False)   # imports, caches
        for k in range(repeats):
            started = time.perf_counter()
            manifest = generate(TOY, steps, 0, Path(tmp) / f"data-{k}", progress=False)
            walls.append(time.perf_counter() - started)
    wall = min(walls)
    rate = manifest["totals"]["rows"] / wall
    loops = [plain_loop_steps_per_s() for _ in range(repeats)]
    loop_rate, loop_steps = max(loops)
    return {"steps": manifest["totals"]["rows"], "repeats": repeats,
            "generate_wall_s": round(wall, 3),
            "generate_wall_s_all": [round(w, 3) for w in walls],
            "generate_steps_per_s": round(rate), "plain_loop_steps_per_s": round(loop_rate),
            "plain_loop_steps_per_s_all": [round(r) for r, _ in loops],
            "plain_loop_steps_measured": loop_steps, "ratio": round(rate / loop_rate, 1)}


def bench_generate_nocrash(task_id: str = "nocrash-train-v2", shards: int = 2,
                           env_episodes: int = 3) -> dict[str, Any]:
    """NoCrash generation against the env's own steps/s, by phase, in this process.

    ``first_shard``: shard 0 in a fresh process (imports, the simulator's start, the town),
    once per generating process; ``shard``: the next ``shards`` shards' episodes (oracle, env
    steps, resets, recording), as ``generate --workers 1`` runs them; ``reference``: the
    expert's 100 tuning episodes that every manifest of a v2 task carries (a fixed cost per
    dataset); ``env``: the env's step calls alone (``bench nocrash``, best of one run). The
    ratio compares the env with the steady shards, as ``bench nocrash`` times only step calls.
    The projection for a 300k-step dataset at one worker is the first shard + the rest at the
    steady shard rate + the reference time (files and statistics excluded).
    """
    from splt_bench.data import reference
    from splt_bench.data.generate import GenerateConfig, generate_shard

    spec = get_spec(task_id)
    per_shard = spec.dataset.episodes_per_shard
    config = GenerateConfig(task_id, 1, 0, per_shard)
    started = time.perf_counter()
    first_rows = sum(r.length for r in generate_shard(config, 0)[0])
    first_s = time.perf_counter() - started
    started, rows = time.perf_counter(), 0
    for index in range(1, shards + 1):
        records, _ = generate_shard(config, index)
        rows += sum(r.length for r in records)
    shard_s = time.perf_counter() - started
    started = time.perf_counter()
    reference.measure(spec)
    reference_s = time.perf_counter() - started
    env = bench_nocrash(task_id, env_episodes, 1)
    shard_rate = rows / shard_s
    return {"task": task_id, "first_shard_steps": first_rows,
            "first_shard_s": round(first_s, 2),
            "first_shard_steps_per_s": round(first_rows / first_s),
            "shards": shards, "episodes": shards * per_shard, "steps": rows,
            "shard_s": round(shard_s, 2), "shard_steps_per_s": round(shard_rate),
            "env_steps_per_s": env["env_steps_per_s"],
            "env_over_shard_ratio": round(env["env_steps_per_s"] / shard_rate, 2),
            "reference_episodes": reference.EXPERT_EPISODES,
            "reference_s": round(reference_s, 1),
            "projected_300k_steps_s": round(first_s + max(0, 300_000 - first_rows) / shard_rate
                                            + reference_s)}


def bench_sweep(path: Path, probe_updates: int = 50, probe_episodes: int | None = None,
                workers: int = 1) -> dict[str, Any]:
    """What a sweep file's full table costs on this machine, projected from measured rates.

    For each (dataset, kind) of the sweep: train ``probe_updates`` updates with the sweep's
    recipe and threads (training updates/s, and the fixed set-up: loading, windows, statistics),
    then score the probe checkpoint with each agent option on ``probe_episodes`` tuning episodes
    (default: the sweep's episode count; scoring episodes/min). The projection runs every cell
    at those rates: set-up + recipe updates / updates/s + episodes / episodes/min per score,
    with ``workers`` cells at once at best (no idle worker). The probe model is untrained:
    its episodes may end sooner or later than a trained model's, which moves the scoring part.
    """
    from tqdm import tqdm

    from splt_bench.core.io import read_json
    from splt_bench.harness.grid import load_sweep
    from splt_bench.harness.score import score
    from splt_bench.models import registry
    from splt_bench.models.recipes import fit

    sweep = load_sweep(Path(path))
    groups: dict[tuple[str, str], list] = {}
    for cell in sweep.cells:
        groups.setdefault((cell.dataset, cell.kind), []).append(cell)
    rows, cost = [], []
    with tempfile.TemporaryDirectory() as tmp, tqdm(total=len(groups), unit="kind",
                                                    desc="bench sweep", dynamic_ncols=True) as bar:
        for (dataset, kind), cells in groups.items():
            bar.set_postfix_str(kind)
            first = cells[0]
            ckpt = Path(tmp) / f"{len(rows)}-{kind}"
            started = time.perf_counter()
            meta = fit(kind, Path(dataset), first.seed, ckpt, first.recipe, probe_updates,
                       None, first.threads, progress=False)
            wall = time.perf_counter() - started
            loop_s = meta["train_wall_s_this_run"]
            ups = probe_updates / max(loop_s, 1e-9)
            updates = first.updates or registry.recipe(kind, first.recipe)[1].updates
            episodes = probe_episodes or first.episodes
            scores = []
            for options in first.agents:
                agent = str(ckpt) + (f":{options}" if options else "")
                t0 = time.perf_counter()
                score(first.task_id, agent, episodes, split="tune", progress=False)
                epm = 60.0 * episodes / (time.perf_counter() - t0)
                scores.append({"agent_options": options, "episodes_per_min": round(epm, 2)})
            train_s = (wall - loop_s) + updates / ups
            score_s = sum(60.0 * first.episodes / s["episodes_per_min"] for s in scores)
            rows.append({"dataset_id": first.dataset_id, "kind": kind, "cells": len(cells),
                         "bf16": read_json(ckpt / "config.json", "config")["train"]["bf16"],
                         "train_updates_per_s": round(ups, 2), "setup_s": round(wall - loop_s, 1),
                         "recipe_updates": updates, "scores": scores,
                         "projected_train_s_per_cell": round(train_s),
                         "projected_score_s_per_cell": round(score_s)})
            cost.append(len(cells) * (train_s + score_s))
            bar.update(1)
    total_s = sum(cost)
    for row, spent in zip(rows, cost, strict=True):
        row["share_pct"] = round(100 * spent / max(total_s, 1e-9), 1)
    train_total = sum(r["cells"] * r["projected_train_s_per_cell"] for r in rows)
    top = max(rows, key=lambda r: r["share_pct"])
    return {"sweep": str(Path(path)), "cells": len(sweep.cells), "workers": workers,
            "probe_updates": probe_updates, "probe_episodes": probe_episodes,
            "kinds": rows, "projected_wall_s": round(total_s / workers, 1),
            "projected_hours": round(total_s / workers / 3600, 2),
            "projected_train_pct": round(100 * train_total / max(total_s, 1e-9), 1),
            "dominated_by": f"{top['kind']} ({top['share_pct']} %)"}


def _median_ms(fn, repeats: int, warmup: int = 3) -> float:
    for _ in range(warmup):
        fn()
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        fn()
        times.append(time.perf_counter() - started)
    return float(np.median(times) * 1000)


def bench_planner(repeats: int = 30, train_updates: int = 8, warmup: int = 3,
                  batch: int = 100) -> dict[str, Any]:
    """SPLT decision latency (32 latent pairs, h 5, history 5), cached against naive recompute,
    for the ``cpu`` recipe's model (the shipped reference size), the paper's size, the ``cpu``
    model planning ``batch`` episodes (100) in one batch (as when scoring) and at h 10
    (``h10_``, the MuJoCo tasks' horizon); and training throughput of the ``cpu`` recipe's model
    (with its dropout masks) in fp32 and bf16."""
    import torch

    from splt_bench.agents.splt_search import plan
    from splt_bench.models.registry import recipe
    from splt_bench.models.splt import SPLT, SPLTConfig

    torch.manual_seed(0)
    obs, act = torch.randn(1, 5, 4) * 10, torch.randn(1, 4, 1)
    cpu_overrides, cpu_train = recipe("splt", "cpu")
    from splt_bench.models.train import native_bf16

    figures: dict[str, Any] = {"torch_threads": torch.get_num_threads(),
                               "cpu_capability": torch.backends.cpu.get_cpu_capability(),
                               "native_bf16": native_bf16(), "candidates": 32,
                               "horizon": 5, "history": 5, "batch_episodes": batch}
    many = (torch.randn(batch, 5, 4) * 10, torch.randn(batch, 4, 1))  # episodes at once
    h10 = {**cpu_overrides, "horizon": 10}           # the MuJoCo tasks' horizon
    for prefix, overrides, (o, a), n, h in (("", cpu_overrides, (obs, act), repeats, 5),
                                             ("paper_", {}, (obs, act), repeats, 5),
                                             ("batch100_", cpu_overrides, many,
                                              min(5, repeats), 5),
                                             ("h10_", h10, (obs, act), repeats, 10)):
        model = SPLT(SPLTConfig(**overrides)).eval()
        cached = _median_ms(lambda m=model, o=o, a=a, h=h: plan(m, o, a, h, cached=True), n,
                            warmup)
        naive = _median_ms(lambda m=model, o=o, a=a, h=h: plan(m, o, a, h, cached=False), n,
                           warmup)
        figures.update({f"{prefix}cached_ms": round(cached, 2),
                        f"{prefix}naive_ms": round(naive, 2),
                        f"{prefix}ratio": round(naive / cached, 2)})

    from splt_bench.models.gpt import use_dropout_masks

    model = SPLT(SPLTConfig(**cpu_overrides))
    use_dropout_masks(model, cpu_train.dropout_masks)       # the recipe's, as `train` does
    figures["train_dropout_masks"] = cpu_train.dropout_masks
    batch_size = cpu_train.batch_size
    batch = {"observations": torch.randn(batch_size, 10, 4),
             "actions": torch.randn(batch_size, 10, 1),
             "next_observations": torch.randn(batch_size, 10, 4),
             "rewards": torch.randn(batch_size, 10), "values": torch.randn(batch_size, 10),
             "terminals": torch.zeros(batch_size, 10), "mask": torch.ones(batch_size, 10)}
    optimiser = torch.optim.AdamW(model.parameters(), lr=1e-4)
    for name, bf16 in (("fp32", False), ("bf16", True)):
        def update(bf16=bf16):
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
                loss, _ = model.loss(batch)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        ms = _median_ms(update, train_updates, warmup)
        figures[f"train_samples_per_s_{name}"] = round(batch_size / (ms / 1000))
    return figures


def bench_nocrash(task_id: str = "nocrash-train-v1", episodes: int = 6,
                  repeats: int = 3) -> dict[str, Any]:
    """NoCrash env steps/s against raw libsumo steps/s on the same scenarios, in this process.

    Each scenario (seed i, route i) is driven through the env by the autopilot, then replayed
    raw: the same reset, then per step only the recorded speed command, ``simulationStep`` and
    the re-insertion of arrived background cars (what keeps the scenario the same). Only the
    step calls are timed; each loop's time is the best of ``repeats`` runs.

    The raw replay calls the autopilot on the recorded observations between steps, untimed, as
    the env loop does: the agent's work between steps evicts SUMO's data from the CPU caches and
    makes the next ``simulationStep`` slower, and that cost belongs to the agent, not the env.
    The bare replay (no agent between steps) is reported too (``raw_bare_*``).
    """
    from splt_bench.oracles.nocrash import autopilot
    from splt_bench.tasks.nocrash.sim import EGO, NoCrashSim

    spec = get_spec(task_id)
    sim, policy = NoCrashSim(spec), autopilot(spec)
    vehicle = sim.sumo.vehicle
    alive = np.ones(1, bool)

    def drive(i: int) -> tuple[float, list[float], list[np.ndarray]]:
        obs, elapsed = sim.reset(i, i % len(sim.town.routes)), 0.0
        policy.reset_batch(spec, [i])
        speeds, observations = [], []
        while True:
            observations.append(obs)
            action = policy.act_batch(obs[None], alive).actions[0]
            speeds.append((float(action[0]) + 1.0) / 2.0 * sim.p.max_speed)
            started = time.perf_counter()
            result = sim.step(action)
            elapsed += time.perf_counter() - started
            obs = result.observation
            if result.terminated or result.truncated:
                return elapsed, speeds, observations

    def replay(i: int, speeds: list[float], observations: list[np.ndarray],
               agent: bool) -> tuple[float, int]:
        sim.reset(i, i % len(sim.town.routes))
        policy.reset_batch(spec, [i])
        elapsed, steps, arrived = 0.0, 0, False
        for v, obs in zip(speeds, observations, strict=True):
            if arrived:
                break
            if agent:
                policy.act_batch(obs[None], alive)
            started = time.perf_counter()
            vehicle.setSpeed(EGO, v)
            arrived = sim.advance()
            elapsed += time.perf_counter() - started
            steps += 1
        return elapsed, steps

    times = {"env": 0.0, "raw": 0.0, "raw_bare": 0.0}
    env_steps = raw_steps = 0
    try:
        for i in range(episodes):
            runs: dict[str, list[float]] = {name: [] for name in times}
            for _ in range(repeats):
                elapsed, speeds, observations = drive(i)
                runs["env"].append(elapsed)
                for name, agent in (("raw", True), ("raw_bare", False)):
                    elapsed, steps = replay(i, speeds, observations, agent)
                    runs[name].append(elapsed)
            env_steps, raw_steps = env_steps + len(speeds), raw_steps + steps
            for name, elapsed in runs.items():
                times[name] += min(elapsed)
    finally:
        sim.close()
    env_rate = env_steps / times["env"]
    raw_rate, bare_rate = raw_steps / times["raw"], raw_steps / times["raw_bare"]
    return {"task": task_id, "episodes": episodes, "repeats": repeats, "env_steps": env_steps,
            "env_steps_per_s": round(env_rate), "raw_steps": raw_steps,
            "raw_steps_per_s": round(raw_rate), "ratio": round(env_rate / raw_rate, 3),
            "env_overhead_pct": round(100 * (raw_rate / env_rate - 1), 1),
            "raw_bare_steps_per_s": round(bare_rate),
            "bare_ratio": round(env_rate / bare_rate, 3),
            "bare_env_overhead_pct": round(100 * (bare_rate / env_rate - 1), 1)}


def _world_digest(env) -> str:
    import hashlib

    h = hashlib.sha256()
    for v in env.road.vehicles:
        h.update(np.asarray([*v.position, v.heading, v.speed, float(v.crashed)]).tobytes())
    return h.hexdigest()


def bench_highway(episodes: int = 3, steps: int = 150, task: str = "highway-leaderboard-v1"
                  ) -> dict[str, Any]:
    """A highway task against stock highway-env on the same scenarios, in one run.

    Stock: highway-env's ``Road`` and its ``Kinematics`` observation, with the task's config
    (vehicles, traffic model, frequencies, continuous actions). The task: ``FastRoad`` and the
    8-sector observation. Each scenario (seed i) is driven by the autopilot on the task; stock
    replays the same actions, and the world (every vehicle's position, heading, speed, crash
    flag) is compared after every step, so both simulate the same traffic.
    """
    from splt_bench.oracles.highway import autopilot
    from splt_bench.tasks.highway.env import TaskHighwayEnv

    spec = get_spec(task)
    if spec.backend != "highway":
        raise UnknownTaskError(f"bench highway: '{task}' is not a highway task")
    task_env, stock_env = TaskHighwayEnv(spec, fast=True), TaskHighwayEnv(spec, fast=False)
    policy = autopilot(spec)
    privileged = getattr(policy, "privileged", False)
    task_time = stock_time = 0.0
    done_steps, mismatches = 0, 0
    for i in range(episodes):
        obs = task_env.task_reset(i)
        stock_env.task_reset(i)
        policy.reset_batch(spec, [i])
        for _ in range(steps):
            if privileged:
                policy.see_privileged(task_env.privileged_state()[None])
            action = policy.act_batch(obs[None], np.ones(1, bool)).actions[0]
            started = time.perf_counter()
            result = task_env.task_step(action)
            task_time += time.perf_counter() - started
            started = time.perf_counter()
            stock_env.task_step(action)
            stock_time += time.perf_counter() - started
            done_steps += 1
            mismatches += _world_digest(task_env) != _world_digest(stock_env)
            obs = result.observation
            if result.terminated or result.truncated:
                break
    task_rate, stock_rate = done_steps / task_time, done_steps / stock_time
    return {"task": task, "episodes": episodes, "steps": done_steps,
            "vehicles": spec.params["vehicles"] + 1,
            "task_steps_per_s": round(task_rate, 1), "stock_steps_per_s": round(stock_rate, 1),
            "ratio": round(task_rate / stock_rate, 2), "world_mismatches": mismatches}


def bench_isolation(episodes: int = 200, repeats: int = 3) -> dict[str, Any]:
    """Per-step cost of running a user agent in a worker process, on the toy task: the same
    one-episode agent scored in-process and isolated (best of ``repeats``; loading excluded)."""
    from splt_bench.harness.isolation import load_agent
    from splt_bench.rollout import run_episodes

    spec = get_spec(TOY)
    seeds = list(range(episodes))
    figures: dict[str, Any] = {"task": TOY, "episodes": episodes, "repeats": repeats}
    for mode in ("in_process", "isolated"):
        best, steps = float("inf"), 0
        for _ in range(repeats):
            loaded = load_agent("splt_bench.examples:cautious_follower", spec,
                                isolate=mode == "isolated")
            started = time.perf_counter()
            records = run_episodes(spec, loaded.agent, seeds, batch_size=256)
            best = min(best, time.perf_counter() - started)
            steps = sum(r.length for r in records)
            getattr(loaded.agent, "close", lambda: None)()
        figures[f"{mode}_steps_per_s"] = round(steps / best, 1)
        figures[f"{mode}_us_per_step"] = round(1e6 * best / steps, 2)
    figures["isolation_us_per_step"] = round(figures["isolated_us_per_step"]
                                             - figures["in_process_us_per_step"], 2)
    figures["ratio"] = round(figures["isolated_us_per_step"] / figures["in_process_us_per_step"],
                             2)
    return figures


class _TimedAgent:
    """A batched agent that adds up the wall time of its ``act_batch`` calls (for an isolated
    agent this includes the pipe to its worker); every other attribute is the agent's."""

    def __init__(self, agent: Any) -> None:
        self._agent, self.calls, self.seconds = agent, 0, 0.0

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> Any:
        started = time.perf_counter()
        try:
            return self._agent.act_batch(observations, live)
        finally:
            self.seconds += time.perf_counter() - started
            self.calls += 1

    def __getattr__(self, name: str) -> Any:
        return getattr(self._agent, name)


def bench_score(task_id: str, agent: str, episodes: int = 25, batch_size: int = 256,
                isolate: bool = True, workers: int = 1, compare: Path | None = None
                ) -> dict[str, Any]:
    """Scoring throughput of an agent on a task's first ``episodes`` evaluation seeds, as
    ``splt-bench score`` runs it. With one worker the wall time is split into the agent's
    decisions and the rest (simulator workers, their pipes, the runner); with ``workers`` > 1
    the seeds are fanned out as ``score --workers`` does and only the wall time is known.
    ``compare``: a results file of the same agent on the same task; the figures then say how
    many of its first ``episodes`` episodes this run reproduced exactly (every recorded field).
    """
    import dataclasses

    from splt_bench.harness.isolation import load_agent
    from splt_bench.harness.score import chunk_size, score

    spec = get_spec(task_id)
    reference = _reference_episodes(compare, task_id, episodes) if compare else None
    timed = None
    started = time.perf_counter()
    if workers > 1:
        results = score(task_id, agent, episodes, batch_size=batch_size, progress=False,
                        isolate=isolate, workers=workers)
    else:
        loaded = load_agent(agent, spec, 30.0, isolate)
        timed = _TimedAgent(loaded.agent)
        try:
            results = score(task_id, dataclasses.replace(loaded, agent=timed), episodes,
                            batch_size=batch_size, progress=False)
        finally:
            getattr(loaded.agent, "close", lambda: None)()
    wall = time.perf_counter() - started
    decisions = sum(e["length"] for e in results["episodes"])
    figures: dict[str, Any] = {
        "task": task_id, "agent": agent, "episodes": episodes, "workers": workers,
        "episodes_at_once": episodes_at_once(spec, chunk_size(episodes, batch_size, workers)),
        "isolated": isolate, "wall_s": round(wall, 3),
        "episodes_per_min": round(60 * episodes / wall, 2),
        "decisions": decisions, "decisions_per_s": round(decisions / wall, 1),
        "success_pct": results["summary"]["success_rate"]["mean"]}
    if timed is not None:
        figures.update({
            "agent_calls": timed.calls,
            "episodes_per_agent_call": round(decisions / max(timed.calls, 1), 2),
            "agent_ms_per_call": round(1e3 * timed.seconds / max(timed.calls, 1), 2),
            "agent_s": round(timed.seconds, 3), "rest_s": round(wall - timed.seconds, 3),
            "agent_share": round(timed.seconds / wall, 3)})
    figures["minutes_per_100_episodes"] = round(100 * wall / episodes / 60, 2)
    if reference is not None:
        same = sum(a == b for a, b in zip(results["episodes"], reference, strict=True))
        figures.update({"compared_with": str(compare), "episodes_identical": same})
    return figures


def _reference_episodes(path: Path, task_id: str, episodes: int) -> list[dict[str, Any]]:
    """The first ``episodes`` episode records of a results file scored on the published
    ``task_id`` (no task options), for :func:`bench_score`'s comparison."""
    from splt_bench.harness.results import load_results

    results = load_results(path)
    if results["task"]["id"] != task_id or results.get("task_options"):
        raise OptionsError(f"{path}: scored on {results['task']['id']} with options "
                           f"{results.get('task_options') or {}}, not the published {task_id}")
    if len(results["episodes"]) < episodes:
        raise OptionsError(f"{path}: holds {len(results['episodes'])} episodes, fewer than "
                           f"--episodes {episodes}")
    return results["episodes"][:episodes]
