"""Fit the ASR noise channel to real (reference, recognised) pairs by word-level alignment.

Each pair is aligned with Levenshtein distance over words (substitution, deletion, insertion all
cost 1; ties prefer a substitution, then a deletion). Counts give global rates per reference word
and, for words seen at least ``min_count`` times, the word's own rates (shrunk towards the global
ones by ``prior`` pseudo-observations) and what it was misheard as.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from typing import Any

from dialnav.data.dialogue.noise import normalize

__all__ = ["align", "fit_channel"]

Op = tuple[str, str | None, str | None]  # ("ok" | "sub" | "del" | "ins", ref word, hyp word)


def align(ref: Sequence[str], hyp: Sequence[str]) -> list[Op]:
    """The edit operations turning ``ref`` into ``hyp`` (minimum word edit distance)."""
    n, m = len(ref), len(hyp)
    dist = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        dist[i][0] = i
    for j in range(m + 1):
        dist[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            same = ref[i - 1] == hyp[j - 1]
            dist[i][j] = min(
                dist[i - 1][j - 1] + (0 if same else 1),
                dist[i - 1][j] + 1,
                dist[i][j - 1] + 1,
            )
    ops: list[Op] = []
    i, j = n, m
    while i or j:
        if i and j and dist[i][j] == dist[i - 1][j - 1] + (ref[i - 1] != hyp[j - 1]):
            ops.append(("ok" if ref[i - 1] == hyp[j - 1] else "sub", ref[i - 1], hyp[j - 1]))
            i, j = i - 1, j - 1
        elif i and dist[i][j] == dist[i - 1][j] + 1:
            ops.append(("del", ref[i - 1], None))
            i -= 1
        else:
            ops.append(("ins", None, hyp[j - 1]))
            j -= 1
    ops.reverse()
    return ops


def fit_channel(
    pairs: Iterable[tuple[str, str]],
    *,
    min_count: int = 8,
    prior: float = 4.0,
    meta: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The channel table (JSON-ready) fitted to ``(reference text, recognised text)`` pairs."""
    seen: Counter[str] = Counter()
    subs: dict[str, Counter[str]] = {}
    dels: Counter[str] = Counter()
    ins: Counter[str] = Counter()
    n_pairs = n_exact = 0
    for ref_text, hyp_text in pairs:
        ref, hyp = normalize(ref_text).split(), normalize(hyp_text).split()
        n_pairs += 1
        n_exact += ref == hyp
        for op, r, h in align(ref, hyp):
            if r is not None:
                seen[r] += 1
            if op == "sub":
                assert r is not None
                assert h is not None
                subs.setdefault(r, Counter())[h] += 1
            elif op == "del":
                assert r is not None
                dels[r] += 1
            elif op == "ins":
                assert h is not None
                ins[h] += 1
    n = sum(seen.values())
    n_sub = sum(sum(c.values()) for c in subs.values())
    g_sub, g_del, g_ins = (
        n_sub / max(n, 1),
        sum(dels.values()) / max(n, 1),
        sum(ins.values()) / max(n, 1),
    )
    words: dict[str, dict[str, Any]] = {}
    for w, count in sorted(seen.items()):
        confusions = subs.get(w, Counter())
        if count < min_count and not confusions:
            continue
        words[w] = {
            "n": count,
            "sub": (sum(confusions.values()) + prior * g_sub) / (count + prior),
            "del": (dels[w] + prior * g_del) / (count + prior),
            "subs": dict(confusions.most_common(8)),
        }
    return {
        **(meta or {}),
        "utterances": n_pairs,
        "exact_utterances": n_exact,
        "ref_words": n,
        "wer": (n_sub + sum(dels.values()) + sum(ins.values())) / max(n, 1),
        "global": {"sub": g_sub, "del": g_del, "ins": g_ins},
        "words": words,
        "ins_words": dict(ins.most_common(30)),
    }
