from __future__ import annotations

import os

import numpy as np
import pytest
import torch

from splt_bench.tasks import get_spec

os.environ.setdefault("OMP_NUM_THREADS", "1")   # worker processes the tests start inherit it
torch.set_num_threads(1)   # every test runs torch on one thread (2-core machines, CI)

TOY = "brake-or-go-v1"


@pytest.fixture(scope="session")
def toy_spec():
    return get_spec(TOY)


@pytest.fixture(scope="session")
def small_dataset(tmp_path_factory):
    """A 2,000-step toy dataset in 5 shards (shared, read-only use)."""
    from splt_bench.data.generate import generate

    path = tmp_path_factory.mktemp("data") / "toy"
    generate(TOY, 2000, 0, path, episodes_per_shard=12, progress=False)
    return path


@pytest.fixture
def rng():
    return np.random.default_rng(1234)
