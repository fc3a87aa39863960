"""``NeuralParser``: the learned parser of paper §IV-C (BertSum idea), run with onnxruntime.

A frozen pretrained sentence encoder (all-MiniLM-L6-v2) reads ``current plan [SEP] transcript``.
A small trained network builds a context from its token states (plus its own embedding of each
word piece), the current plan's concepts and a *hint* — the plan the :class:`RuleParser` reads
from the same turn — and a small transformer decoder, attending to that context, writes the
updated plan one concept at a time. The network learns when the hint is right and how to
repair it; trained with the hint withheld (``<bos>`` alone) or corrupted on part of its samples,
it also parses on its own (``NeuralParserConfig(hint=False)``). A gate decides which plan is
returned: the network's replaces the rule reading only where the rules are doubtful
(:mod:`dialnav.dialogue.rules_doubt`) and its log-probability beats the reading's by that kind
of doubt's calibrated margin; a sure reading is returned without running the network.
Decoding is greedy and constrained by the plan grammar (:mod:`dialnav.dialogue.plan_grammar`),
so every output is a valid :class:`~dialnav.plan.Plan`. An artefact may hold more than one trained
network (an ensemble, ``dialnav train parser-ensemble``): each reads the same encoder states, and
at every decoding step their log-probabilities are averaged. Trained by ``dialnav train parser``
(:mod:`dialnav.train.parser`); the runtime needs only ``onnxruntime``, ``tokenizers`` and numpy
— no torch.

The artefact is a folder (default: the shipped ``dialnav/assets/models/parser/``) holding
``encoder.onnx`` (frozen encoder), ``context.onnx`` (context, once per turn), ``decoder.onnx``
(one concept per run), ``tokenizer.json`` and ``parser.json`` (vocabulary, input lengths,
training record, and the files of any further ensemble members under ``members``).
:meth:`NeuralParser.load` reads it and raises :class:`ModelError` naming the missing path when no
weights are installed; the constructor touches no disk.
"""

from __future__ import annotations

import json
import logging
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dialnav._optional import require
from dialnav.dialogue.plan_grammar import END_OF_PLAN, allowed_next
from dialnav.dialogue.protocol import MAX_INPUT_TOKENS, ParseResult, reply_text, result_for
from dialnav.dialogue.rules import RuleParser
from dialnav.dialogue.rules_doubt import Doubt
from dialnav.errors import ModelError, PlanError
from dialnav.plan import ALL_CONCEPTS, Plan

__all__ = [
    "ARTEFACT_FILES",
    "BOS",
    "DEFAULT_MODEL_DIR",
    "FORMAT",
    "MODEL_ENV",
    "PLAN_POSITIONS",
    "VOCAB",
    "Candidates",
    "NeuralParser",
    "NeuralParserConfig",
    "TextEncoder",
    "encoder_text",
    "has_words",
    "hint_ids",
    "load_tokenizer",
    "member_files",
    "model_dir",
    "weights_installed",
]

log = logging.getLogger("dialnav.dialogue")

# The shipped weights (src/dialnav/assets/models/parser/).
DEFAULT_MODEL_DIR = Path(__file__).resolve().parents[1] / "assets" / "models" / "parser"
ARTEFACT_FILES = ("encoder.onnx", "context.onnx", "decoder.onnx", "tokenizer.json", "parser.json")
FORMAT = "dialnav-neural-parser-2"

# Concepts of the current plan (and of the hint) the network has positions for.
PLAN_POSITIONS = 40

PAD, BOS = "<pad>", "<bos>"
# Decoder vocabulary: padding, begin, end, then the 14 plan concepts (ids are indices).
VOCAB: tuple[str, ...] = (PAD, BOS, END_OF_PLAN, *sorted(ALL_CONCEPTS))
_ID = {tok: i for i, tok in enumerate(VOCAB)}


def encoder_text(plan: Plan) -> str:
    """The current plan as the encoder's first segment: its concepts, space-separated."""
    return " ".join(plan.tokens)


def has_words(text: str) -> bool:
    """Whether ``text`` holds any letter or digit (else it cannot change a plan)."""
    return any(ch.isalnum() for ch in text)


def plan_ids(plan: Plan) -> np.ndarray:
    """The plan's concepts as decoder ids, shape (1, len(plan)), int64."""
    return np.array([[_ID[t] for t in plan.tokens]], dtype=np.int64)


def hint_ids(hint: Plan | None) -> list[int]:
    """The hint as the context reads it: ``<bos>`` then its concepts (``<bos>`` alone: none)."""
    return [_ID[BOS], *(_ID[t] for t in (hint.tokens if hint is not None else ()))]


# Environment variable naming a trained artefact folder (`dialnav train parser` writes OUT/model)
# to use instead of the shipped weights, so every command's ``--parser neural`` can read it.
MODEL_ENV = "DIALNAV_PARSER_MODEL"


def model_dir(folder: Path | None = None) -> Path:
    """``folder``, else the folder ``$DIALNAV_PARSER_MODEL`` names, else the shipped weights'."""
    if folder is not None:
        return Path(folder)
    named = os.environ.get(MODEL_ENV, "").strip()
    return Path(named) if named else DEFAULT_MODEL_DIR


def weights_installed(folder: Path | None = None) -> bool:
    """Whether a complete artefact lies in ``folder`` (default: :func:`model_dir`'s).

    Commands use it to make ``neural`` their default parser when its weights are present.
    """
    folder = model_dir(folder)
    return all((folder / name).is_file() for name in ARTEFACT_FILES)


def member_files(folder: Path, meta: dict[str, Any]) -> list[tuple[Path, Path]]:
    """The (context, decoder) files of the ensemble members after the first that ``parser.json``
    (``meta``) of the artefact in ``folder`` lists; ``ModelError`` naming one that is missing."""
    files = []
    for member in meta.get("members", []):
        try:
            paths = (folder / str(member["context"]), folder / str(member["decoder"]))
        except (KeyError, TypeError) as err:
            raise ModelError(f"{folder / 'parser.json'}: a member without {err}") from err
        for path in paths:
            if not path.is_file():
                raise ModelError(f"neural parser ensemble member {path} is missing")
        files.append(paths)
    return files


@dataclass(frozen=True, slots=True)
class NeuralParserConfig:
    """Settings of the neural parser at run time."""

    max_tokens: int = MAX_INPUT_TOKENS  # transcript words read (SPEC §4); the rest is dropped
    max_subwords: int = 128  # encoder input length (plan + transcript word pieces)
    max_plan: int = 40  # longest plan the decoder writes (concepts)
    threads: int = 1  # onnxruntime intra-op threads
    hint: bool = True  # give the network the rule parser's reading (False: it parses alone)
    # nats by which the network's plan must out-score the hint (log-probability under the
    # network) to replace it, where the rule reading is sure (inf: never replaced)
    hint_margin: float = 0.0
    # the same per kind of doubtful rule reading (rules_doubt.Doubt value, nats); a kind not
    # listed uses hint_margin; the artefact's parser.json holds the calibrated values
    doubt_margins: tuple[tuple[str, float], ...] = ()
    destination: str = "the destination"  # named in the follow-up question

    def margin_for(self, doubt: Doubt | None) -> float:
        """The margin the network's plan must win by where the rule reading has ``doubt``."""
        named = dict(self.doubt_margins)
        return named.get(doubt.value, self.hint_margin) if doubt is not None else self.hint_margin


def open_session(path: Path, threads: int) -> Any:
    """An onnxruntime CPU session for the model at ``path`` (``ModelError`` if unreadable)."""
    ort = require("onnxruntime", "infer")
    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    try:
        return ort.InferenceSession(str(path), options, providers=["CPUExecutionProvider"])
    except Exception as err:  # onnxruntime raises its own types
        raise ModelError(f"neural parser model {path} is corrupt: {err}") from err


class TextEncoder:
    """The frozen encoder: (current plan, transcript) → token states (1, T, H) and piece ids.

    Shared by the parser at run time and by training (which encodes its samples with this very
    ONNX model, so the decoder learns on the states it will be given).
    """

    def __init__(self, session: Any, tokenizer: Any, max_subwords: int) -> None:
        """Wrap an onnxruntime session and a ``tokenizers.Tokenizer`` (set to cut, not pad)."""
        self.session, self.tokenizer, self.max_subwords = session, tokenizer, max_subwords
        self.tokenizer.enable_truncation(max_subwords, strategy="only_second")
        self.tokenizer.no_padding()

    @classmethod
    def load(cls, folder: Path, max_subwords: int, threads: int = 1) -> TextEncoder:
        """The encoder of the artefact in ``folder`` (``encoder.onnx`` + ``tokenizer.json``)."""
        tokenizer = load_tokenizer(folder / "tokenizer.json")
        return cls(open_session(folder / "encoder.onnx", threads), tokenizer, max_subwords)

    def pieces(self, plan_in: Plan, text: str) -> tuple[np.ndarray, np.ndarray]:
        """Word-piece ids and segment ids (each (1, T) int64) of ``[CLS] plan [SEP] text [SEP]``
        (text cut to fit, with a warning)."""
        enc = self.tokenizer.encode(encoder_text(plan_in), text)
        if enc.overflowing:
            log.warning(
                "transcript is longer than %d word pieces with its plan; the rest is dropped",
                self.max_subwords,
            )
        return np.array([enc.ids], dtype=np.int64), np.array([enc.type_ids], dtype=np.int64)

    def encode(self, plan_in: Plan, text: str) -> tuple[np.ndarray, np.ndarray]:
        """Token states (1, T, H) float32 and word-piece ids (1, T) int64 of
        ``[CLS] plan [SEP] text [SEP]`` (text cut to fit, with a warning)."""
        ids, segments = self.pieces(plan_in, text)
        feeds = {"input_ids": ids, "attention_mask": np.ones_like(ids), "token_type_ids": segments}
        (memory,) = self.session.run(None, feeds)
        return np.asarray(memory, dtype=np.float32), ids


def load_tokenizer(path: Path) -> Any:
    """The encoder's ``tokenizers.Tokenizer`` in ``path`` (``ModelError`` if unreadable)."""
    tokenizers = require("tokenizers", "infer")
    try:
        return tokenizers.Tokenizer.from_file(str(path))
    except Exception as err:  # tokenizers raises its own types
        raise ModelError(f"cannot read {path}: {err}") from err


@dataclass(frozen=True, slots=True)
class Candidates:
    """What the gate weighs for one turn (:meth:`NeuralParser.candidates`)."""

    plan: Plan  # the network's decoded plan
    hint: Plan | None  # the rule parser's reading it was given (None: it parsed alone)
    margin: float  # log P(plan) - log P(hint) under the network, nats (inf: they are equal)
    doubt: Doubt | None  # why the rule reading is doubtful (None: it is sure)


def _nats(value: Any) -> float:
    """A margin from parser.json: a number, or ``null`` for never (infinity)."""
    return float("inf") if value is None else float(value)


class NeuralParser:
    """Encoder + grammar-constrained plan decoder; see the module docstring.

    ``NeuralParser.load().parse(Plan.unknown(), "go straight, it's the second door on the
    left")`` → the plan, its category and the follow-up question, as every :class:`Parser`.
    """

    name = "neural"

    def __init__(
        self,
        sessions: tuple[Any, Any, Any],
        tokenizer: Any,
        config: NeuralParserConfig | None = None,
        *,
        more: Sequence[tuple[Any, Any]] = (),
    ) -> None:
        """Wrap loaded parts: the encoder, context and decoder onnxruntime sessions and a
        ``tokenizers.Tokenizer``; ``more`` holds the (context, decoder) sessions of further
        ensemble members."""
        self.config = config or NeuralParserConfig()
        encoder, self.context, self.decoder = sessions
        self.members: tuple[tuple[Any, Any], ...] = ((self.context, self.decoder), *more)
        self.encoder = TextEncoder(encoder, tokenizer, self.config.max_subwords)
        self.rules = RuleParser()

    @classmethod
    def load(
        cls, folder: Path | None = None, config: NeuralParserConfig | None = None
    ) -> NeuralParser:
        """The parser whose artefact lies in ``folder`` (default: :func:`model_dir`'s)."""
        folder = model_dir(folder)
        for name in ARTEFACT_FILES:
            if not (folder / name).is_file():
                raise ModelError(
                    f"neural parser weights are not installed: {folder / name} is missing; "
                    "train them with `dialnav train parser --corpus DIR --out OUT` and set "
                    f"{MODEL_ENV}=OUT/model, or use --parser rule"
                )
        try:
            meta = json.loads((folder / "parser.json").read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as err:
            raise ModelError(f"cannot read {folder / 'parser.json'}: {err}") from err
        if meta.get("format") != FORMAT or tuple(meta.get("vocab", ())) != VOCAB:
            raise ModelError(
                f"{folder / 'parser.json'} is format {meta.get('format')!r} with another "
                f"vocabulary; this dialnav reads {FORMAT!r}: retrain with `dialnav train parser`"
            )
        extra = member_files(folder, meta)  # (named if missing before any file is opened)
        cfg = config or NeuralParserConfig(
            max_subwords=int(meta["max_subwords"]),
            hint_margin=_nats(meta.get("hint_margin", 0.0)),
            doubt_margins=tuple(
                (str(k), _nats(v)) for k, v in sorted(meta.get("doubt_margins", {}).items())
            ),
        )
        encoder = TextEncoder.load(folder, cfg.max_subwords, cfg.threads)
        context = open_session(folder / "context.onnx", cfg.threads)
        decoder = open_session(folder / "decoder.onnx", cfg.threads)
        more = [tuple(open_session(path, cfg.threads) for path in paths) for paths in extra]
        return cls((encoder.session, context, decoder), encoder.tokenizer, cfg, more=more)

    def parse(self, plan_in: Plan, text: str) -> ParseResult:
        """The updated plan, category and follow-up question after ``text``."""
        text = reply_text(text, self.config.max_tokens)
        # lone surrogates (undecodable command-line bytes) cannot reach the tokenizer
        text = text.encode("utf-8", "replace").decode("utf-8")
        if not has_words(text):
            return result_for(plan_in, self.config.destination)
        return result_for(self.read(plan_in, text), self.config.destination)

    def read(self, plan_in: Plan, text: str) -> Plan:
        """The plan for ``text`` in reply to ``plan_in`` (no truncation by words): the network's,
        or the hint where the network's plan does not out-score it by the margin for the rule
        reading's doubt (:meth:`NeuralParserConfig.margin_for`). Where that margin is infinite
        the network does not run."""
        reading, doubt = self.rules.judge(plan_in, text)
        if self.config.hint and self.config.margin_for(doubt) == float("inf"):
            return reading.plan
        weighed = self.weigh(plan_in, text, reading.plan, doubt)
        if weighed.hint is None or weighed.margin >= self.config.margin_for(doubt):
            return weighed.plan
        return weighed.hint

    def candidates(self, plan_in: Plan, text: str) -> Candidates:
        """The network's decoded plan, the hint it was given (``None`` without), by how many
        nats the plan's log-probability exceeds the hint's (``inf`` when they are equal) and the
        rule reading's doubt.

        A current plan longer than :data:`PLAN_POSITIONS` does not fit the network's positions:
        the rule parser's reading is returned with margin ``-inf``. A hint longer than
        ``max_plan`` (the network could not write it) is not given: the network parses alone.
        """
        reading, doubt = self.rules.judge(plan_in, text)
        return self.weigh(plan_in, text, reading.plan, doubt)

    def weigh(self, plan_in: Plan, text: str, reading: Plan, doubt: Doubt | None) -> Candidates:
        """:meth:`candidates` given the rule parser's ``reading`` of the turn and its ``doubt``."""
        hint = reading if self.config.hint else None
        if len(plan_in) > PLAN_POSITIONS:  # the network cannot read it: the rules' reading
            return Candidates(reading, hint, -float("inf"), doubt)
        if hint is not None and len(hint) > self.config.max_plan:
            hint = None  # longer than the network may write: it parses alone
        memory, pieces = self.encoder.encode(plan_in, text)
        feeds = {
            "memory": memory,
            "input_ids": pieces,
            "plan_in": plan_ids(plan_in),
            "hint": np.array([hint_ids(hint)], dtype=np.int64),
        }
        contexts = [context.run(None, feeds)[0] for context, _ in self.members]
        plan = self.decode(contexts, plan_in)
        if hint is None or hint == plan:
            return Candidates(plan, hint, float("inf"), doubt)
        margin = self.log_prob(contexts, plan) - self.log_prob(contexts, hint)
        return Candidates(plan, hint, margin, doubt)

    def next_log_probs(self, contexts: Sequence[np.ndarray], ids: list[int]) -> np.ndarray:
        """log P(next concept | ``ids`` so far) (V,) float64: the members' log-softmax outputs,
        each given its own turn ``context`` (1, M, d), averaged."""
        rows = []
        for context, (_, decoder) in zip(contexts, self.members, strict=True):
            (logits,) = decoder.run(
                None, {"context": context, "prefix": np.array([ids], dtype=np.int64)}
            )
            row = logits[0].astype(np.float64)
            row -= row.max()
            rows.append(row - np.log(np.exp(row).sum()))
        return np.asarray(np.mean(rows, axis=0), dtype=np.float64)

    def log_prob(self, contexts: Sequence[np.ndarray], plan: Plan) -> float:
        """log P(plan, then end) under the network(s), given each member's turn context."""
        ids = [_ID[BOS], *(_ID[t] for t in plan.tokens)]
        targets = [*ids[1:], _ID[END_OF_PLAN]]
        return sum(
            float(self.next_log_probs(contexts, ids[: k + 1])[target])
            for k, target in enumerate(targets)
        )

    def decode(self, contexts: Sequence[np.ndarray], fallback: Plan) -> Plan:
        """Greedy grammar-constrained decoding over each member's turn context (1, M, d)."""
        prefix: list[str] = []
        ids = [_ID[BOS]]
        for step in range(self.config.max_plan + 1):
            scores = self.next_log_probs(contexts, ids)
            token = constrained_argmax(scores, prefix, self.config.max_plan - step)
            if token == END_OF_PLAN:
                break
            prefix.append(token)
            ids.append(_ID[token])
        try:
            return Plan(tuple(prefix))
        except PlanError:  # the grammar mask makes this unreachable; guard all the same
            log.warning("neural parser decoded an invalid plan %s; keeping the plan", prefix)
            return fallback


def constrained_argmax(logits: np.ndarray, prefix: list[str], room: int) -> str:
    """The best-scoring token of ``logits`` (V,) that the plan grammar allows after ``prefix``."""
    allowed = allowed_next(prefix, room)
    return max(allowed, key=lambda tok: float(logits[_ID[tok]]))
