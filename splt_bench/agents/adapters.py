"""Agents from other tools' saved policies: ``d3rlpy:path=MODEL.d3`` and
``torchscript:path=POLICY.pt``.

Both files carry code. A ``.d3`` file is a pickle (d3rlpy's ``save``), and a TorchScript file is
a program. Loading either runs the author's code, exactly like ``package.module:factory``, so the
harness loads them only when named, and only in its agent worker process
(:func:`splt_bench.agents.loader.is_user_agent`). Each is loaded once per run and acts for every
episode of a batch in one call: observations (N, obs_dim) float32 -> actions (N, action_dim).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from splt_bench.core.agents import BatchAction
from splt_bench.tasks.spec import TaskSpec


def _file(path: str, kind: str) -> Path:
    p = Path(str(path))
    if not p.is_file():
        raise ValueError(f"path = {str(path)[:200]!r}: no such {kind} file")
    return p


class _Batched:
    batched = True

    def __init__(self, spec: TaskSpec) -> None:
        self.action_dim = spec.action_dim

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        pass

    def policy(self, observations: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        actions = np.asarray(self.policy(np.asarray(observations, np.float32)), np.float64)
        return BatchAction(actions.reshape(len(observations), self.action_dim))


class D3rlpyAgent(_Batched):
    """A d3rlpy 2.x algorithm saved with ``algo.save(path)`` (``d3rlpy.load_learnable``)."""

    def __init__(self, spec: TaskSpec, path: str) -> None:
        super().__init__(spec)
        try:
            import d3rlpy
        except ImportError:
            raise ValueError("the d3rlpy agent needs d3rlpy: pip install -c "
                             "constraints-d3rlpy.txt d3rlpy") from None
        self.algo = d3rlpy.load_learnable(str(_file(path, "d3rlpy model")), device=False)

    def policy(self, observations: np.ndarray) -> np.ndarray:
        return self.algo.predict(observations)


class TorchScriptAgent(_Batched):
    """A TorchScript module (``torch.jit.save``): float32 (N, obs_dim) in, (N, action_dim) out."""

    def __init__(self, spec: TaskSpec, path: str) -> None:
        super().__init__(spec)
        import torch

        self.module = torch.jit.load(str(_file(path, "TorchScript")), map_location="cpu").eval()

    def policy(self, observations: np.ndarray) -> np.ndarray:
        import torch

        with torch.inference_mode():
            return self.module(torch.from_numpy(observations)).float().numpy()
