"""Does TT train as well with ``lane-blocks`` masks as with ``lanes`` on a long window?

    python benchmarks/lane_blocks_check.py --dataset data/hopper-v2-medium --masks lanes \\
        --updates 300 --json benchmarks/lane-blocks-check-hopper-lanes.json

The ``cpu`` TT recipe on a dataset whose windows reach ``BLOCKED_FROM`` tokens (hopper-v2: 160),
for ``--updates`` updates (the recipe's warmup and cosine schedule over that many), one torch
thread, fp32, seed 0. Records the training loss of every update and, at the end, the eval-mode
loss (no dropout) on 8 fixed batches of 256 windows drawn with their own seed. Run it once per
mask kind with the same arguments; the two runs share the seed, the data and every batch, and
differ only in their dropout masks (and the attention code that applies them).
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from dropout_masks import dataset_workload  # this folder's script (run from it, as above)

from splt_bench.core.io import atomic_write_json
from splt_bench.core.memory import keep_freed_memory
from splt_bench.data import load
from splt_bench.models import checkpoint
from splt_bench.models.train import train


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--dataset", type=Path, required=True)
    ap.add_argument("--masks", required=True)
    ap.add_argument("--updates", type=int, default=300)
    ap.add_argument("--json", required=True)
    args = ap.parse_args()
    keep_freed_memory()
    torch.set_num_threads(1)
    dataset = load(args.dataset)
    mcfg, windows, _, cfg = dataset_workload("tt", args.dataset)
    torch.manual_seed(0)
    model = checkpoint.build("tt", dataclasses.asdict(mcfg), "tt")
    model.fit_discretiser(windows)
    losses: list[float] = []
    real_loss = model.loss

    def recorded(batch):
        loss, logs = real_loss(batch)
        if model.training:
            losses.append(float(loss.detach()))
        return loss, logs

    model.loss = recorded
    run = dataclasses.replace(cfg, updates=args.updates, dropout_masks=args.masks, bf16=False,
                              threads=1, seed=0, checkpoint_every=10**9)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as out:
        train(model, "tt", windows, run, Path(out) / "run", {}, progress=False)
    wall = time.perf_counter() - started
    model.eval()
    picks = np.random.default_rng(12345).integers(0, len(windows["mask"]), (8, 256))
    with torch.no_grad():
        held = [float(real_loss({k: torch.as_tensor(v[rows]) for k, v in windows.items()})[0])
                for rows in picks]
    tokens = mcfg.transition_dim * mcfg.window
    report = {"what": __doc__.split("\n")[0], "dataset": str(args.dataset),
              "dataset_manifest_sha256": dataset.sha256,
              "task": dataset.task_id, "tokens_per_window": tokens, "masks": args.masks,
              "updates": args.updates, "seed": 0, "threads": 1, "wall_s": round(wall, 1),
              "s_per_update": round(wall / args.updates, 3),
              "train_loss": [round(x, 5) for x in losses],
              "train_loss_last50_mean": float(np.mean(losses[-50:])),
              "eval_loss_batches": held, "eval_loss_mean": float(np.mean(held)),
              "torch": torch.__version__}
    atomic_write_json(Path(args.json), report)
    print(f"{args.masks}: {wall:.0f} s, {wall / args.updates:.2f} s/update, last-50 train loss "
          f"{report['train_loss_last50_mean']:.4f}, eval loss {report['eval_loss_mean']:.4f}")


if __name__ == "__main__":
    main()
