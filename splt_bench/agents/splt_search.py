"""The SPLT planner (paper section 4.3): every (policy latent, world latent) pair in one batch.

At each step, for each live episode, the context (last k observations and executed actions) is
repeated once per latent pair (c^(n_w + n_pi) candidates). The policy and world decoders then
alternate for h = min(horizon, steps left) steps, deterministically: a_i from the policy decoder
at the token of s_i, then s_{i+1}, r_i and V_i from the world decoder at the token of a_i. Each
candidate scores R_ij = sum_i gamma^i r_i + gamma^h V_{h-1}; the planner picks the policy latent
``argmax_i agg_j R_ij`` (agg = min for SPLT), executes its first action and replans next step.

Decoding is incremental: each decoder keeps a KV cache, so a step feeds only its new tokens
(``cached=False`` recomputes the whole sequence at every call, for tests and benchmarks). All
episodes scored together are planned in the same batch.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from typing import Any

import numpy as np
import torch

from splt_bench.agents.history import StepHistory
from splt_bench.core.agents import BatchAction, PredictionTerms
from splt_bench.models.latents import enumerate_latents, pair_indices
from splt_bench.models.sequence import StepDecoder
from splt_bench.models.splt import SPLT
from splt_bench.tasks.spec import TaskSpec

log = logging.getLogger(__name__)

AGGREGATIONS = ("min", "max", "mean", "cvar:<alpha>")


def parse_aggregation(text: str) -> tuple[str, float]:
    if text in ("min", "max", "mean"):
        return text, 0.0
    kind, _, alpha = text.partition(":")
    try:
        value = float(alpha)
    except ValueError:
        value = -1.0
    if kind != "cvar" or not 0.0 < value <= 1.0:
        raise ValueError(f"planner = {text!r} should be one of {', '.join(AGGREGATIONS)} "
                         "with 0 < alpha <= 1")
    return kind, value


def aggregate(returns: torch.Tensor, how: str) -> torch.Tensor:
    """Aggregate R (N, n_world, n_policy) over world latents -> (N, n_policy)."""
    kind, alpha = parse_aggregation(how)
    if kind == "min":
        return returns.min(dim=1).values
    if kind == "max":
        return returns.max(dim=1).values
    if kind == "mean":
        return returns.mean(dim=1)
    worst = max(1, math.ceil(alpha * returns.shape[1]))
    return returns.sort(dim=1).values[:, :worst].mean(dim=1)


class _Stream:
    """The token sequence of one decoder, decoded incrementally or recomputed in full.

    The context is the same for every candidate but for its latent, so the cached stream runs
    it once per distinct latent and then repeats the cache rows to all candidates.
    """

    def __init__(self, decoder: StepDecoder, z_emb: torch.Tensor, cached: bool) -> None:
        self.decoder, self.z_emb, self.cached = decoder, z_emb, cached
        self.cache = decoder.gpt.new_cache() if cached else None
        self.pending: list[torch.Tensor] = []
        self.all: list[torch.Tensor] = []

    def prefill(self, tokens: torch.Tensor, z_distinct: torch.Tensor, rows: torch.Tensor,
                read: bool) -> dict[str, torch.Tensor] | None:
        """Context tokens (B_distinct, T, E); candidate b uses distinct row ``rows[b]``.

        With ``read``, returns the heads at the last context token, one row per candidate.
        """
        if not self.cached:
            self.all.append(tokens[rows])
            return self.last() if read else None
        h = self.decoder.hidden(tokens, 0, z_distinct, self.cache)
        self.cache.select(rows)
        if not read:
            return None
        return {k: v[rows] for k, v in self.decoder.read(h[:, -1]).items()}

    def push(self, tokens: torch.Tensor) -> None:              # (B, n, E)
        self.pending.append(tokens)
        self.all.append(tokens)

    def last(self) -> dict[str, torch.Tensor]:
        """Head outputs at the last token."""
        if self.cached:
            new = torch.cat(self.pending, dim=1)
            h = self.decoder.hidden(new, self.cache.length, self.z_emb, self.cache)
        else:
            h = self.decoder.hidden(torch.cat(self.all, dim=1), 0, self.z_emb)
        self.pending = []
        return self.decoder.read(h[:, -1])


def _context(decoder: StepDecoder, obs_n: torch.Tensor, act_n: torch.Tensor) -> torch.Tensor:
    """Tokens o_0, a_0, ..., o_{k-1} of one decoder: (B, 2k - 1, E)."""
    t = decoder.tokens
    parts = [t.interleave(obs_n[:, :-1], act_n)] if obs_n.shape[1] > 1 else []
    return torch.cat([*parts, t.embed_obs(obs_n[:, -1:])], dim=1)


@torch.inference_mode()
def plan(model: SPLT, obs: torch.Tensor, act: torch.Tensor, horizon: int, agg: str = "min",
         cached: bool = True) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor,
                                       dict[str, np.ndarray]]:
    """Plan for N episodes from raw contexts obs (N, k, obs_dim) and act (N, k - 1, act_dim).

    Returns (first actions (N, act_dim), chosen returns (N,), all returns (N, C_w, C_pi),
    the plan's trace: :func:`plan_trace`).
    """
    cfg, nm = model.cfg, model.norm
    pol, world = model.policy_decoder, model.world_decoder
    n, c_w, c_pi = obs.shape[0], cfg.c ** cfg.n_w, cfg.c ** cfg.n_pi
    w_of, pi_of = pair_indices(cfg.n_w, cfg.n_pi, cfg.c)        # (C,) each
    C = len(w_of)
    episode = torch.arange(n).repeat_interleave(C)              # candidates episode-major
    pi_rows = episode * c_pi + pi_of.repeat(n)                  # into (N c_pi) distinct rows
    w_rows = episode * c_w + w_of.repeat(n)                     # into (N c_w) distinct rows
    emb_pi = pol.latent(enumerate_latents(cfg.n_pi, cfg.c)).repeat(n, 1)      # (N c_pi, E)
    emb_w = world.latent(enumerate_latents(cfg.n_w, cfg.c)).repeat(n, 1)      # (N c_w, E)
    obs_n, act_n = nm.norm("obs", obs), nm.norm("act", act)

    policy = _Stream(pol, emb_pi[pi_rows], cached)
    a_n = policy.prefill(_context(pol, obs_n.repeat_interleave(c_pi, 0),
                                  act_n.repeat_interleave(c_pi, 0)), emb_pi, pi_rows,
                         read=True)["action"]                   # (N C, act_dim)
    first_action = nm.denorm("act", a_n)
    worlds = _Stream(world, emb_w[w_rows], cached)
    worlds.prefill(_context(world, obs_n.repeat_interleave(c_w, 0),
                            act_n.repeat_interleave(c_w, 0)), emb_w, w_rows, read=False)
    s = obs[:, -1].repeat_interleave(C, dim=0)                  # raw current state (N C, D)

    total = torch.zeros(n * C)
    for i in range(horizon):
        if i > 0:
            a_n = policy.last()["action"]
        worlds.push(world.tokens.embed_act(a_n[:, None]))
        out = worlds.last()
        total += cfg.gamma ** i * nm.denorm("reward", out["reward"])[:, 0]
        if i == horizon - 1:
            total += cfg.gamma ** horizon * nm.denorm("value", out["value"])[:, 0]
            break
        s = s + nm.denorm("delta", out["delta"])
        s_n = nm.norm("obs", s)[:, None]
        policy.push(torch.cat([pol.tokens.embed_act(a_n[:, None]), pol.tokens.embed_obs(s_n)],
                              dim=1))
        worlds.push(world.tokens.embed_obs(s_n))

    returns = candidate_grid(total, n, c_w, c_pi)
    best, score = select(returns, agg)
    # the first action depends on the policy latent only: take it from world latent 0
    actions = candidate_grid(first_action, n, c_w, c_pi)
    return (actions[torch.arange(n), 0, best], score, returns,
            plan_trace(returns, actions, best))


def plan_trace(returns: torch.Tensor, actions: torch.Tensor, best: torch.Tensor
               ) -> dict[str, np.ndarray]:
    """Per-decision facts of a plan: returns R (N, n_world, n_policy), first actions
    (N, n_world, n_policy, act_dim) and the chosen policy latents (N,) -> name -> (N,)."""
    rows = returns[torch.arange(len(best)), :, best]                 # (N, n_world) chosen row
    facts = {"chosen_min": rows.min(1).values, "chosen_max": rows.max(1).values,
             "chosen_mean": rows.mean(1)}
    facts["world_spread"] = facts["chosen_max"] - facts["chosen_min"]
    picks = {}
    for how in ("min", "max", "mean"):
        picks[how], facts[f"best_{how}"] = select(returns, how)
    first = actions[:, 0]                                            # (N, n_policy, act_dim)
    n = torch.arange(len(best))
    differ = (first[n, picks["min"]] - first[n, picks["max"]]).abs().amax(-1) > 1e-6
    facts["min_max_disagree"] = differ.float()
    return {k: v.double().numpy() for k, v in facts.items()}


def candidate_grid(values: torch.Tensor, n: int, n_world: int, n_policy: int) -> torch.Tensor:
    """(N C, ...) candidate values -> (N, n_world, n_policy, ...): [episode, j, i]."""
    return values.view(n, n_world, n_policy, *values.shape[1:])


def select(returns: torch.Tensor, agg: str) -> tuple[torch.Tensor, torch.Tensor]:
    """argmax_i agg_j R[:, j, i] -> (best policy index (N,), its aggregated return (N,))."""
    scores = aggregate(returns, agg)                            # (N, n_policy)
    best = scores.argmax(dim=1)
    return best, scores[torch.arange(len(best)), best]


class SPLTAgent:
    """A batched agent that replans with :func:`plan` at every step."""

    batched = True

    def __init__(self, model: SPLT, planner: str = "min", horizon: int | None = None,
                 history: int | None = None, cached: bool = True) -> None:
        parse_aggregation(planner)
        self.model, self.agg, self.cached = model, planner, cached
        self.horizon = horizon or model.cfg.horizon
        self.history = history or model.cfg.history
        if 2 * (self.history + self.horizon) > model.cfg.block_size:
            raise ValueError(f"history {self.history} + horizon {self.horizon} exceed the "
                             f"model's block of {model.cfg.block_size // 2} steps")
        untrained = self.history + self.horizon - model.cfg.window
        if untrained > 0:
            log.warning("SPLT plans history %d + horizon %d steps, past its %d-step training "
                        "window: the positions of its last %d steps were never trained",
                        self.history, self.horizon, model.cfg.window, untrained)
        self.steps = StepHistory(0, 0)
        # R_ij: discounted rewards over the horizon plus the discounted value beyond it
        self.prediction_terms = PredictionTerms(model.cfg.gamma, self.horizon, bootstrap=True)

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        from splt_bench.tasks.registry import action_space

        space = action_space(task.id)
        self.low, self.high = space.low, space.high
        self.max_steps = task.max_steps
        self.steps = StepHistory(len(seeds), len(self.low))

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        n = len(self.steps.obs)
        actions = np.zeros((n, len(self.low)), np.float32)
        predicted = np.full(n, np.nan)
        trace: dict[str, np.ndarray] = {}
        slots = np.flatnonzero(live)
        self.steps.add_observations(observations, slots)
        for t, group, obs, act in self.steps.contexts(slots, self.history):
            h = min(self.horizon, self.max_steps - (t - 1))
            a, r, _, facts = plan(self.model, obs, act, h, self.agg, self.cached)
            a = np.clip(a.numpy(), self.low, self.high)
            actions[group], predicted[group] = a, r.numpy()
            for name, values in facts.items():
                trace.setdefault(name, np.full(n, np.nan))[group] = values
        self.steps.add_actions(actions, slots)
        return BatchAction(actions, predicted, trace=trace)


def from_checkpoint(model, meta: dict[str, Any], spec: TaskSpec,
                    **options: Any) -> tuple[SPLTAgent, dict[str, Any]]:
    """The agent of a checkpoint of this kind (its options are the agent's keyword arguments)."""
    return SPLTAgent(model, **options), {}
