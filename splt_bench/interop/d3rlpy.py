"""A suite dataset as a d3rlpy 2.x ``MDPDataset``, with every transition kept.

d3rlpy stores one observation per row and takes the next row's observation as a transition's
next observation; an episode that ends without a terminal (a timeout) then loses its last
transition, because nothing follows its last row. :func:`mdp_arrays` keeps it: after the last
row of every truncated episode it appends one row holding the episode's final observation
(the last row's ``next_observation``), with zero action and reward, and marks *that* row as
the timeout. A terminated episode needs no extra row (d3rlpy keeps a terminal transition, its
next observation unused). So ``to_mdp_dataset(ds).transition_count`` equals the dataset's rows.

Install d3rlpy beside the suite with ``pip install -c constraints-d3rlpy.txt d3rlpy`` (d3rlpy
2.8 pins gymnasium 1.0.0; that file is the suite's tested pins with it).
"""

from __future__ import annotations

import numpy as np

from splt_bench.core.errors import SpltBenchError
from splt_bench.data.reader import OfflineDataset


def mdp_arrays(dataset: OfflineDataset) -> dict[str, np.ndarray]:
    """observations (R, obs_dim), actions (R, act_dim), rewards (R, 1), terminals and timeouts
    (R,) float32, R = rows + truncated episodes (see the module docstring)."""
    obs, act = dataset.column("observation"), dataset.column("action")
    rew, nxt = dataset.column("reward"), dataset.column("next_observation")
    term, trunc = dataset.column("terminated"), dataset.column("truncated")
    ends = np.flatnonzero(term | trunc)
    pad = ends[~term[ends]]                          # last rows of truncated episodes
    at = pad + 1                                     # insert the padding row after each
    observations = np.insert(obs, at, nxt[pad], axis=0)
    actions = np.insert(act, at, np.zeros((len(pad), act.shape[1]), act.dtype), axis=0)
    rewards = np.insert(rew, at, 0.0)
    terminals = np.insert(term.astype(np.float32), at, 0.0)
    timeouts = np.insert(np.zeros(len(term), np.float32), at, 1.0)
    return {"observations": observations.astype(np.float32),
            "actions": actions.astype(np.float32),
            "rewards": rewards.astype(np.float32)[:, None],
            "terminals": terminals, "timeouts": timeouts}


def to_mdp_dataset(dataset: OfflineDataset):
    """``d3rlpy.dataset.MDPDataset`` of every transition of ``dataset``."""
    try:
        from d3rlpy.dataset import MDPDataset
    except ImportError:
        raise SpltBenchError("to_mdp_dataset needs d3rlpy: pip install -c "
                             "constraints-d3rlpy.txt d3rlpy") from None
    a = mdp_arrays(dataset)
    return MDPDataset(a["observations"], a["actions"], a["rewards"], a["terminals"],
                      a["timeouts"])
