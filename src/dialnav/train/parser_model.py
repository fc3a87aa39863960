"""The neural parser's networks (torch) and their ONNX export.

``PlanDecoder``: a small pre-norm transformer decoder. Its memory is the frozen encoder's token
states (projected to ``d_model``) followed by the current plan's concepts (embedded, with their
own positions), so copying the known part of the plan is one attention away. Its input is the
plan written so far (``<bos>`` first); its output the next concept's logits over
:data:`dialnav.dialogue.neural.VOCAB`.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dialnav._optional import require
from dialnav.dialogue.neural import VOCAB

__all__ = ["DecoderArgs", "build_decoder", "export_decoder", "export_encoder"]


@dataclass(frozen=True, slots=True)
class DecoderArgs:
    """Shape of the plan decoder."""

    encoder_dim: int = 384  # hidden size of all-MiniLM-L6-v2
    d_model: int = 128
    heads: int = 4
    layers: int = 2
    ff: int = 256
    dropout: float = 0.1
    max_plan: int = 40  # positions of the plan written / the current plan (concepts)


def build_decoder(args: DecoderArgs) -> Any:
    """A fresh ``PlanDecoder`` torch module for ``args``.

    Attention is written out in plain tensor ops (no ``nn.MultiheadAttention``) so the ONNX
    export keeps every sequence length dynamic.
    """
    torch = require("torch", "train")
    nn = torch.nn
    d, h = args.d_model, args.heads

    class Attention(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.q, self.kv, self.o = nn.Linear(d, d), nn.Linear(d, 2 * d), nn.Linear(d, d)

        def forward(self, x: Any, mem: Any, bias: Any) -> Any:  # bias (B or 1, 1, Nq, Nk)
            b = x.shape[0]
            q = self.q(x).reshape(b, -1, h, d // h).transpose(1, 2)
            kv = self.kv(mem).reshape(b, -1, 2, h, d // h).permute(2, 0, 3, 1, 4)
            k, v = kv[0], kv[1]
            att = torch.softmax(q @ k.transpose(-1, -2) / (d // h) ** 0.5 + bias, dim=-1)
            return self.o((att @ v).transpose(1, 2).reshape(b, -1, d))

    class Layer(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.self_att, self.cross_att = Attention(), Attention()
            self.norms = nn.ModuleList(nn.LayerNorm(d) for _ in range(3))
            self.ff = nn.Sequential(
                nn.Linear(d, args.ff), nn.GELU(), nn.Dropout(args.dropout), nn.Linear(args.ff, d)
            )
            self.drop = nn.Dropout(args.dropout)

        def forward(self, x: Any, mem: Any, self_bias: Any, cross_bias: Any) -> Any:
            y = self.norms[0](x)
            x = x + self.drop(self.self_att(y, y, self_bias))
            x = x + self.drop(self.cross_att(self.norms[1](x), mem, cross_bias))
            return x + self.drop(self.ff(self.norms[2](x)))

    class PlanDecoder(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.memory_proj = nn.Sequential(nn.Linear(args.encoder_dim, d), nn.LayerNorm(d))
            self.embed = nn.Embedding(len(VOCAB), d, padding_idx=0)
            self.plan_pos = nn.Embedding(args.max_plan + 2, d)
            self.out_pos = nn.Embedding(args.max_plan + 2, d)
            self.layers = nn.ModuleList(Layer() for _ in range(args.layers))
            self.norm = nn.LayerNorm(d)
            self.head = nn.Linear(d, len(VOCAB))

        def forward(  # memory (B, T, H); memory_pad (B, T) bool, True = padding; ids (B, ·)
            self, memory: Any, memory_pad: Any, plan_in: Any, prefix: Any
        ) -> Any:
            n_plan, n_out = plan_in.shape[1], prefix.shape[1]
            plan = self.embed(plan_in) + self.plan_pos(torch.arange(n_plan))
            mem = torch.cat([self.memory_proj(memory), plan], dim=1)
            pad = torch.cat([memory_pad, plan_in == 0], dim=1)
            cross_bias = (pad.float() * -1e9)[:, None, None, :]
            causal = torch.ones(n_out, n_out).triu(1) * -1e9
            x = self.embed(prefix) + self.out_pos(torch.arange(n_out))
            for layer in self.layers:
                x = layer(x, mem, causal[None, None], cross_bias)
            return self.head(self.norm(x))  # (B, n_out, V)

    return PlanDecoder()


def export_decoder(model: Any, path: Path, *, quantize: bool) -> None:
    """Write ``model`` as ONNX: (memory, plan_in, prefix) → logits of the next concept (1, V)."""
    torch = require("torch", "train")

    class Step(torch.nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.model = model

        def forward(self, memory: Any, plan_in: Any, prefix: Any) -> Any:
            pad = torch.zeros(memory.shape[:2], dtype=torch.bool)
            return self.model(memory, pad, plan_in, prefix)[:, -1, :]

    step = Step().eval()
    example = (
        torch.zeros(1, 12, model.memory_proj[0].in_features),
        torch.ones(1, 3, dtype=torch.long) * 3,
        torch.ones(1, 2, dtype=torch.long),
    )
    target = path.with_suffix(".fp32.onnx") if quantize else path
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the exporter's tracer notes on shapes we keep dynamic
        torch.onnx.export(
            step,
            example,
            str(target),
            dynamo=False,
            input_names=["memory", "plan_in", "prefix"],
            output_names=["logits"],
            dynamic_axes={"memory": {1: "t"}, "plan_in": {1: "p"}, "prefix": {1: "n"}},
            opset_version=17,
        )
    if quantize:
        _quantize(target, path)


def export_encoder(encoder_dir: Path, path: Path, *, quantize: bool) -> None:
    """Write the frozen encoder as ONNX (int8 dynamic quantisation when ``quantize``)."""
    torch = require("torch", "train")
    transformers = require("transformers", "train")
    model = transformers.AutoModel.from_pretrained(str(encoder_dir), local_files_only=True).eval()

    class Hidden(torch.nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.model = model

        def forward(self, input_ids: Any, attention_mask: Any, token_type_ids: Any) -> Any:
            out = self.model(
                input_ids=input_ids, attention_mask=attention_mask, token_type_ids=token_type_ids
            )
            return out.last_hidden_state

    ids = torch.ones(1, 8, dtype=torch.long)
    target = path.with_suffix(".fp32.onnx") if quantize else path
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the exporter's tracer notes on shapes we keep dynamic
        torch.onnx.export(
            Hidden().eval(),
            (ids, torch.ones_like(ids), torch.zeros_like(ids)),
            str(target),
            dynamo=False,
            input_names=["input_ids", "attention_mask", "token_type_ids"],
            output_names=["memory"],
            dynamic_axes={k: {1: "t"} for k in ("input_ids", "attention_mask", "token_type_ids")}
            | {"memory": {1: "t"}},
            opset_version=17,
        )
    if quantize:
        _quantize(target, path)


def _quantize(source: Path, path: Path) -> None:
    """int8 dynamic quantisation of the weights of ``source`` into ``path``; drops ``source``."""
    quantization = require("onnxruntime.quantization", "infer")
    quantization.quantize_dynamic(str(source), str(path), weight_type=quantization.QuantType.QInt8)
    source.unlink()
