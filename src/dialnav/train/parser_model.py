"""The neural parser's networks (torch) and their ONNX export.

``PlanModel`` reads the frozen encoder's token states and writes a plan:

* **context** (once per turn): the encoder states, projected to ``d_model``, plus a learned
  embedding of each word piece (a compact lexicon of the training corpus' most frequent pieces,
  so words stay sharp where the sentence encoder blurs them), plus text positions; then the
  current plan's concepts, embedded with their own positions. ``context_layers`` trainable
  self-attention layers mix the two, so the frozen states are re-read for this task.
* **step** (once per concept): a small pre-norm transformer decoder over the plan written so far
  (``<bos>`` first), attending to the context; its output the next concept's logits over
  :data:`dialnav.dialogue.neural.VOCAB`.

The two halves are exported as two ONNX graphs (``context.onnx``, ``decoder.onnx``) so the
runtime computes the context once and only the decoder per concept.

Where the encoder's top layers are fine-tuned, :func:`build_tuned` puts copies of them (trained
with the plan model) between the cached states of the encoder's frozen lower part
(:class:`LowerHalf`) and the plan model, and :func:`export_encoder` writes the whole encoder
with the tuned layers in place, so the runtime is unchanged.
"""

from __future__ import annotations

import copy
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dialnav._optional import require
from dialnav.dialogue.neural import VOCAB

__all__ = [
    "DecoderArgs",
    "LowerHalf",
    "build_decoder",
    "build_tuned",
    "export_decoder",
    "export_encoder",
    "load_encoder",
]


@dataclass(frozen=True, slots=True)
class DecoderArgs:
    """Shape of the plan model."""

    encoder_dim: int = 384  # hidden size of all-MiniLM-L6-v2
    d_model: int = 128
    heads: int = 4
    layers: int = 3  # decoder layers
    context_layers: int = 2  # trainable self-attention layers over text + current plan
    ff: int = 256
    dropout: float = 0.1
    max_plan: int = 40  # positions of the plan written / the current plan (concepts)
    max_text: int = 128  # text positions (word pieces; at least the encoder's input length)
    lexicon: int = 2048  # compact word-piece vocabulary (0: pad, 1: other pieces)
    lexicon_dim: int = 64  # its embedding width (projected to d_model)
    tokenizer_size: int = 30522  # word-piece ids of the encoder's tokenizer


def build_decoder(args: DecoderArgs, pieces: np.ndarray | None = None) -> Any:
    """A fresh ``PlanModel`` torch module for ``args``.

    ``pieces`` (``tokenizer_size``,) maps tokenizer ids to lexicon slots (a buffer of the model,
    so the export carries it); ``None`` maps every piece to the shared slot 1. Attention is
    written out in plain tensor ops (no ``nn.MultiheadAttention``) so the ONNX export keeps
    every sequence length dynamic.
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

    def feed_forward() -> Any:
        return nn.Sequential(
            nn.Linear(d, args.ff), nn.GELU(), nn.Dropout(args.dropout), nn.Linear(args.ff, d)
        )

    class ContextLayer(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.att, self.ff = Attention(), feed_forward()
            self.norms = nn.ModuleList(nn.LayerNorm(d) for _ in range(2))
            self.drop = nn.Dropout(args.dropout)

        def forward(self, x: Any, bias: Any) -> Any:
            y = self.norms[0](x)
            x = x + self.drop(self.att(y, y, bias))
            return x + self.drop(self.ff(self.norms[1](x)))

    class Layer(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.self_att, self.cross_att = Attention(), Attention()
            self.norms = nn.ModuleList(nn.LayerNorm(d) for _ in range(3))
            self.ff = feed_forward()
            self.drop = nn.Dropout(args.dropout)

        def forward(self, x: Any, mem: Any, self_bias: Any, cross_bias: Any) -> Any:
            y = self.norms[0](x)
            x = x + self.drop(self.self_att(y, y, self_bias))
            x = x + self.drop(self.cross_att(self.norms[1](x), mem, cross_bias))
            return x + self.drop(self.ff(self.norms[2](x)))

    class PlanModel(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            table = np.ones(args.tokenizer_size) if pieces is None else pieces
            self.register_buffer("pieces", torch.from_numpy(np.asarray(table, dtype=np.int32)))
            self.memory_proj = nn.Sequential(nn.Linear(args.encoder_dim, d), nn.LayerNorm(d))
            self.lexicon = nn.Sequential(
                nn.Embedding(args.lexicon, args.lexicon_dim, padding_idx=0),
                nn.Linear(args.lexicon_dim, d, bias=False),
            )
            self.text_pos = nn.Embedding(args.max_text, d)
            self.embed = nn.Embedding(len(VOCAB), d, padding_idx=0)
            self.plan_pos = nn.Embedding(args.max_plan + 2, d)
            self.hint_pos = nn.Embedding(args.max_plan + 2, d)
            self.out_pos = nn.Embedding(args.max_plan + 2, d)
            self.context_layers = nn.ModuleList(ContextLayer() for _ in range(args.context_layers))
            self.context_norm = nn.LayerNorm(d)
            self.layers = nn.ModuleList(Layer() for _ in range(args.layers))
            self.norm = nn.LayerNorm(d)
            self.head = nn.Linear(d, len(VOCAB))

        def context(  # memory (B, T, H); ids (B, ·); pad (B, T + P + Q) bool, True = padding
            self, memory: Any, input_ids: Any, plan_in: Any, hint: Any, pad: Any
        ) -> Any:
            n_text, n_plan, n_hint = memory.shape[1], plan_in.shape[1], hint.shape[1]
            text = self.memory_proj(memory) + self.lexicon(self.pieces[input_ids].long())
            text = text + self.text_pos(torch.arange(n_text))
            plan = self.embed(plan_in) + self.plan_pos(torch.arange(n_plan))
            hint = self.embed(hint) + self.hint_pos(torch.arange(n_hint))
            x = torch.cat([text, plan, hint], dim=1)
            bias = (pad.float() * -1e9)[:, None, None, :]
            for layer in self.context_layers:
                x = layer(x, bias)
            return self.context_norm(x)  # (B, T + P + Q, d)

        def step(self, mem: Any, pad: Any, prefix: Any) -> Any:  # prefix (B, N) → (B, N, V)
            n_out = prefix.shape[1]
            cross_bias = (pad.float() * -1e9)[:, None, None, :]
            causal = torch.ones(n_out, n_out).triu(1) * -1e9
            x = self.embed(prefix) + self.out_pos(torch.arange(n_out))
            for layer in self.layers:
                x = layer(x, mem, causal[None, None], cross_bias)
            return self.head(self.norm(x))

        def forward(  # noqa: PLR0917 (the network's inputs) memory_pad (B, T): True = padding
            self,
            memory: Any,
            memory_pad: Any,
            input_ids: Any,
            plan_in: Any,
            hint: Any,
            prefix: Any,
        ) -> Any:
            pad = torch.cat([memory_pad, plan_in == 0, hint == 0], dim=1)
            return self.step(self.context(memory, input_ids, plan_in, hint, pad), pad, prefix)

    return PlanModel()


def _export(module: Any, example: tuple[Any, ...], path: Path, names: dict[str, Any]) -> None:
    torch = require("torch", "train")
    inputs, outputs, axes = names["inputs"], names["outputs"], names["axes"]
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the exporter's tracer notes on shapes we keep dynamic
        torch.onnx.export(
            module.eval(),
            example,
            str(path),
            dynamo=False,
            input_names=inputs,
            output_names=outputs,
            dynamic_axes=axes,
            opset_version=17,
        )


def export_decoder(model: Any, folder: Path, *, quantize: bool) -> None:
    """Write ``model`` as two ONNX graphs in ``folder``.

    ``context.onnx``: (memory (1, T, H), input_ids (1, T), plan_in (1, P), hint (1, Q)) →
    context (1, T + P + Q, d);
    ``decoder.onnx``: (context, prefix (1, N)) → logits of the next concept (1, V).
    """
    torch = require("torch", "train")

    class Context(torch.nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.model = model

        def forward(self, memory: Any, input_ids: Any, plan_in: Any, hint: Any) -> Any:
            n = memory.shape[1] + plan_in.shape[1] + hint.shape[1]
            pad = torch.zeros(memory.shape[0], n, dtype=torch.bool)
            return self.model.context(memory, input_ids, plan_in, hint, pad)

    class Step(torch.nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.model = model

        def forward(self, context: Any, prefix: Any) -> Any:
            pad = torch.zeros(context.shape[:2], dtype=torch.bool)
            return self.model.step(context, pad, prefix)[:, -1, :]

    h = model.memory_proj[0].in_features
    d = model.head.in_features
    graphs = {
        "context.onnx": (
            Context(),
            (
                torch.zeros(1, 12, h),
                torch.ones(1, 12, dtype=torch.long),
                torch.ones(1, 3, dtype=torch.long) * 3,
                torch.ones(1, 4, dtype=torch.long) * 4,
            ),
            {
                "inputs": ["memory", "input_ids", "plan_in", "hint"],
                "outputs": ["context"],
                "axes": {
                    "memory": {1: "t"},
                    "input_ids": {1: "t"},
                    "plan_in": {1: "p"},
                    "hint": {1: "q"},
                    "context": {1: "m"},
                },
            },
        ),
        "decoder.onnx": (
            Step(),
            (torch.zeros(1, 15, d), torch.ones(1, 2, dtype=torch.long)),
            {
                "inputs": ["context", "prefix"],
                "outputs": ["logits"],
                "axes": {"context": {1: "m"}, "prefix": {1: "n"}},
            },
        ),
    }
    for name, (module, example, names) in graphs.items():
        path = folder / name
        target = path.with_suffix(".fp32.onnx") if quantize else path
        _export(module, example, target, names)
        if quantize:
            _quantize(target, path)


def load_encoder(encoder_dir: Path) -> Any:
    """The pretrained encoder (a transformers ``BertModel``, eval mode) in ``encoder_dir``."""
    transformers = require("transformers", "train")
    return transformers.AutoModel.from_pretrained(str(encoder_dir), local_files_only=True).eval()


def _run_layer(layer: Any, states: Any, mask: Any) -> Any:
    """One ``BertLayer`` on ``states`` with an additive attention ``mask`` (or ``None``)."""
    out = layer(states, attention_mask=mask)
    return out[0] if isinstance(out, tuple) else out


class LowerHalf:
    """The encoder's embeddings and first ``split`` layers, frozen, in torch; called like an
    onnxruntime session (``run(None, feeds)`` → ``[states]``) so a
    :class:`~dialnav.dialogue.neural.TextEncoder` wraps it and tokenises as at run time."""

    def __init__(self, encoder: Any, split: int) -> None:
        """Wrap the first ``split`` layers of ``encoder`` (:func:`load_encoder`)."""
        self.encoder, self.split = encoder, split

    def run(self, _outputs: Any, feeds: dict[str, np.ndarray]) -> list[np.ndarray]:
        """The states entering layer ``split`` of one unpadded input, (1, T, H) float32."""
        torch = require("torch", "train")
        with torch.no_grad():
            states = self.encoder.embeddings(
                input_ids=torch.from_numpy(feeds["input_ids"]),
                token_type_ids=torch.from_numpy(feeds["token_type_ids"]),
            )
            for layer in self.encoder.encoder.layer[: self.split]:
                states = _run_layer(layer, states, None)
        return [states.numpy()]


def build_tuned(encoder: Any, split: int, plan_model: Any) -> Any:
    """A torch module of trainable copies of ``encoder``'s layers from ``split`` on, then
    ``plan_model``; it takes ``plan_model``'s inputs with the states entering layer ``split`` as
    ``memory``. Its ``top`` layers go back into the encoder at export (:func:`export_encoder`)."""
    torch = require("torch", "train")

    class TunedModel(torch.nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.top = torch.nn.ModuleList(copy.deepcopy(encoder.encoder.layer[split:]))
            self.plan = plan_model

        def forward(self, memory: Any, memory_pad: Any, *rest: Any) -> Any:
            """``plan_model``'s inputs, ``memory`` the states entering layer ``split``."""
            mask = memory_pad[:, None, None, :].float() * torch.finfo(torch.float32).min
            for layer in self.top:
                memory = _run_layer(layer, memory, mask)
            return self.plan(memory, memory_pad, *rest)

    return TunedModel()


def export_encoder(encoder_dir: Path, path: Path, *, quantize: bool, top: Any = None) -> None:
    """Write the encoder as ONNX (int8 dynamic quantisation when ``quantize``): the pretrained
    one, or with its last layers replaced by the tuned ``top`` (:func:`build_tuned`)."""
    torch = require("torch", "train")
    model = load_encoder(encoder_dir)
    if top is not None:
        split = len(model.encoder.layer) - len(top)
        for k, layer in enumerate(top):
            model.encoder.layer[split + k].load_state_dict(layer.state_dict())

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
    _export(
        Hidden(),
        (ids, torch.ones_like(ids), torch.zeros_like(ids)),
        target,
        {
            "inputs": ["input_ids", "attention_mask", "token_type_ids"],
            "outputs": ["memory"],
            "axes": {k: {1: "t"} for k in ("input_ids", "attention_mask", "token_type_ids")}
            | {"memory": {1: "t"}},
        },
    )
    if quantize:
        _quantize(target, path)


def _quantize(source: Path, path: Path) -> None:
    """int8 dynamic quantisation of the weights of ``source`` into ``path``; drops ``source``."""
    quantization = require("onnxruntime.quantization", "infer")
    quantization.quantize_dynamic(str(source), str(path), weight_type=quantization.QuantType.QInt8)
    source.unlink()
