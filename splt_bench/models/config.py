"""Training settings shared by every model kind (the model's own config is its module's)."""

from __future__ import annotations

import json
import math
from dataclasses import MISSING, dataclass, field, fields
from typing import Any

# training settings that do not change the weights: ignored by resume checks and run grouping
RUNTIME_ONLY = ("checkpoint_every", "threads")
# settings that change the weights but not their distribution (like the CPU a run trains on):
# ignored by run grouping and by the finished-run check, kept by resume (a run continues with
# the masks it started with)
SAME_DISTRIBUTION = ("dropout_masks",)
# what a training setting was before it became one: stored configs and training states written
# earlier lack the field and trained this way
LEGACY_TRAIN = {"dropout_masks": "bernoulli"}
# how dropout draws its masks (splt_bench.models.gpt): torch's per-element Bernoulli draws,
# 16-bit lanes of random 64-bit words (lane_dropout), or those lanes with the attention of long
# windows computed block by block, each block's mask from its own seeded generator
DROPOUT_MASKS = ("bernoulli", "lanes", "lane-blocks")


def with_defaults(cfg_cls: type, stored: Any) -> Any:
    """A stored model config (JSON) with the fields ``cfg_cls`` gained since it was written at
    their defaults: how a checkpoint loads, so an older run of one configuration is the same."""
    if not isinstance(stored, dict):
        return stored
    return json.loads(json.dumps(
        {**{f.name: f.default for f in fields(cfg_cls) if f.default is not MISSING}, **stored}))


@dataclass
class TrainConfig:
    """Optimisation settings; defaults are the reference code's."""

    updates: int = 19_500          # toy: n_epochs_ref 5 -> about 5e6 windows at batch 256
    batch_size: int = 256
    lr: float = 1e-4
    weight_decay: float = 0.1
    betas: tuple[float, float] = (0.9, 0.95)
    grad_clip: float = 1.0
    warmup: int = 0                # linear warmup updates
    schedule: str = "constant"     # "constant" or "cosine" (to min_lr_frac x lr) after warmup
    min_lr_frac: float = 0.1
    bf16: bool = False             # bf16 autocast on the CPU
    dropout_masks: str = "bernoulli"   # "bernoulli" (torch's), "lanes" or "lane-blocks" (faster)
    seed: int = 0
    checkpoint_every: int = 500
    threads: int | None = None     # torch intra-op threads (None: torch's default)
    extra: dict[str, Any] = field(default_factory=dict)

    def lr_at(self, update: int) -> float:
        if update < self.warmup:
            return self.lr * (update + 1) / self.warmup
        if self.schedule == "constant":
            return self.lr
        if self.schedule == "cosine":
            progress = (update - self.warmup) / max(1, self.updates - self.warmup)
            floor = self.min_lr_frac * self.lr
            return floor + (self.lr - floor) * 0.5 * (1 + math.cos(math.pi * min(1.0, progress)))
        raise ValueError(f"schedule = {self.schedule!r} should be 'constant' or 'cosine'")
