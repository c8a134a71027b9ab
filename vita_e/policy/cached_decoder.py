"""Greedy decoding with a key/value cache: one new row per step instead of the whole prefix.

:meth:`ControllerNet.decode` (training, and the reference here) runs the decoder over
the whole prefix at every step and projects the memory's keys and values again each
time. The decoder is causal, so the row for position ``t`` depends only on positions
``<= t``: keeping each layer's self-attention keys/values of the earlier positions,
and the memory's cross-attention keys/values computed once per turn, gives the same
logits (to float rounding) for one row's work. That is what a switch turn's
``[INST]`` text needs on this CPU: it must be complete within the spec's decision
deadline while the other model infers (docs/runtime.md).

It reads the weights of the ``nn.TransformerDecoder`` in place (``norm_first``,
GELU, no dropout at inference), so checkpoints are unchanged.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import torch
import torch.nn.functional as F
from torch import nn

if TYPE_CHECKING:
    from vita_e.policy.controller import ControllerNet


def _heads(x: torch.Tensor, heads: int) -> torch.Tensor:
    """(1, T, d) -> (1, heads, T, d / heads)."""
    b, t, d = x.shape
    return x.view(b, t, heads, d // heads).transpose(1, 2)


def _merge(x: torch.Tensor) -> torch.Tensor:
    """(1, heads, T, hd) -> (1, T, heads * hd)."""
    b, h, t, hd = x.shape
    return x.transpose(1, 2).reshape(b, t, h * hd)


class CachedDecoder:
    """One turn's decoding state: the memory's keys/values and the prefix's, per layer.

    ``step(token)`` feeds the next input token (``<bos>`` first) and returns the
    logits (V,) for the token after it - the last row of ``net.decode`` over the
    prefix fed so far.
    """

    @torch.no_grad()
    def __init__(self, net: ControllerNet, mem: torch.Tensor, pad: torch.Tensor) -> None:
        self.net = net
        self.layers: list[nn.TransformerDecoderLayer] = list(net.decoder.layers)  # type: ignore[arg-type]
        self.heads = net.cfg.heads
        d = net.cfg.dim
        # Cross-attention: the memory's keys/values are the same at every step.
        self._mem_kv: list[tuple[torch.Tensor, torch.Tensor]] = []
        for layer in self.layers:
            w, b = layer.multihead_attn.in_proj_weight, layer.multihead_attn.in_proj_bias
            k = F.linear(mem, w[d:2 * d], b[d:2 * d])
            v = F.linear(mem, w[2 * d:], b[2 * d:])
            self._mem_kv.append((_heads(k, self.heads), _heads(v, self.heads)))
        # Padding rows of the memory are never attended to (key_padding_mask True).
        self._mem_mask = torch.zeros(pad.shape, dtype=mem.dtype).masked_fill(
            pad, float("-inf"))[:, None, None, :]
        self._self_kv: list[tuple[torch.Tensor, torch.Tensor] | None] = [None] * len(self.layers)
        self.position = 0

    @torch.no_grad()
    def step(self, token: int) -> torch.Tensor:
        net, d = self.net, self.net.cfg.dim
        if self.position >= net.pos_emb.shape[1]:
            raise ValueError(f"decoder: position {self.position} is past the "
                             f"{net.pos_emb.shape[1]} positions the model has")
        x = (net.tok_emb.weight[token] + net.pos_emb[0, self.position]).view(1, 1, d)
        for i, layer in enumerate(self.layers):
            sa = layer.self_attn
            q, k, v = F.linear(layer.norm1(x), sa.in_proj_weight, sa.in_proj_bias).chunk(3, -1)
            k, v = _heads(k, self.heads), _heads(v, self.heads)
            cached = self._self_kv[i]
            if cached is not None:
                k, v = torch.cat([cached[0], k], 2), torch.cat([cached[1], v], 2)
            self._self_kv[i] = (k, v)
            a = F.scaled_dot_product_attention(_heads(q, self.heads), k, v)
            x = x + sa.out_proj(_merge(a))
            ca = layer.multihead_attn
            q = F.linear(layer.norm2(x), ca.in_proj_weight[:d], ca.in_proj_bias[:d])
            mk, mv = self._mem_kv[i]
            a = F.scaled_dot_product_attention(_heads(q, self.heads), mk, mv,
                                               attn_mask=self._mem_mask)
            x = x + ca.out_proj(_merge(a))
            x = x + layer.linear2(F.gelu(layer.linear1(layer.norm3(x))))
        self.position += 1
        return net.out(net.norm(x))[0, -1]


__all__ = ["CachedDecoder"]
