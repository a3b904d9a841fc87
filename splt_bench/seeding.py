"""Seed streams. Every random draw in splt-bench starts from an explicit integer seed.

Dataset episode ``i`` of base seed ``s`` draws everything from ``SeedSequence(s, spawn_key=(i,))``,
so its stream does not depend on the shard layout or the number of workers. Five 64-bit words of
that sequence give, in order, the environment reset seed (word 0), the key of the oracle-parameter
generator (words 1-2) and the key of the action-noise generator (words 3-4), both Philox.
"""

from __future__ import annotations

import numpy as np


def episode_streams(base_seed: int, episode_id: int) -> tuple[int, np.random.Generator,
                                                              np.random.Generator]:
    """(reset-seed word, oracle-parameter rng, action-noise rng) of one dataset episode."""
    words = np.random.SeedSequence(base_seed, spawn_key=(episode_id,)).generate_state(5, np.uint64)
    return (int(words[0]), np.random.Generator(np.random.Philox(key=words[1:3])),
            np.random.Generator(np.random.Philox(key=words[3:5])))
