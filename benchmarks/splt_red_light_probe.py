"""Where SPLT runs red lights on NoCrash: what its policy latents propose, and what it predicts.

A BC or IQL checkpoint gets the same contexts, for comparison: its own action.

    python benchmarks/splt_red_light_probe.py CHECKPOINT --dataset data/nocrash-train-v2 \
        --json leaderboard/diagnostics/nocrash-test-v2/red-light-probe-splt-s0.json

Contexts come from the dataset: every step (with ``history`` steps before it) where the light
ahead is red or yellow within 30 m (``red_light_distance``), the ego moves at over 3 m/s and the
data's autopilot brakes to a stop (its target speed is a full brake). For each context the full
plan runs (every policy latent x world latent, the model's horizon), as the agent's planner
does. The report gives, per policy latent, how often its first action is a full brake too and
its target speed, and for the min and max planners how often the chosen latent brakes, next to
the same figures on contexts with no light within the sensing range. If the latents brake but
the planner picks one that does not, the returns decide; if no latent brakes, the policy
decoder never learned the stop. Not shipped: a diagnostic behind the README's NoCrash notes.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from splt_bench.agents.splt_search import _context, _Stream, plan, select
from splt_bench.core.io import atomic_write_json
from splt_bench.data.reader import load
from splt_bench.models import checkpoint
from splt_bench.models.latents import enumerate_latents
from splt_bench.tasks.registry import get_spec

LIGHT_NEAR_M = 30.0
MOVING_MPS = 3.0


def target_speed(action: np.ndarray, max_speed: float, brake_below: float) -> np.ndarray:
    """Target speed m/s of actions (..., 2); a full brake reads 0."""
    v = (action[..., 0] + 1) / 2 * max_speed
    return np.where(v < brake_below, 0.0, v)


def probe_policy(model, windows: dict[str, np.ndarray], rows: np.ndarray, max_speed: float,
                 brake_below: float) -> dict[str, object]:
    """A context policy's (BC, IQL) action on the same contexts."""
    k = model.cfg.history
    context = {"observations": torch.as_tensor(windows["observations"][rows, :k]),
               "actions": torch.as_tensor(windows["actions"][rows, :k - 1])}
    speed = target_speed(np.clip(model.act(context).numpy(), -1.0, 1.0), max_speed,
                         brake_below)
    return {"contexts": len(rows), "policy_brakes_share": float((speed == 0).mean().round(3)),
            "policy_target_speed_mean": round(float(speed.mean()), 2)}


def probe(model, windows: dict[str, np.ndarray], rows: np.ndarray, max_speed: float,
          brake_below: float) -> dict[str, object]:
    k = model.cfg.history
    obs = torch.as_tensor(windows["observations"][rows, :k])          # (N, k, obs_dim)
    act = torch.as_tensor(windows["actions"][rows, :k - 1])           # (N, k - 1, act_dim)
    returns, firsts = [], []
    with torch.no_grad():
        for start in range(0, len(rows), 64):
            sl = slice(start, start + 64)
            _, _, R, _ = plan(model, obs[sl], act[sl], model.cfg.horizon, "min")
            returns.append(R)
            firsts.append(first_actions(model, obs[sl], act[sl]))
    R = torch.cat(returns)                                             # (N, C_w, C_pi)
    first = np.concatenate(firsts)                                     # (N, C_pi, act_dim)
    speed = target_speed(first, max_speed, brake_below)                # (N, C_pi)
    out: dict[str, object] = {
        "contexts": len(rows),
        "latent_brakes_share": (speed == 0).mean(0).round(3).tolist(),
        "latent_target_speed_mean": [round(float(v), 2) for v in speed.mean(0)],
        "any_latent_brakes_share": float((speed == 0).any(1).mean().round(3)),
        "latent_return_min_over_worlds_mean": [round(float(v), 1)
                                               for v in R.min(1).values.mean(0)]}
    n = np.arange(len(rows))
    for how in ("min", "max"):
        best = select(R, how)[0].numpy()
        out[f"{how}_planner_brakes_share"] = float((speed[n, best] == 0).mean().round(3))
        out[f"{how}_planner_target_speed_mean"] = round(float(speed[n, best].mean()), 2)
    return out


def first_actions(model, obs: torch.Tensor, act: torch.Tensor) -> np.ndarray:
    """Each policy latent's first action, as the planner decodes it -> (N, C_pi, act_dim),
    clipped to the action space as the agent clips it."""
    cfg, nm, pol = model.cfg, model.norm, model.policy_decoder
    n, c_pi = obs.shape[0], cfg.c ** cfg.n_pi
    emb = pol.latent(enumerate_latents(cfg.n_pi, cfg.c)).repeat(n, 1)      # (N C_pi, E)
    stream = _Stream(pol, emb, cached=True)
    tokens = _context(pol, nm.norm("obs", obs).repeat_interleave(c_pi, 0),
                      nm.norm("act", act).repeat_interleave(c_pi, 0))
    a_n = stream.prefill(tokens, emb, torch.arange(n * c_pi), read=True)["action"]
    return np.clip(nm.denorm("act", a_n).view(n, c_pi, -1).numpy(), -1.0, 1.0)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("checkpoint")
    ap.add_argument("--dataset", required=True)
    ap.add_argument("--contexts", type=int, default=2000)
    ap.add_argument("--json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    model, _, _ = checkpoint.load(Path(args.checkpoint))
    model.eval()
    data = load(args.dataset)
    spec = get_spec(data.task_id)
    p = spec.params
    windows = data.windows(model.cfg.history)
    full = windows["mask"].all(1) > 0
    now = windows["observations"][:, -1]                               # (W, obs_dim)
    light = now[:, spec.feature("red_light_distance")]
    speed = now[:, spec.feature("speed")]
    data_speed = target_speed(windows["actions"][:, -1], p["max_speed"], p["full_brake_below"])
    rng = np.random.default_rng(0)
    run = probe if hasattr(model, "policy_decoder") else probe_policy
    groups = {
        "red_light_near_data_brakes": full & (light < LIGHT_NEAR_M) & (speed > MOVING_MPS)
        & (data_speed == 0),
        "no_light_in_range": full & (light >= p["sensing_range_m"]) & (speed > MOVING_MPS)}
    report: dict[str, object] = {"checkpoint": args.checkpoint, "dataset": data.dataset_id,
                                 "manifest_sha256": data.sha256,
                                 "horizon": getattr(model.cfg, "horizon", None),
                                 "history": model.cfg.history}
    for name, where in groups.items():
        rows = np.flatnonzero(where)
        rows = np.sort(rng.choice(rows, min(args.contexts, len(rows)), replace=False))
        report[name] = {"matching_steps": int(where.sum()),
                        "data_brakes_share": float((data_speed[rows] == 0).mean().round(3)),
                        "data_target_speed_mean": float(data_speed[rows].mean().round(2)),
                        "ego_speed_mean": float(speed[rows].mean().round(2)),
                        **run(model, windows, rows, p["max_speed"], p["full_brake_below"])}
    print(json.dumps(report, indent=1))
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
