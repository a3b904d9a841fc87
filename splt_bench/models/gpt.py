"""The one GPT block and stack shared by SPLT, DT, TT and BC (after minGPT / nanoGPT).

Pre-LN blocks: x + attn(LN(x)), then x + MLP(LN(x)) with a 4x GELU MLP; a final LayerNorm. The
attention is causal or full (the SPLT encoders), and can decode incrementally with a
:class:`KVCache` holding each layer's keys and values.

Dropout masks come one of three ways (:data:`DROPOUT_MASKS`, chosen per training run by
``TrainConfig.dropout_masks`` through :func:`use_dropout_masks`): ``"bernoulli"``, torch's own
``F.dropout`` and the attention dropout inside ``scaled_dot_product_attention`` (one Bernoulli
draw per element: the paper recipe, and every run whose config has no ``dropout_masks``);
``"lanes"`` (:func:`lane_dropout`: the same inverted dropout with its keep mask cut from 16-bit
lanes of random 64-bit words, about 3x faster to draw on CPU, and the training attention written
out, :func:`_lane_attention`); or ``"lane-blocks"`` (the ``cpu`` recipes): ``lanes``, but a
window of at least :data:`BLOCKED_FROM` tokens attends block by block and recomputes its
weights in the backward pass (:class:`_BlockedAttention`), which keeps a long window's
(B, H, T, T) weights out of memory. All draw from torch's global generator, so a seeded run is
reproducible each way; they give different masks (``lanes`` and ``lane-blocks`` the same below
:data:`BLOCKED_FROM` tokens), hence different weights from the same seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from splt_bench.core.errors import SpltBenchError
from splt_bench.models.config import DROPOUT_MASKS


@dataclass
class GPTConfig:
    n_layer: int = 4
    n_head: int = 8
    n_embd: int = 128
    dropout: float = 0.1
    block_size: int = 20      # tokens the positional embedding covers


@dataclass
class SequenceModelConfig:
    """Fields every sequence model shares; subclasses define ``block_size``."""

    obs_dim: int = 4
    act_dim: int = 1
    n_layer: int = 4           # the SPLT sizes for every Transformer (reference configs)
    n_head: int = 8
    n_embd: int = 128
    dropout: float = 0.1
    window: int = 10           # training window, steps
    history: int = 5           # context at test time, steps

    @property
    def block_size(self) -> int:
        raise NotImplementedError

    def gpt(self) -> GPTConfig:
        return GPTConfig(self.n_layer, self.n_head, self.n_embd, self.dropout, self.block_size)


class KVCache:
    """Keys and values per layer, each (B, n_head, L, head_dim), grown by concatenation.

    (Preallocated buffers written in place were measured slower for the planner's small
    batches: 15 ms against 9 ms per SPLT decision on 2 cores.)
    """

    def __init__(self, n_layer: int, block_size: int) -> None:
        self.block_size = block_size
        self.k: list[torch.Tensor | None] = [None] * n_layer
        self.v: list[torch.Tensor | None] = [None] * n_layer

    @property
    def length(self) -> int:
        return 0 if self.k[0] is None else self.k[0].shape[2]

    def append(self, layer: int, k: torch.Tensor, v: torch.Tensor
               ) -> tuple[torch.Tensor, torch.Tensor]:
        """Add (B, H, T, D) keys and values; returns all of them so far."""
        if self.k[layer] is not None:
            k = torch.cat([self.k[layer], k], dim=2)
            v = torch.cat([self.v[layer], v], dim=2)
        if k.shape[2] > self.block_size:
            raise ValueError(f"KV cache holds {self.block_size} tokens, asked for {k.shape[2]}")
        self.k[layer], self.v[layer] = k, v
        return k, v

    def select(self, rows: torch.Tensor) -> None:
        """Keep (and repeat) batch rows: row b of the new cache is row ``rows[b]`` of the old."""
        self.k = [None if k is None else k[rows] for k in self.k]
        self.v = [None if v is None else v[rows] for v in self.v]

    def attend(self, layer: int, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor,
               causal: bool) -> torch.Tensor:
        """Append the new keys and values, then attend the queries over everything cached."""
        k, v = self.append(layer, k, v)
        return attention(q, k, v, causal)


OWN_CHUNK = 8     # the least a full PrefixKVCache buffer grows by, in tokens


class PrefixKVCache(KVCache):
    """A cache whose first append is a prefix shared by groups of rows (a beam search).

    The prefix is stored once per group (N rows); later tokens are stored per row, and rows
    stay grouped: after :meth:`select`, row b belongs to group ``b // (B / N)``, so every
    selection must keep rows group-major with equal group sizes. Single-token queries attend to
    the shared prefix by a batched matmul per group, which avoids copying the prefix for every
    row on each append and selection. ``append`` returns the full keys per row (materialised).

    Each row's own keys and values live in the plain cache's lists ``k``, ``v``, as buffers
    (B, H, capacity, D) that are never concatenated: a new token is written in place, attention
    reads the filled part as a view, a selection copies the filled part once, and a full buffer
    grows by half its capacity (at least :data:`OWN_CHUNK` tokens). Growing (B, H, L, D)
    tensors by concatenation instead copied every earlier token at every token: the same
    plans, 1.1-1.3x slower (``benchmarks/tt_beam_cache.py``).
    """

    def __init__(self, n_layer: int, block_size: int) -> None:
        super().__init__(n_layer, block_size)
        self.pk: list[torch.Tensor | None] = [None] * n_layer
        self.pv: list[torch.Tensor | None] = [None] * n_layer
        self.own = [0] * n_layer                         # own tokens filled, per layer
        self.group = torch.zeros(0, dtype=torch.long)   # group of each row, set by the prefix

    @property
    def length(self) -> int:
        return (0 if self.pk[0] is None else self.pk[0].shape[2]) + self.own[0]

    def _store_prefix(self, layer: int, k: torch.Tensor, v: torch.Tensor) -> None:
        self.pk[layer], self.pv[layer] = k, v
        self.group = torch.arange(k.shape[0])

    def _append_own(self, layer: int, k: torch.Tensor, v: torch.Tensor
                    ) -> tuple[torch.Tensor, torch.Tensor]:
        B, H, T, D = k.shape
        start = self.own[layer]
        end = start + T
        if end + self.pk[layer].shape[2] > self.block_size:
            raise ValueError(f"KV cache holds {self.block_size} tokens")
        buf_k, buf_v = self.k[layer], self.v[layer]
        if buf_k is None or end > buf_k.shape[2]:              # grow by half, copy once
            capacity = 0 if buf_k is None else buf_k.shape[2]
            capacity = max(end, capacity + max(OWN_CHUNK, capacity // 2))
            grown_k, grown_v = k.new_empty(B, H, capacity, D), v.new_empty(B, H, capacity, D)
            if start:
                grown_k[:, :, :start] = buf_k[:, :, :start]
                grown_v[:, :, :start] = buf_v[:, :, :start]
            buf_k, buf_v = self.k[layer], self.v[layer] = grown_k, grown_v
        buf_k[:, :, start:end] = k
        buf_v[:, :, start:end] = v
        self.own[layer] = end
        return buf_k[:, :, :end], buf_v[:, :, :end]

    def append(self, layer: int, k: torch.Tensor, v: torch.Tensor
               ) -> tuple[torch.Tensor, torch.Tensor]:
        if self.pk[layer] is None:
            self._store_prefix(layer, k, v)
            return k, v
        own_k, own_v = self._append_own(layer, k, v)
        return (torch.cat([self.pk[layer][self.group], own_k], dim=2),
                torch.cat([self.pv[layer][self.group], own_v], dim=2))

    def select(self, rows: torch.Tensor) -> None:
        self._regroup(rows)
        self.k = [self._rows(k, rows, n) for k, n in zip(self.k, self.own, strict=True)]
        self.v = [self._rows(v, rows, n) for v, n in zip(self.v, self.own, strict=True)]

    def _regroup(self, rows: torch.Tensor) -> None:
        """The selected rows' groups; they must stay group-major with equal group sizes."""
        group = self.group[rows]
        n = self.pk[0].shape[0]
        if len(group) % n or not torch.equal(
                group, torch.arange(n).repeat_interleave(len(group) // n)):
            raise ValueError("PrefixKVCache rows must stay group-major with equal group sizes")
        self.group = group

    @staticmethod
    def _rows(buf: torch.Tensor | None, rows: torch.Tensor, filled: int) -> torch.Tensor | None:
        """A buffer of the same capacity holding the selected rows' filled part."""
        if buf is None:
            return None
        out = buf.new_empty(len(rows), *buf.shape[1:])
        torch.index_select(buf[:, :, :filled], 0, rows, out=out[:, :, :filled])
        return out

    def attend(self, layer: int, q: torch.Tensor, k: torch.Tensor, v: torch.Tensor,
               causal: bool) -> torch.Tensor:
        B, H, T, D = q.shape
        if self.pk[layer] is None:
            self._store_prefix(layer, k, v)
            return attention(q, k, v, causal)
        if T != 1:
            raise ValueError("PrefixKVCache decodes one token at a time after the prefix")
        n = self.pk[layer].shape[0]                                    # rows are group-major
        own_k, own_v = self._append_own(layer, k, v)                   # (B, H, L_own, D)
        qg = q.view(n, B // n, H, D).transpose(1, 2)                   # (n, H, w, D)
        scale = D ** -0.5
        s_pre = (qg @ self.pk[layer].transpose(-1, -2)) * scale        # (n, H, w, L_pre)
        s_own = (q @ own_k.transpose(-1, -2))[:, :, 0] * scale         # (B, H, L_own)
        s_own = s_own.view(n, B // n, H, -1).transpose(1, 2)           # (n, H, w, L_own)
        p = torch.cat([s_pre, s_own], dim=-1).softmax(-1)
        split = s_pre.shape[-1]
        y = p[..., :split] @ self.pv[layer]                            # (n, H, w, D)
        p_own = p[..., split:].transpose(1, 2).reshape(B, H, 1, -1)
        return y.transpose(1, 2).reshape(B, H, 1, D) + p_own @ own_v


_WORD_MIN = torch.iinfo(torch.int64).min


def _lane_keep(shape: torch.Size, p: float, dtype: torch.dtype, device: torch.device,
               generator: torch.Generator | None = None) -> torch.Tensor:
    """A 0/1 keep mask of ``shape``, cut from 16-bit lanes of random int64 words drawn from
    torch's global generator (or ``generator``): an element is dropped where its lane (as
    int16) is below ``-32768 + round(65536 p)``, so the drop rate is ``round(65536 p) / 65536``
    (0.1 -> 0.100006). One word per 4 elements instead of one Bernoulli draw per element."""
    n = shape.numel()
    words = torch.empty((n + 3) // 4, dtype=torch.int64, device=device).random_(
        _WORD_MIN, None, generator=generator)
    # keep = (lane >= threshold), computed as clamp(lane - threshold + 1, 0, 1) in float32
    # (exact for 16-bit integers): the same mask as the comparison, without its slow bool
    # tensor and conversion on CPU
    lanes = words.view(torch.int16)[:n].view(shape).to(torch.float32)
    return lanes.sub_(-32768 + round(65536 * p) - 1).clamp_(0.0, 1.0).to(dtype)


def lane_dropout(x: torch.Tensor, p: float) -> torch.Tensor:
    """Inverted dropout (zero with probability p, else scale by 1 / (1 - p)) with a
    :func:`_lane_keep` mask; differentiable in ``x`` like ``F.dropout``."""
    if p <= 0.0:
        return x
    if p >= 1.0:
        return x * 0.0
    return x * _lane_keep(x.shape, p, x.dtype, x.device).mul_(1.0 / (1.0 - p))


def _dropout(x: torch.Tensor, p: float, masks: str) -> torch.Tensor:
    """Training-mode dropout with the run's masks (:data:`DROPOUT_MASKS`)."""
    return F.dropout(x, p, True) if masks == "bernoulli" else lane_dropout(x, p)


def _causal_bias(T: int, L: int, dtype: torch.dtype, device: torch.device) -> torch.Tensor:
    """(T, L): 0 where query i (at position L - T + i) may see key j, -inf above that diagonal;
    added inside the batched product, its backward passes the gradient through."""
    return torch.full((T, L), float("-inf"), dtype=dtype, device=device).triu(L - T + 1)


def _lane_attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, causal: bool,
                    dropout: float) -> torch.Tensor:
    """Training attention with a :func:`_lane_keep` mask on the weights, written out: scaled
    scores (the causal mask added inside the batched product), softmax, dropout, weighted
    values; (B, H, T, D) queries over (B, H, L, D) keys and values -> (B, H, T, D). The scale
    sits on the queries and the 1 / (1 - p) on the output, which are smaller than the
    (B, H, T, L) weights, so each of those passes costs less."""
    if not 0.0 < dropout < 1.0:
        raise ValueError(f"attention dropout {dropout} should be in (0, 1)")
    B, H, T, D = q.shape
    L = k.shape[2]
    q = (q * D ** -0.5).reshape(B * H, T, D)
    k_t = k.reshape(B * H, L, D).transpose(1, 2)                       # (B H, D, L)
    scores = (torch.baddbmm(_causal_bias(T, L, q.dtype, q.device), q, k_t) if causal
              else q @ k_t)                                              # (B H, T, L)
    weights = scores.softmax(-1) * _lane_keep(scores.shape, dropout, scores.dtype, q.device)
    y = (weights @ v.reshape(B * H, L, -1)) * (1.0 / (1.0 - dropout))
    return y.view(B, H, T, -1)


# lane-blocks: windows of at least BLOCKED_FROM tokens attend block by block (below it the
# whole-window _lane_attention is faster); the block layout fixes which generator draws which
# mask, so these constants are part of the mask definition: changing them is a new mask kind
BLOCKED_FROM = 96
_QUERY_BLOCK = 64           # query rows per block
_BLOCK_WEIGHTS = 1 << 18    # about this many attention weights per block


def _blocks(rows: int, T: int, causal: bool) -> list[tuple[int, int, int, int, int]]:
    """The blocks of a (rows, T, T) attention, in order: (r0, r1, i0, i1, keys): batch rows
    r0..r1 and queries i0..i1 over keys 0..keys (causal: up to the block's last query)."""
    out = []
    for i0 in range(0, T, _QUERY_BLOCK):
        i1 = min(T, i0 + _QUERY_BLOCK)
        keys = i1 if causal else T
        group = max(1, _BLOCK_WEIGHTS // ((i1 - i0) * keys))
        out.extend((r0, min(rows, r0 + group), i0, i1, keys) for r0 in range(0, rows, group))
    return out


class _BlockedAttention(torch.autograd.Function):
    """Attention with dropout on the weights, block by block (:func:`_blocks`), that keeps no
    weights for the backward pass: it recomputes each block's scores, softmax and mask there
    (flash-attention style). Block n's keep mask is :func:`_lane_keep` drawn from a generator
    seeded with ``seed + n``, in the forward and again in the backward pass. q (R, T, D) comes
    scaled; k, v (R, T, D) -> (R, T, D)."""

    @staticmethod
    def _weights(q, k, block, causal, p, seed, generator):
        r0, r1, i0, i1, keys = block
        kt = k[r0:r1, :keys].transpose(1, 2)                           # (G, D, keys)
        if causal:     # the block's queries are the last i1 - i0 of its keys' positions
            bias = _causal_bias(i1 - i0, keys, q.dtype, q.device)
            scores = torch.baddbmm(bias, q[r0:r1, i0:i1], kt)        # (G, i1 - i0, keys)
        else:
            scores = q[r0:r1, i0:i1] @ kt
        generator.manual_seed(seed)
        return scores.softmax(-1), _lane_keep(scores.shape, p, q.dtype, q.device, generator)

    @staticmethod
    def forward(ctx, q, k, v, causal: bool, p: float, seed: int):
        out = torch.empty_like(q)
        generator = torch.Generator(device=q.device)
        for n, block in enumerate(_blocks(q.shape[0], q.shape[1], causal)):
            r0, r1, i0, i1, keys = block
            w, keep = _BlockedAttention._weights(q, k, block, causal, p, seed + n, generator)
            out[r0:r1, i0:i1] = w.mul_(keep) @ v[r0:r1, :keys]
        out.mul_(1.0 / (1.0 - p))
        ctx.save_for_backward(q, k, v, out)
        ctx.causal, ctx.p, ctx.seed = causal, p, seed
        return out

    @staticmethod
    def backward(ctx, d_out):
        q, k, v, out = ctx.saved_tensors
        causal, p, seed = ctx.causal, ctx.p, ctx.seed
        dq, dk, dv = torch.zeros_like(q), torch.zeros_like(k), torch.zeros_like(v)
        # softmax backward: dS = W (dW - rowsum(dW W)), and rowsum(dW W) = rowsum(dO O)
        delta = (d_out * out).sum(-1, keepdim=True)                     # (R, T, 1)
        generator = torch.Generator(device=q.device)
        for n, block in enumerate(_blocks(q.shape[0], q.shape[1], causal)):
            r0, r1, i0, i1, keys = block
            w, keep = _BlockedAttention._weights(q, k, block, causal, p, seed + n, generator)
            do = d_out[r0:r1, i0:i1]                                    # (G, i1 - i0, D)
            dv[r0:r1, :keys] += (w * keep).transpose(1, 2) @ do
            dw = (do @ v[r0:r1, :keys].transpose(1, 2)).mul_(keep).mul_(1.0 / (1.0 - p))
            ds = dw.sub_(delta[r0:r1, i0:i1]).mul_(w)                  # (G, i1 - i0, keys)
            dq[r0:r1, i0:i1] = ds @ k[r0:r1, :keys]
            dk[r0:r1, :keys] += ds.transpose(1, 2) @ q[r0:r1, i0:i1]
        dv.mul_(1.0 / (1.0 - p))
        return dq, dk, dv, None, None, None


def _blocked_attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, causal: bool,
                       dropout: float) -> torch.Tensor:
    """Training attention of a long window (``lane-blocks``): :class:`_BlockedAttention`, in
    float32 or wider (bf16 inputs and autocast too); (B, H, T, D) queries, keys and values ->
    (B, H, T, D). Its blocks' seed comes from torch's global generator, so a seeded run
    repeats."""
    if not 0.0 < dropout < 1.0:
        raise ValueError(f"attention dropout {dropout} should be in (0, 1)")
    B, H, T, D = q.shape
    seed = int(torch.randint(0, 1 << 62, (1,)))
    with torch.autocast(q.device.type, enabled=False):
        dtype = torch.promote_types(q.dtype, torch.float32)          # bf16 -> float32
        y = _BlockedAttention.apply((q.to(dtype) * D ** -0.5).reshape(B * H, T, D),
                                    k.to(dtype).reshape(B * H, T, D),
                                    v.to(dtype).reshape(B * H, T, D), causal, dropout, seed)
    return y.view(B, H, T, D)


def use_dropout_masks(model: nn.Module, masks: str) -> None:
    """Train every GPT inside ``model`` with ``masks`` (one of :data:`DROPOUT_MASKS`)."""
    if masks not in DROPOUT_MASKS:      # a training state's or recipe's value: untrusted
        raise SpltBenchError(f"dropout_masks = {masks!r} should be one of "
                             f"{', '.join(DROPOUT_MASKS)}")
    for module in model.modules():
        if isinstance(module, GPT):
            module.dropout_masks = masks


def attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, causal: bool,
              dropout: float = 0.0) -> torch.Tensor:
    """SDPA of (B, H, T, D) queries over (B, H, L, D) keys; causal queries sit at the end."""
    T, L = q.shape[2], k.shape[2]
    mask, is_causal = None, False
    if causal and T == L:
        is_causal = True
    elif causal:   # T new queries at positions L - T .. L - 1 attend to keys 0 .. their own
        mask = torch.arange(L, device=q.device)[None, :] <= torch.arange(
            L - T, L, device=q.device)[:, None]
    return F.scaled_dot_product_attention(q, k, v, attn_mask=mask, is_causal=is_causal,
                                          dropout_p=dropout)


def _layer_norm(ln: nn.LayerNorm, x: torch.Tensor) -> torch.Tensor:
    return F.layer_norm(x, ln.normalized_shape, ln.weight, ln.bias, ln.eps)


class SelfAttention(nn.Module):
    def __init__(self, cfg: GPTConfig) -> None:
        super().__init__()
        assert cfg.n_embd % cfg.n_head == 0
        self.n_head, self.dropout = cfg.n_head, cfg.dropout
        self.qkv = nn.Linear(cfg.n_embd, 3 * cfg.n_embd)
        self.proj = nn.Linear(cfg.n_embd, cfg.n_embd)
        self.resid_drop = nn.Dropout(cfg.dropout)

    def forward(self, x: torch.Tensor, causal: bool, cache: KVCache | None = None,
                layer: int = 0, masks: str = "bernoulli") -> torch.Tensor:
        # the submodules' own functions on their parameters, called directly: the planner's
        # small steps pay per Python call (same ops, same order, same random draws)
        B, T, E = x.shape
        q, k, v = F.linear(x, self.qkv.weight, self.qkv.bias).view(
            B, T, 3, self.n_head, E // self.n_head).permute(2, 0, 3, 1, 4).unbind(0)
        if cache is not None:                            # q, k, v: (B, H, T, E / H)
            y = cache.attend(layer, q, k, v, causal)
        elif self.training and self.dropout > 0.0 and masks != "bernoulli":
            blocked = masks == "lane-blocks" and T >= BLOCKED_FROM
            y = (_blocked_attention if blocked else _lane_attention)(q, k, v, causal,
                                                                     self.dropout)
        else:
            y = attention(q, k, v, causal, self.dropout if self.training else 0.0)
        y = F.linear(y.transpose(1, 2).reshape(B, T, E), self.proj.weight, self.proj.bias)
        return _dropout(y, self.resid_drop.p, masks) if self.training else y   # (B, T, E)


class Block(nn.Module):
    def __init__(self, cfg: GPTConfig) -> None:
        super().__init__()
        self.ln1, self.ln2 = nn.LayerNorm(cfg.n_embd), nn.LayerNorm(cfg.n_embd)
        self.attn = SelfAttention(cfg)
        self.mlp = nn.Sequential(nn.Linear(cfg.n_embd, 4 * cfg.n_embd), nn.GELU(),
                                 nn.Linear(4 * cfg.n_embd, cfg.n_embd), nn.Dropout(cfg.dropout))

    def forward(self, x: torch.Tensor, causal: bool, cache: KVCache | None, layer: int,
                masks: str = "bernoulli"):
        x = x + self.attn.forward(_layer_norm(self.ln1, x), causal, cache, layer, masks)
        fc, _, out, drop = self.mlp                      # Linear, GELU (exact), Linear, Dropout
        y = F.linear(F.gelu(F.linear(_layer_norm(self.ln2, x), fc.weight, fc.bias)),
                     out.weight, out.bias)
        return x + (_dropout(y, drop.p, masks) if self.training else y)


class GPT(nn.Module):
    """A stack of blocks over token embeddings (B, T, E) -> hidden states (B, T, E)."""

    dropout_masks = "bernoulli"           # set per training run by use_dropout_masks

    def __init__(self, cfg: GPTConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.drop = nn.Dropout(cfg.dropout)
        self.blocks = nn.ModuleList(Block(cfg) for _ in range(cfg.n_layer))
        self.ln_f = nn.LayerNorm(cfg.n_embd)

    def forward(self, x: torch.Tensor, causal: bool = True,
                cache: KVCache | None = None) -> torch.Tensor:
        masks = self.dropout_masks
        if self.training:
            x = _dropout(x, self.drop.p, masks)
        for i, block in enumerate(self.blocks):
            x = block.forward(x, causal, cache, i, masks)
        return _layer_norm(self.ln_f, x)

    def new_cache(self) -> KVCache:
        return KVCache(self.cfg.n_layer, self.cfg.block_size)


def init_weights(module: nn.Module) -> None:
    """minGPT init: Linear and Embedding weights N(0, 0.02), zero biases, LayerNorm (1, 0)."""
    if isinstance(module, nn.Linear | nn.Embedding):
        nn.init.normal_(module.weight, mean=0.0, std=0.02)
        if isinstance(module, nn.Linear) and module.bias is not None:
            nn.init.zeros_(module.bias)
    elif isinstance(module, nn.LayerNorm):
        nn.init.ones_(module.weight)
        nn.init.zeros_(module.bias)


def param_groups(model: nn.Module, weight_decay: float) -> list[dict]:
    """AdamW groups: decay the weights of Linear layers only (minGPT's rule)."""
    decay, no_decay = [], []
    for module in model.modules():
        for name, p in module.named_parameters(recurse=False):
            if not p.requires_grad:
                continue
            (decay if isinstance(module, nn.Linear) and name == "weight" else no_decay).append(p)
    return [{"params": decay, "weight_decay": weight_decay},
            {"params": no_decay, "weight_decay": 0.0}]
