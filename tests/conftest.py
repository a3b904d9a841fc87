from __future__ import annotations

import numpy as np
import pytest

from splt_bench.tasks import get_spec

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
