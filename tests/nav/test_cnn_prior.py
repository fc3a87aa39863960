"""The CNN policy reads the network's posterior without the weights of its weighted training
(``CnnDecision.unweight``: logit − log w of the artefact's ``status_weights``)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from tests.nav.conftest import CFG, export_random_cnn
from tests.nav.test_cnn_decision import HALLWAY, Scripted

from dialnav.errors import ModelError
from dialnav.nav import CnnPolicy, Status
from dialnav.nav.cnn_decision import ARGMAX, CnnDecision
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

# Trained with transition weighted 2.5× forward for int-L_left (the other commands 1).
WEIGHTS = np.ones((len(COMMAND_NAMES), 3))
WEIGHTS[COMMAND_NAMES.index("int-L_left")] = (0.8, 2.0, 1.5)
# The weighted network says transition 0.55 : forward 0.40 — the unweighted posterior is
# forward 0.40 / 0.8 = 0.5 against transition 0.55 / 2.0 = 0.275.
ANSWERS = {
    "int-L_left": ((1.0, 3.0), (0.40, 0.55, 0.05)),
    "int-L_forward": ((3.0, 0.0), (0.90, 0.05, 0.05)),
}


def _policy(decision: CnnDecision, weights: np.ndarray | None = WEIGHTS) -> CnnPolicy:
    info = {} if weights is None else {"status_weights": weights.tolist()}
    return CnnPolicy(Scripted(ANSWERS), CFG, info, decision)


def test_the_weight_of_an_upweighted_status_is_divided_out() -> None:
    out = _policy(ARGMAX).predict(HALLWAY, Command.from_name("int-L_left"))
    assert out.status is Status.FORWARD
    # The probabilities are the unweighted posterior, renormalised.
    p = np.array([0.40 / 0.8, 0.55 / 2.0, 0.05])
    assert out.probs == pytest.approx(tuple(p / p.sum()), abs=1e-5)


@pytest.mark.parametrize(
    ("decision", "weights"),
    [(replace(ARGMAX, unweight=()), WEIGHTS), (ARGMAX, None), (CnnDecision(), WEIGHTS)],
    ids=["unweight-nothing", "artefact-without-weights", "driving-default"],
)
def test_the_plain_reading_stays_where_nothing_is_divided_out(
    decision: CnnDecision, weights: np.ndarray | None
) -> None:
    out = _policy(decision, weights).predict(HALLWAY, Command.from_name("int-L_left"))
    assert out.status is Status.TRANSITION
    assert out.probs == pytest.approx((0.40, 0.55, 0.05), abs=1e-5)


def test_failure_keeps_its_weight_by_default() -> None:
    weights = WEIGHTS.copy()
    weights[COMMAND_NAMES.index("int-L_left")] = (1.0, 1.0, 20.0)
    answers = {"int-L_left": ((0.0, 0.0), (0.45, 0.05, 0.50))}
    p = CnnPolicy(Scripted(answers), CFG, {"status_weights": weights.tolist()}, ARGMAX)
    assert p.predict(HALLWAY, Command.from_name("int-L_left")).status is Status.FAILURE
    q = CnnPolicy(
        Scripted(answers),
        CFG,
        {"status_weights": weights.tolist()},
        replace(ARGMAX, unweight=(Status.FORWARD, Status.TRANSITION, Status.FAILURE)),
    )
    assert q.predict(HALLWAY, Command.from_name("int-L_left")).status is Status.FORWARD


def test_an_exported_artefact_carries_its_weights(tmp_path: Path) -> None:
    path = export_random_cnn(tmp_path / "w.onnx", {"status_weights": WEIGHTS.tolist()})
    assert np.allclose(CnnPolicy.load(path).info["status_weights"], WEIGHTS)


@pytest.mark.parametrize(
    "weights", [[[1.0, 1.0]] * 10, [[1.0, 0.0, 1.0]] * 10], ids=["shape", "zero"]
)
def test_bad_status_weights_are_a_model_error(tmp_path: Path, weights: list[list[float]]) -> None:
    path = export_random_cnn(tmp_path / "x.onnx", {"status_weights": weights})
    with pytest.raises(ModelError, match="status_weights"):
        CnnPolicy.load(path)
