"""What a TT row on a MuJoCo control task would cost on this CPU: training updates and decisions.

    python benchmarks/tt_control_probe.py --task hopper-v2 --json benchmarks/tt-hopper-v2-probe.json

TT puts every dimension of a step in its own token: on hopper (11 observation dims, 3 action
dims, reward, value) a step is 16 tokens and the ``cpu`` recipe's 10-step window 160. The probe
times (1) the ``cpu`` recipe's training update (2 layers x 4 heads x 64, batch 256, one torch
thread) on random windows of that shape, and (2) one planning decision of the shipped TT agent
(its default beam: width 128, 2 expansions, horizon 5) for a batch of 10 episodes, the table's
evaluation batch, with a full 5-step context. The model's weights are untrained: the cost of a
decision does not depend on them. It projects the wall time of the issue's table (3 training
seeds x 2 datasets, 3,000 updates and 10 evaluation episodes of 1,000 steps each). Not shipped:
a measurement for the decision whether TT's row fits the CPU.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

import torch
from tt_attention_dropout import batch as windows  # random TT windows (a sibling script)

from splt_bench.agents.tt_beam import TTAgent, beam_plan
from splt_bench.core.io import atomic_write_json
from splt_bench.models import gpt
from splt_bench.models.tt import TT, TTConfig
from splt_bench.tasks import get_spec


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--task", default="hopper-v2")
    ap.add_argument("--updates", type=int, default=3)
    ap.add_argument("--decisions", type=int, default=3)
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--json", type=Path)
    args = ap.parse_args()
    torch.set_num_threads(1)
    spec = get_spec(args.task)
    cfg = TTConfig(obs_dim=spec.obs_dim, act_dim=spec.action_dim)
    model = TT(cfg)
    batch = windows(256, cfg.window, cfg.obs_dim, cfg.act_dim)
    model.discretiser.fit(torch.cat([batch["observations"], batch["actions"],
                                     batch["rewards"][..., None], batch["values"][..., None]],
                                    -1).reshape(-1, cfg.transition_dim).numpy())
    opt = torch.optim.AdamW(gpt.param_groups(model, 0.1), lr=6e-4)
    model.train()
    update_s = []
    for _ in range(args.updates):
        t0 = time.perf_counter()
        with torch.autocast("cpu", dtype=torch.bfloat16):
            loss, _ = model.loss(batch)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        update_s.append(time.perf_counter() - t0)
    model.eval()
    beam = TTAgent(model).cfg                                    # the shipped agent's beam
    steps = cfg.history * cfg.transition_dim + cfg.obs_dim     # 5 past steps and the present
    context = torch.randint(0, cfg.n_bins, (args.episodes, steps))
    context += torch.arange(steps) % cfg.transition_dim * cfg.n_bins
    decision_s = []
    gen = torch.Generator().manual_seed(0)
    with torch.no_grad():
        for _ in range(args.decisions):
            t0 = time.perf_counter()
            beam_plan(model, context, beam.horizon, beam, gen)
            decision_s.append(time.perf_counter() - t0)
    s_update, s_decision = statistics.median(update_s), statistics.median(decision_s)
    runs = 3 * 2                                                 # seeds x datasets
    train_h = runs * 3000 * s_update / 3600
    score_h = runs * spec.max_steps * s_decision / 3600          # 10 episodes in one batch
    report = {
        "what": f"TT on {spec.id}: one cpu-recipe training update (batch 256, {cfg.window}-step "
                f"windows of {cfg.transition_dim} tokens) and one beam decision for a batch of "
                f"{args.episodes} episodes (width {beam.beam_width}, {beam.n_expand} "
                f"expansions, horizon {beam.horizon}), 1 torch thread",
        "command": f"python benchmarks/tt_control_probe.py --task {spec.id} --updates "
                   f"{args.updates} --decisions {args.decisions} --episodes {args.episodes}",
        "load_average_1min": round(os.getloadavg()[0], 2),
        "s_per_update": round(s_update, 2), "s_per_decision": round(s_decision, 2),
        "tokens_per_window": cfg.window * cfg.transition_dim,
        "projection": {"runs": "3 training seeds x 2 datasets", "updates_per_run": 3000,
                       "decisions_per_run": spec.max_steps,
                       "training_hours": round(train_h, 1), "scoring_hours": round(score_h, 1),
                       "total_hours": round(train_h + score_h, 1)},
    }
    for k, v in report.items():
        print(f"{k}: {v}")
    if args.json:
        atomic_write_json(args.json, report)


if __name__ == "__main__":
    main()
