"""splt-bench: offline RL benchmarks for stochastic driving, built around the SPLT Transformer.

Importing the package registers every task as a Gymnasium environment
(``gymnasium.make("splt_bench/BrakeOrGo-v1")``); the registration uses string entry points, so no
simulator is imported until an environment is made.
"""

from splt_bench.core.versions import __version__
from splt_bench.tasks.registry import register_gymnasium_envs

__all__ = ["__version__"]

register_gymnasium_envs()
