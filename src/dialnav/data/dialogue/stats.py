"""Corpus statistics like the paper's Table II, plus the diversity numbers the corpus is held to.

Diversity: distinct normalised transcripts / samples; distinct word 3-grams; and, per fold, the
share of its transcripts whose normalised wording also occurs in another fold (what a model
trained leave-one-fold-out could have memorised).
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Sequence
from typing import Any

from dialnav.data.dialogue.noise import normalize
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.speakers import Speaker
from dialnav.plan import Category

__all__ = ["corpus_stats", "speaker_stats", "stats_markdown"]

_CATEGORIES = [str(c) for c in Category]


def corpus_stats(samples: Sequence[Sample]) -> dict[str, Any]:
    """The statistics report of ``samples`` as a JSON-ready dict."""
    n = len(samples)
    keys = [normalize(s.text) for s in samples]
    folds_of: dict[str, set[int]] = defaultdict(set)
    trigrams: set[tuple[str, ...]] = set()
    vocab: set[str] = set()
    n_words = 0
    for s, key in zip(samples, keys, strict=True):
        folds_of[key].add(s.fold)
        words = key.split()
        n_words += len(words)
        vocab.update(words)
        trigrams.update(zip(words, words[1:], words[2:], strict=False))
    fold_n: Counter[int] = Counter(s.fold for s in samples)
    leaked: Counter[int] = Counter(
        s.fold for s, key in zip(samples, keys, strict=True) if len(folds_of[key]) > 1
    )
    leak = {str(f): leaked[f] / fold_n[f] for f in sorted(fold_n)}
    before = Counter(s.category for s in samples if s.source == "generated")
    after = Counter(s.category for s in samples)
    per_fold_cat: dict[str, dict[str, int]] = defaultdict(dict)
    for (f, c), v in sorted(Counter((s.fold, s.category) for s in samples).items()):
        per_fold_cat[str(f)][c] = v
    return {
        "samples": n,
        "categories": {
            c: {"before": before.get(c, 0), "after": after.get(c, 0), "share": after.get(c, 0) / n}
            for c in _CATEGORIES
        },
        "sources": dict(sorted(Counter(s.source for s in samples).items())),
        "speakers": dict(sorted(Counter(s.speaker for s in samples).items())),
        "folds": {str(f): fold_n[f] for f in sorted(fold_n)},
        "fold_categories": dict(per_fold_cat),
        "plan_length": {
            str(k): v for k, v in sorted(Counter(len(s.plan_out) for s in samples).items())
        },
        "vocabulary": len(vocab),
        "mean_words": n_words / n if n else 0.0,
        "distinct_transcripts": len(folds_of),
        "distinct_ratio": len(folds_of) / n if n else 0.0,
        "distinct_trigrams": len(trigrams),
        "cross_fold_wording_share": leak,
        "cross_fold_wording_max": max(leak.values(), default=0.0),
    }


def speaker_stats(speakers: Sequence[Speaker]) -> dict[str, Any]:
    """How different the speakers' phrase inventories are (Jaccard overlap of their variants)."""
    inventories = [
        {(slot, v) for slot, s in spk.slots.items() for v in s.variants} for spk in speakers
    ]
    same_fold: list[float] = []
    other_fold: list[float] = []
    for i, a in enumerate(inventories):
        for j in range(i + 1, len(inventories)):
            b = inventories[j]
            overlap = len(a & b) / len(a | b)
            (same_fold if speakers[i].fold == speakers[j].fold else other_fold).append(overlap)

    def mean(xs: list[float]) -> float:
        return sum(xs) / len(xs) if xs else 0.0

    return {
        "speakers": len(speakers),
        "distinct_inventories": len({frozenset(x) for x in inventories}),
        "archetypes": dict(sorted(Counter(s.archetype for s in speakers).items())),
        "mean_overlap_same_fold": mean(same_fold),
        "mean_overlap_other_fold": mean(other_fold),
        "max_overlap": max(same_fold + other_fold, default=0.0),
    }


def _table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(x) for x in row) + " |" for row in rows]
    return [*out, ""]


def stats_markdown(stats: dict[str, Any], title: str = "Dialogue corpus") -> str:
    """The report as Markdown: categories (Table II), folds, lengths, diversity, speakers."""
    lines = [f"# {title}", ""]
    lines += [f"{stats['samples']:,} samples.", ""]
    lines += ["## Categories (paper Table II)", ""]
    cats = stats["categories"]
    lines += _table(
        ("category", "before augmentation", "after", "share"),
        [(c, v["before"], v["after"], f"{100 * v['share']:.1f}%") for c, v in cats.items()],
    )
    lines += ["## Sources", ""]
    lines += _table(("source", "samples"), list(stats["sources"].items()))
    lines += ["## Folds (speakers are the unit)", ""]
    leak = stats["cross_fold_wording_share"]
    lines += _table(
        ("fold", "samples", *_CATEGORIES, "wording also in other folds"),
        [
            (
                f,
                v,
                *(stats["fold_categories"][f].get(c, 0) for c in _CATEGORIES),
                f"{100 * leak[f]:.2f}%",
            )
            for f, v in stats["folds"].items()
        ],
    )
    lines += ["## Plan length (tokens of plan_out)", ""]
    lines += _table(("length", "samples"), list(stats["plan_length"].items()))
    lines += ["## Diversity", ""]
    lines += _table(
        ("measure", "value"),
        [
            ("distinct transcripts / samples", f"{stats['distinct_ratio']:.4f}"),
            ("distinct word 3-grams", f"{stats['distinct_trigrams']:,}"),
            ("vocabulary (distinct words)", f"{stats['vocabulary']:,}"),
            ("mean words per transcript", f"{stats['mean_words']:.1f}"),
            (
                "max share of a fold's wording seen in other folds",
                f"{100 * stats['cross_fold_wording_max']:.2f}%",
            ),
        ],
    )
    if "generation" in stats:
        gen = stats["generation"]
        lines += ["## Generation", ""]
        lines += _table(
            ("what", "count"),
            [
                ("transcripts remade because another fold had the same wording", gen["remade"]),
                ("repeats kept after the retries (same fold, or out of retries)", gen["kept"]),
            ],
        )
    if "speaker_styles" in stats:
        sp = stats["speaker_styles"]
        lines += ["## Speaker styles", ""]
        lines += _table(
            ("measure", "value"),
            [
                (
                    "speakers / distinct phrase inventories",
                    f"{sp['speakers']} / {sp['distinct_inventories']}",
                ),
                ("archetypes", ", ".join(f"{k} {v}" for k, v in sp["archetypes"].items())),
                (
                    "mean inventory overlap, same fold (Jaccard)",
                    f"{sp['mean_overlap_same_fold']:.3f}",
                ),
                ("mean inventory overlap, other folds", f"{sp['mean_overlap_other_fold']:.3f}"),
                ("largest overlap of two speakers", f"{sp['max_overlap']:.3f}"),
            ],
        )
    lines += ["## Speakers", ""]
    lines += _table(("speaker", "samples"), list(stats["speakers"].items()))
    return "\n".join(lines)
