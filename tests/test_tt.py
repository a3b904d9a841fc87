import pytest
import torch

from splt_bench.agents.tt_beam import BeamConfig, _Decoder, beam_plan, filter_logits
from splt_bench.models.gpt import OWN_CHUNK, PrefixKVCache, attention
from splt_bench.models.tt import TT, TTConfig

CFG = TTConfig(n_layer=1, n_head=2, n_embd=16, n_bins=10)


def test_discretiser_round_trip(rng):
    model = TT(CFG)
    data = rng.normal(size=(5000, CFG.transition_dim)) * [1, 5, 10, 0.1, 1, 2, 50]
    model.discretiser.fit(data)
    x = torch.as_tensor(data[:200], dtype=torch.float32)
    bins = model.discretiser.encode(x)
    assert bins.min() >= 0 and bins.max() < CFG.n_bins
    decoded = model.discretiser.decode(bins)
    width = (model.discretiser.edges[:, 1:] - model.discretiser.edges[:, :-1])
    lower = model.discretiser.edges[torch.arange(7), bins]
    assert torch.all(decoded >= lower - 1e-5)
    assert torch.all(decoded - lower <= width[torch.arange(7), bins] / 2 + 1e-5)
    assert torch.equal(model.discretiser.encode(decoded), bins)      # midpoints re-encode
    counts = torch.bincount(bins[:, 0], minlength=CFG.n_bins)
    assert counts.min() > 0                                           # quantile bins all used


def test_filters():
    logits = torch.tensor([[0.1, 0.2, 0.3, 0.4]]).log()
    kept = filter_logits(logits, cdf=0.6) > -1e8
    assert kept.tolist() == [[False, False, True, True]]              # 0.1 + 0.2 < 0.6 dropped
    assert (filter_logits(logits, k=1) > -1e8).tolist() == [[False, False, False, True]]


class RewardIsTheAction(TT):
    """Hand-made model: actions are bins 2 or 7 with equal odds, the reward is the action's bin,
    value and observations are bin 0. The token history rides in the KV cache (so it follows
    the beam's row selections)."""

    def logits(self, tokens, start, cache=None):
        n, d = self.cfg.n_bins, self.cfg.transition_dim
        new = tokens.float()[:, None, :, None]
        history, _ = cache.append(0, new, new)
        seq = history[:, 0, :, 0].long()
        b, t = tokens.shape
        out = torch.full((b, t, n), -1e9)
        next_dim = (start + t) % d
        if next_dim == self.cfg.obs_dim:                              # an action token is next
            out[:, -1, [2, 7]] = 0.0
        elif next_dim == self.cfg.obs_dim + 1:                        # reward: the action's bin
            out[torch.arange(b), -1, seq[:, -1] % n] = 0.0
        else:
            out[:, -1, 0] = 0.0
        return out


def test_beam_search_finds_the_best_action():
    model = RewardIsTheAction(CFG)
    model.discretiser.edges.copy_(torch.arange(11.0).expand(7, 11))  # bin i decodes to i + .5
    context = torch.zeros(3, CFG.obs_dim, dtype=torch.long) + torch.arange(4) * CFG.n_bins
    cfg = BeamConfig(beam_width=8, n_expand=2, horizon=3, cdf_act=None)
    best, value, _ = beam_plan(model, context, 3, cfg, torch.Generator().manual_seed(0))
    assert best.tolist() == [[7]] * 3
    gamma = CFG.gamma
    expected = sum(gamma ** k * 7.5 for k in range(3)) + gamma ** 3 * 0.5
    assert torch.allclose(value[:, 0], torch.full((3,), expected))   # the best kept beam


def test_shared_prefix_cache_gives_the_plain_cache_results(rng):
    torch.manual_seed(0)
    model = TT(TTConfig(n_layer=2, n_head=2, n_embd=16, n_bins=10, dropout=0.0)).eval()
    model.discretiser.fit(rng.normal(size=(500, 7)))
    context = torch.randint(0, 10, (3, 2 * 7 + 4)) + (torch.arange(18) % 7) * 10
    cfg = BeamConfig(beam_width=6, n_expand=2, horizon=3)
    shared = beam_plan(model, context, 3, cfg, torch.Generator().manual_seed(1))
    plain = beam_plan(model, context, 3, cfg, torch.Generator().manual_seed(1),
                      shared_prefix=False)
    assert torch.equal(shared[0], plain[0])
    assert torch.allclose(shared[1], plain[1], atol=1e-5)


def test_distinct_sequences_sharing_rows_keep_the_plans_bit_for_bit(rng):
    """Equal sequences share a cache row (the default): the plans, the kept values and the
    random stream equal those of a row per sequence, bit for bit, with either cache and at
    prefix lengths where rows' places matter to the kernels and where they do not; and the
    model runs fewer rows."""
    torch.manual_seed(0)
    model = TT(TTConfig(n_layer=2, n_head=4, n_embd=64, n_bins=20, dropout=0.0)).eval()
    model.discretiser.fit(rng.normal(size=(500, 7)))
    with torch.no_grad():
        model.heads.mul_(40.0)                         # peaked: samples repeat, as trained
    run = _Decoder._run
    rows = []

    def counted(self, tokens):
        rows.append(tokens.shape[0])
        return run(self, tokens)

    cfg = BeamConfig(beam_width=32, n_expand=2, horizon=3)
    ran = {True: 0, False: 0}
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(_Decoder, "_run", counted)
        for steps in (0, 1, 2):                        # prefixes of 4, 11 and 18 tokens
            length = 7 * steps + 4
            context = torch.randint(0, 20, (3, length)) + (torch.arange(length) % 7) * 20
            for shared in (True, False):
                out = {}
                for distinct in (True, False):
                    gen = torch.Generator().manual_seed(steps)
                    rows.clear()
                    plan = beam_plan(model, context, 3, cfg, gen, shared, distinct)
                    out[distinct] = (*plan, gen.get_state())
                    ran[distinct] += sum(rows)
                for a, b in zip(out[True], out[False], strict=True):
                    assert torch.equal(a, b)
    assert ran[True] < 0.8 * ran[False]


def test_prefix_cache_attends_as_full_attention_through_growth_and_selections():
    """Decoding one token at a time through the shared-prefix cache: every output equals causal
    attention over all of the row's keys, while its buffers grow past several capacities and
    rows are expanded and re-selected (group-major) between tokens."""
    g = torch.Generator().manual_seed(0)
    n, H, D, prefix, steps = 2, 2, 4, 5, 4 * OWN_CHUNK

    def randn(*shape):
        return torch.randn(*shape, generator=g)

    cache = PrefixKVCache(n_layer=1, block_size=prefix + steps)
    pk, pv = randn(n, H, prefix, D), randn(n, H, prefix, D)
    cache.attend(0, randn(n, H, prefix, D), pk, pv, causal=True)
    keys, values, w = pk, pv, 1                        # each row's full keys, materialised
    for step in range(steps):
        if step % 5 == 1:                              # expand (first time) or re-select
            grow = 2 if w == 1 else 1
            rows = torch.cat([grp * w + torch.randint(0, w, (w * grow,), generator=g)
                              for grp in range(n)])
            w *= grow
            cache.select(rows)
            keys, values = keys[rows], values[rows]
        q, k, v = randn(n * w, H, 1, D), randn(n * w, H, 1, D), randn(n * w, H, 1, D)
        out = cache.attend(0, q, k, v, causal=True)
        keys, values = torch.cat([keys, k], dim=2), torch.cat([values, v], dim=2)
        assert torch.allclose(out, attention(q, keys, values, causal=True), atol=1e-6)
        assert cache.length == prefix + step + 1
    with pytest.raises(ValueError, match="holds"):     # past the block size
        cache.attend(0, q, k, v, causal=True)
