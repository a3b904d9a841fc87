"""Trajectory Transformer beam search (Janner et al. 2021; TT's ``beam_plan``).

Per decision: the context (the last ``history`` transitions and the current observation) is
repeated ``beam_width`` times; for each of h steps the beam is expanded ``n_expand`` times,
action tokens are sampled with filtering (``cdf_act``: drop the least likely tokens holding
that much mass; ``k_act``: keep the top k), reward and value tokens are sampled and their
expectations scored as ``sum gamma^k r_k + gamma^(t+1) V_t``, the best ``beam_width``
sequences are kept, and the next observation is decoded greedily (``k_obs = 1``). The first
action of the best sequence is executed. Defaults are TT's (beam 128, n_expand 2, cdf_act 0.6)
with the SPLT paper's horizon 5; ``aggressive=true`` is the paper's TT(a): no cdf filter,
k_act 20. Decoding reuses a KV cache whose rows follow the beam; equal sequences share a row.

Value tokens of the context: the reference masks value tokens in attention and fills them with a
placeholder; our TT attends to them, so a placeholder at the top bin (``value_context=top``,
the reference's placeholder) tells the model that every past step had the best possible future,
and it plans as if the leader never brakes (measured: 23.7 / 50 % on the toy task for seed 1).
The default ``value_context=predicted`` fills each past value token with the value the model
itself predicted for that transition when it was planned.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch

from splt_bench.agents.history import StepHistory
from splt_bench.core.agents import BatchAction, PredictionTerms
from splt_bench.models.gpt import KVCache, PrefixKVCache
from splt_bench.models.tt import TT
from splt_bench.tasks.spec import TaskSpec


@dataclass
class BeamConfig:
    beam_width: int = 128
    n_expand: int = 2
    horizon: int = 5
    cdf_act: float | None = 0.6
    k_act: int | None = None
    k_obs: int = 1


AGGRESSIVE = dict(cdf_act=None, k_act=20)
# distinct sequences are run in whole blocks of this many rows per group, as a beam's own
# 128 and 256 are: torch and BLAS compute a row the same way in any such batch, but not in
# batches of 1-3 rows, and small products take another kernel (measured on AVX2; a test
# checks the plans)
ROW_BLOCK = 16


def _in_blocks(rows: int) -> int:
    """``rows`` rounded up to whole :data:`ROW_BLOCK` s."""
    return -(-rows // ROW_BLOCK) * ROW_BLOCK


@functools.cache
def rows_position_free(length: int, width: int, n_head: int, head_dim: int) -> bool:
    """Whether :meth:`PrefixKVCache.attend` gives a beam row the same bits wherever the row
    sits among ``width`` rows per group and however many rows (whole :data:`ROW_BLOCK` s) the
    group has, after a prefix of ``length`` tokens: a probe on random inputs, rows drawn with
    repeats into groups of each such height. Not always so: on AVX2, MKL's kernel for a short
    prefix (5-11 tokens) rounds rows 0-3 (mod 4) of a product differently, so equal sequences
    in the plain beam can differ in their last bits, and sharing their row would change the
    plans."""
    gen = torch.Generator().manual_seed(0)
    groups = 2

    def qkv(x: torch.Tensor) -> list[torch.Tensor]:               # as SelfAttention makes them
        return list(x.permute(2, 0, 3, 1, 4).unbind(0))            # (rows, H, tokens, D) x 3

    prefix = qkv(torch.randn(groups, length, 3, n_head, head_dim, generator=gen))
    step = torch.randn(groups * width, 1, 3, n_head, head_dim, generator=gen)

    def attend(order: torch.Tensor) -> torch.Tensor:            # rows per group in this order
        cache = PrefixKVCache(1, length + 1)
        cache.attend(0, *prefix, causal=True)
        cache.select(torch.arange(groups).repeat_interleave(len(order) // groups))
        return cache.attend(0, *qkv(step[order]), causal=True)

    whole = attend(torch.arange(groups * width))
    tallest = _in_blocks(width)
    for height in [*range(ROW_BLOCK, tallest, 2 * ROW_BLOCK), tallest]:
        order = torch.cat([g * width + torch.randint(width, (height,), generator=gen)
                           for g in range(groups)])            # repeats in other places
        if not torch.equal(attend(order), whole[order]):
            return False
    return True


def filter_logits(logits: torch.Tensor, cdf: float | None = None, k: int | None = None
                  ) -> torch.Tensor:
    """TT's filters: keep the top ``k``; drop the least likely tokens holding ``cdf`` mass."""
    out = logits.clone()
    if k is not None:
        kth = logits.topk(k, dim=-1).values[..., -1:]
        out[logits < kth] = -1e9
    if cdf is not None:
        probs = out.softmax(-1)
        sorted_probs = probs.sort(dim=-1).values
        below = sorted_probs.cumsum(-1) < cdf
        # the largest probability whose ascending cumulative mass is still below cdf
        threshold = torch.where(below, sorted_probs, torch.zeros_like(sorted_probs)).amax(-1)
        out[probs <= threshold[..., None]] = -1e9
    return out


class _Decoder:
    """Token-by-token sampling with a KV cache over a batch of sequences, in groups (the
    episodes; the context is each group's first tokens).

    Sequences whose tokens are all equal so far share one cache row, so the model runs once
    per distinct sequence: a trained beam holds few (the filtered action samples repeat, and
    the observation is decoded greedily); on the toy task 28 % of the rows remain, padding
    included. ``inv`` (B,) is each sequence's cache row; the cache's rows are group-major with
    the same count per group (:class:`PrefixKVCache`'s layout), in whole :data:`ROW_BLOCK` s,
    padded with repeats of a group's first row. Sampling draws one token per sequence from its
    row's probabilities, so the random stream and the plans are those of a row per sequence
    (``distinct=False``): the same bits, where :func:`rows_position_free` holds (checked by
    the tests and ``benchmarks/tt_beam_distinct.py``).
    """

    def __init__(self, model: TT, generator: torch.Generator, shared_prefix: bool = True,
                 distinct: bool = True) -> None:
        self.model, self.gen, self.distinct = model, generator, distinct
        cache = PrefixKVCache if shared_prefix else KVCache
        self.cache = cache(model.gpt.cfg.n_layer, model.gpt.cfg.block_size)
        self.length = 0
        self.vocab = model.cfg.transition_dim * model.cfg.n_bins
        self.next_logits = torch.zeros(0)          # (U, n_bins): per cache row
        self.inv = torch.zeros(0, dtype=torch.long)  # (B,): each sequence's cache row
        self.per_group = 1                         # cache rows per group

    def start(self, context: torch.Tensor) -> None:                   # (N, L) token ids
        self._run(context)
        self.inv = torch.arange(context.shape[0])

    def _run(self, tokens: torch.Tensor) -> None:                     # (U, T) one per row
        logits = self.model.logits(tokens, self.length, self.cache)
        self.length += tokens.shape[1]
        self.next_logits = logits[:, -1]

    def select(self, rows: torch.Tensor) -> None:
        """Keep (and repeat) sequences: sequence b is now sequence ``rows[b]``."""
        self.inv = self.inv[rows]

    def _append(self, tokens: torch.Tensor) -> None:                  # (B,) token ids
        if not self.distinct:                    # a cache row per sequence
            self.cache.select(self.inv)
            self._run(tokens[:, None])
            self.inv = torch.arange(len(tokens))
            return
        n = self.next_logits.shape[0] // self.per_group                 # groups
        keys, inverse = torch.unique(self.inv * self.vocab + tokens, return_inverse=True)
        parent = keys // self.vocab                                     # sorted: group-major
        group = parent // self.per_group
        counts = torch.bincount(group, minlength=n)
        width = _in_blocks(int(counts.max()))
        first = counts.cumsum(0) - counts                               # group's first key
        slot = group * width + torch.arange(len(keys)) - first[group]   # padded position
        source = first.repeat_interleave(width)                         # pad: group's first
        source[slot] = torch.arange(len(keys))
        self.cache.select(parent[source])
        self._run((keys % self.vocab)[source, None])
        self.inv, self.per_group = slot[inverse], width

    def sample(self, dim: int, cdf: float | None = None, k: int | None = None,
               greedy: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
        """Sample the next token (dimension ``dim``) of every sequence; returns
        (bins (B,), probs (B, n_bins))."""
        logits = filter_logits(self.next_logits.float(), cdf, k)         # (U, n_bins)
        probs = logits.softmax(-1)[self.inv]                              # (B, n_bins)
        bins = probs.argmax(-1) if greedy else torch.multinomial(probs, 1, generator=self.gen)[
            :, 0]
        self._append(bins + dim * self.model.cfg.n_bins)
        return bins, probs


@torch.inference_mode()
def beam_plan(model: TT, context: torch.Tensor, horizon: int, cfg: BeamConfig,
              generator: torch.Generator, shared_prefix: bool = True, distinct: bool = True
              ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Context token ids (N, L) -> first action bins (N, act_dim), the kept beams' values
    (N, width), best first, and the best beam's predicted value of its first transition (N,).

    ``shared_prefix`` keeps the context's keys once per episode (:class:`PrefixKVCache`);
    False copies them into every beam row (the plain cache; same results, slower).
    ``distinct`` runs the model once per distinct sequence (:class:`_Decoder`); False once
    per beam row (same results, slower).
    """
    mc = model.cfg
    n = context.shape[0]
    obs_dims = range(mc.obs_dim)
    act_dims = range(mc.obs_dim, mc.obs_dim + mc.act_dim)
    r_dim, v_dim = mc.obs_dim + mc.act_dim, mc.obs_dim + mc.act_dim + 1
    if distinct and shared_prefix:      # rows may share only where their place does not matter
        gc = model.gpt.cfg
        distinct = all(rows_position_free(context.shape[1], w, gc.n_head, gc.n_embd // gc.n_head)
                       for w in {cfg.beam_width * cfg.n_expand, cfg.beam_width})
    dec = _Decoder(model, generator, shared_prefix, distinct)
    dec.start(context)
    width = 1
    rewards = torch.zeros(n, horizon + 1)
    first = torch.zeros(n, mc.act_dim, dtype=torch.long)
    first_value = torch.zeros(n)
    discounts = mc.gamma ** torch.arange(horizon + 1, dtype=torch.float32)
    values = torch.zeros(n)
    for t in range(horizon):
        expand = (cfg.beam_width if t == 0 else 1) * cfg.n_expand
        rows = torch.arange(n * width).repeat_interleave(expand)      # episode-major
        dec.select(rows)
        rewards, first, first_value = rewards[rows], first[rows], first_value[rows]
        actions = torch.stack([dec.sample(dim, cfg.cdf_act, cfg.k_act)[0] for dim in act_dims],
                              dim=1)
        if t == 0:
            first = actions
        _, r_probs = dec.sample(r_dim)
        _, v_probs = dec.sample(v_dim)
        rewards = rewards.clone()
        rewards[:, t] = model.discretiser.expectation(r_probs, r_dim)
        rewards[:, t + 1] = model.discretiser.expectation(v_probs, v_dim)
        if t == 0:
            first_value = rewards[:, 1].clone()
        scores = (rewards[:, :t + 2] * discounts[:t + 2]).sum(-1).view(n, -1)
        width = min(cfg.beam_width, scores.shape[1])
        values, keep = scores.topk(width, dim=1)                        # (N, width)
        keep = (keep + torch.arange(n)[:, None] * scores.shape[1]).flatten()
        dec.select(keep)
        rewards, first, first_value = rewards[keep], first[keep], first_value[keep]
        if t < horizon - 1:
            for dim in obs_dims:
                dec.sample(dim, k=cfg.k_obs, greedy=cfg.k_obs == 1)
    best = first.view(n, width, -1)[:, 0]                               # topk is sorted
    return best, values, first_value.view(n, width)[:, 0]


class TTAgent:
    """A batched agent that replans with :func:`beam_plan` at every step."""

    batched = True

    def __init__(self, model: TT, aggressive: bool = False, beam_width: int = 128,
                 n_expand: int = 2, horizon: int = 5, history: int | None = None,
                 value_context: str = "predicted") -> None:
        if value_context not in ("predicted", "top"):
            raise ValueError(f"value_context = {value_context!r} should be 'predicted' or 'top'")
        self.value_context = value_context
        extra = AGGRESSIVE if aggressive else {}
        self.model = model
        self.cfg = BeamConfig(beam_width=beam_width, n_expand=n_expand, horizon=horizon,
                              **extra)
        self.history = history or model.cfg.history
        # a beam's value: discounted rewards over the horizon plus the discounted value beyond
        self.prediction_terms = PredictionTerms(model.cfg.gamma, horizon, bootstrap=True)

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        from splt_bench.tasks.registry import action_space

        space = action_space(task.id)
        self.low, self.high, self.max_steps = space.low, space.high, task.max_steps
        self.generator = torch.Generator().manual_seed(int(seeds[0]) if len(seeds) else 0)
        self.steps = StepHistory(len(seeds), len(space.low), extras=("reward", "value"))
        self.last_value = np.zeros(len(seeds))
        self.top = float(self.model.discretiser.edges[-1, -1])

    def observe_batch(self, rewards: np.ndarray, live: np.ndarray) -> None:
        slots = np.flatnonzero(live)
        values = (np.full(len(self.last_value), self.top) if self.value_context == "top"
                  else self.last_value)
        self.steps.add_extra("reward", rewards, slots)
        self.steps.add_extra("value", values, slots)

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        mc = self.model.cfg
        n = len(self.steps.obs)
        actions = np.zeros((n, mc.act_dim), np.float32)
        predicted = np.full(n, np.nan)
        trace = {"beam_value": np.full(n, np.nan), "beam_spread": np.full(n, np.nan)}
        slots = np.flatnonzero(live)
        self.steps.add_observations(observations, slots)
        # t observations seen (t - 1 transitions done); the context is the last k transitions
        for t, group, obs, act in self.steps.contexts(slots, self.history + 1):
            k = obs.shape[1] - 1
            past = torch.cat([obs[:, :-1], act, torch.as_tensor(
                self.steps.extras(group, t, k + 1))], dim=2)          # (G, k, transition_dim)
            now = obs[:, -1]
            tokens = self.model.tokenize(past) if k else torch.zeros(len(group), 0, dtype=int)
            obs_bins = self.model.discretiser.encode(
                torch.cat([now, torch.zeros(len(group), mc.transition_dim - mc.obs_dim)], 1)
            )[:, :mc.obs_dim] + torch.arange(mc.obs_dim) * mc.n_bins
            context = torch.cat([tokens, obs_bins], dim=1)
            h = min(self.cfg.horizon, self.max_steps - (t - 1))
            bins, value, first_value = beam_plan(self.model, context, h, self.cfg,
                                                 self.generator)
            self.last_value[group] = first_value.numpy()
            dims = torch.arange(mc.obs_dim, mc.obs_dim + mc.act_dim).expand_as(bins)
            raw = self.model.discretiser.decode(bins, dims).numpy()
            actions[group] = np.clip(raw, self.low, self.high)
            predicted[group] = trace["beam_value"][group] = value[:, 0].numpy()
            trace["beam_spread"][group] = (value[:, 0] - value[:, -1]).numpy()
        self.steps.add_actions(actions, slots)
        return BatchAction(actions, predicted, trace=trace)


def from_checkpoint(model, meta: dict[str, Any], spec: TaskSpec,
                    **options: Any) -> tuple[TTAgent, dict[str, Any]]:
    """The agent of a checkpoint of this kind (its options are the agent's keyword arguments)."""
    return TTAgent(model, **options), {}
