"""The statistics report: Table II counts, folds, lengths and the diversity numbers."""

from __future__ import annotations

from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.speakers import make_speakers
from dialnav.data.dialogue.stats import corpus_stats, speaker_stats, stats_markdown
from dialnav.plan import Plan


def _s(i: int, fold: int, text: str, plan: str, source: str = "generated") -> Sample:
    return Sample.make(f"x{i}", f"spk{fold}", fold, Plan.unknown(), text, Plan.parse(plan), source)


SAMPLES = [
    _s(0, 0, "Go straight.", "[forward, ?]"),
    _s(1, 1, "go straight", "[forward, ?]"),  # same wording as fold 0 after normalising
    _s(
        2,
        1,
        "turn left at the end, it's on your right",
        "[?, end, left, goal-R]",
        "augmented:need-first",
    ),
    _s(3, 2, "no idea", "[?]", "augmented:empty"),
    _s(4, 2, "go straight and it's ahead", "[forward, goal-F]"),
]


def test_counts_and_diversity() -> None:
    st = corpus_stats(SAMPLES)
    assert st["samples"] == 5
    assert st["categories"]["need-last"] == {"before": 2, "after": 2, "share": 0.4}
    assert st["categories"]["need-first"]["before"] == 0
    assert st["categories"]["need-first"]["after"] == 1
    assert st["folds"] == {"0": 1, "1": 2, "2": 2}
    assert st["plan_length"] == {"1": 1, "2": 3, "4": 1}
    assert st["distinct_transcripts"] == 4
    assert st["distinct_ratio"] == 0.8
    assert st["cross_fold_wording_share"] == {"0": 1.0, "1": 0.5, "2": 0.0}
    assert st["cross_fold_wording_max"] == 1.0
    assert st["distinct_trigrams"] == 7 + 3  # 9- and 5-word transcripts
    md = stats_markdown(st)
    assert "| need-last | 2 | 2 | 40.0% |" in md
    assert "| distinct transcripts / samples | 0.8000 |" in md


def test_speaker_styles_differ_more_across_folds() -> None:
    sp = speaker_stats(make_speakers())
    assert sp["speakers"] == sp["distinct_inventories"] == 50
    assert len(sp["archetypes"]) == 8
    assert sp["mean_overlap_other_fold"] < sp["mean_overlap_same_fold"] < 1.0
    assert sp["max_overlap"] < 0.8
