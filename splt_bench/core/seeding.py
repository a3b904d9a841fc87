"""Seed streams. Every random draw in splt-bench starts from an explicit integer seed.

Dataset episode ``i`` of base seed ``s`` draws everything from ``SeedSequence(s, spawn_key=(i,))``,
so its stream does not depend on the shard layout or the number of workers. Five 64-bit words of
that sequence give, in order, the environment reset seed (word 0), the key of the oracle-parameter
generator (words 1-2) and the key of the action-noise generator (words 3-4), both Philox.

Per-episode streams outside datasets are ``default_rng([seed, tag])`` with one named
:class:`Stream` tag each, so two consumers of one episode seed never share a stream. The tags
are part of the published bytes (datasets, results): never renumber one.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np


class Stream(IntEnum):
    """The tag of every per-episode random stream (``default_rng([seed, tag])``)."""

    BRAKE_OR_GO_ORACLE = 1    # the toy IDM oracle's per-step behaviour noise
    RANDOM_AGENT = 2          # the built-in ``random`` agent's actions
    AUTOPILOT_NOISE = 3       # driving autopilots' action noise when scored (not in datasets)
    NOCRASH_SUMO = 7          # the NoCrash simulator's own draws (SUMO seed, traffic, lights)


BOOTSTRAP_SEED = 0               # the harness's bootstrap resamples of confidence intervals


def simulator_stream(seed: int) -> np.random.Generator:
    """A vectorised simulator's own generator of episode seed ``seed`` (the toy task's)."""
    return np.random.default_rng(int(seed))


def reference_uniforms(seed: int, n: int) -> np.ndarray:
    """``n`` uniforms of the legacy ``RandomState(seed)``: the reference code's per-episode
    draws of the toy's evaluation protocol (scenario: the first two; scored z_p: the third)."""
    return np.random.RandomState(int(seed)).random_sample(n)


def stream(seed: int, tag: Stream) -> np.random.Generator:
    """The generator of stream ``tag`` of episode seed ``seed``."""
    return np.random.default_rng([int(seed), int(tag)])


def episode_streams(base_seed: int, episode_id: int) -> tuple[int, np.random.Generator,
                                                              np.random.Generator]:
    """(reset-seed word, oracle-parameter rng, action-noise rng) of one dataset episode."""
    words = np.random.SeedSequence(base_seed, spawn_key=(episode_id,)).generate_state(5, np.uint64)
    return (int(words[0]), np.random.Generator(np.random.Philox(key=words[1:3])),
            np.random.Generator(np.random.Philox(key=words[3:5])))
