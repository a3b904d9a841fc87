"""d3rlpy BC on the toy dataset through splt_bench.interop.d3rlpy (see README.md here)."""
import time
from pathlib import Path

import d3rlpy
import torch

from splt_bench.data import load
from splt_bench.interop.d3rlpy import to_mdp_dataset

torch.set_num_threads(1)
d3rlpy.seed(0)
t = time.time()
mdp = to_mdp_dataset(load("data/brake-or-go-v1"))
print("transitions", mdp.transition_count, "episodes", len(mdp.episodes))
bc = d3rlpy.algos.BCConfig(batch_size=256, learning_rate=1e-3).create(device=False)
bc.fit(mdp, n_steps=3000, n_steps_per_epoch=1000, show_progress=False, save_interval=10**6,
       experiment_name="bc", logger_adapter=d3rlpy.logging.NoopAdapterFactory())
Path("runs/d3").mkdir(parents=True, exist_ok=True)
bc.save("runs/d3/bc-s0.d3")
print("trained in", round(time.time() - t, 1), "s")
