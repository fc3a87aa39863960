"""Hand-written phrasings in place of the rare variants (``CorpusConfig.phrasings``)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dialnav.data.dialogue import CorpusConfig, generate, make_speakers
from dialnav.data.dialogue.phrasings import check_phrasings, load_phrasings
from dialnav.data.dialogue.route_phrases import ROUTE
from dialnav.errors import ConfigError, DataError

ROOT = Path(__file__).resolve().parents[3]
SHIPPED = ROOT / "eval_sets" / "phrasings-v1.json"
SHIPPED_SETS = (SHIPPED, *(ROOT / "eval_sets" / f"phrasings-v{n}.json" for n in (2, 3, 4)))


def test_a_set_replaces_the_rare_variants_of_the_slots_it_names() -> None:
    phrase = "you'll bump into it at the very end"
    speakers = make_speakers(None, dict(check_phrasings({"goal-F": [phrase]})))
    usual = make_speakers()
    assert any(phrase in s.slots["goal-F"].variants for s in speakers)
    assert not any(phrase in s.slots["goal-F"].variants for s in usual)
    assert all(  # a speaker's variants of goal-F are the shared ones and the set's, nothing else
        set(s.slots["goal-F"].variants) <= {*ROUTE["goal-F"].shared, phrase} for s in speakers
    )
    # ("end-turn" is drawn before "goal-F", so the speaker's draw of it is untouched)
    assert [s.slots["end-turn"] for s in speakers] == [s.slots["end-turn"] for s in usual]


def test_a_corpus_speaks_the_set_and_keeps_its_labels() -> None:
    config = CorpusConfig(
        samples=300, seed=5, phrasings=check_phrasings({"goal-F": ["it's the bright red door"]})
    )
    samples = list(generate(config))
    said = [s for s in samples if "bright red door" in s.text.lower()]
    assert said, "no sample used the hand-written goal"
    assert all(s.plan_out.tokens[-1] == "goal-F" for s in said if s.source == "generated")


@pytest.mark.parametrize(
    ("phrasings", "problem"),
    [
        ({"go-somewhere": ["go"]}, "unknown phrasing slot"),
        ({"goal-F": []}, "needs a list"),
        ({"goal-F": "it's ahead"}, "needs a list"),
        ({"goal-F": ["it's on {floor}"]}, "uses ['floor']"),
        ({"goal-F": ["it's {"]}, "not a valid template"),
    ],
)
def test_bad_phrasings_are_named(phrasings: dict, problem: str) -> None:
    with pytest.raises(ConfigError, match=problem.replace("[", r"\[").replace("]", r"\]")):
        check_phrasings(phrasings)


def test_the_shipped_sets_load(tmp_path: Path) -> None:
    for path in SHIPPED_SETS:
        for name in json.loads(path.read_text(encoding="utf-8"))["sets"]:
            assert load_phrasings(path, name)
    with pytest.raises(ConfigError, match="no phrasing set 'zz'"):
        load_phrasings(SHIPPED, "zz")
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]", encoding="utf-8")
    with pytest.raises(DataError, match="not a phrasings file"):
        load_phrasings(bad, "a")
    with pytest.raises(DataError, match="cannot read"):
        load_phrasings(tmp_path / "missing.json", "a")
