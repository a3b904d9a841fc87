"""Oracles: each task's privileged autopilot family, used for data generation and as a baseline.

An oracle module provides ``autopilot(spec, **params)`` (the built-in ``autopilot`` agent) and
``dataset_policy(spec, recipe, oracle_rngs, noise_rngs)``, which draws each episode's oracle
parameters from the dataset recipe and returns the batched data-collection policy and those
parameters (stored in the dataset's episode table).
"""
