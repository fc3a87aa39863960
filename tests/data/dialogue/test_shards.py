"""Corpus folders: atomic shards, manifest last, a reader that rejects unlisted or altered data."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dialnav.data.dialogue import CorpusConfig
from dialnav.data.dialogue.corpus import build_corpus, tts_asr_samples
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import MANIFEST, iter_corpus, load_corpus, write_corpus
from dialnav.errors import DataError

SMALL = CorpusConfig(samples=600, seed=5)


@pytest.fixture
def corpus_dir(tmp_path: Path) -> Path:
    out = tmp_path / "corpus"
    build_corpus(SMALL, out)
    return out


def test_manifest_lists_shards_counts_speakers(corpus_dir: Path) -> None:
    manifest = json.loads((corpus_dir / MANIFEST).read_text())
    assert manifest["generator"] == "dialogue-v2"
    assert manifest["seed"] == 5
    assert len(manifest["speakers"]) == 50
    assert sum(e["lines"] for e in manifest["shards"]) == manifest["counts"]["samples"]
    assert (corpus_dir / "stats.md").read_text().startswith("# Dialogue corpus")
    stats = json.loads((corpus_dir / "stats.json").read_text())
    assert stats["samples"] == manifest["counts"]["samples"]


def test_reader_returns_what_was_written_and_filters_folds(corpus_dir: Path) -> None:
    samples = load_corpus(corpus_dir)
    generated = [s for s in samples if s.source != "tts-asr"]
    assert len(generated) == SMALL.samples
    train = load_corpus(corpus_dir, exclude_folds=[2])
    test = load_corpus(corpus_dir, folds=[2])
    assert {s.fold for s in train} == {0, 1, 3, 4}
    assert {s.fold for s in test} == {2}
    assert len(train) + len(test) == len(samples)
    assert {s.source for s in load_corpus(corpus_dir, sources=["follow-on"])} == {"follow-on"}


def test_same_seed_gives_byte_identical_folders(tmp_path: Path) -> None:
    a, b = tmp_path / "a", tmp_path / "b"
    build_corpus(SMALL, a)
    build_corpus(SMALL, b)
    names = sorted(p.name for p in a.iterdir())
    assert names == sorted(p.name for p in b.iterdir())
    for name in names:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


def test_altered_shard_is_rejected(corpus_dir: Path) -> None:
    shard = sorted(corpus_dir.glob("dialogue-v2-*.jsonl"))[0]
    shard.write_bytes(shard.read_bytes().replace(b'"left"', b'"right"', 1))
    with pytest.raises(DataError, match="hash"):
        load_corpus(corpus_dir)


def test_unlisted_shard_is_ignored(corpus_dir: Path) -> None:
    n = len(load_corpus(corpus_dir))
    stray = corpus_dir / "dialogue-v2-00099.jsonl"
    stray.write_text((corpus_dir / "dialogue-v2-00000.jsonl").read_text())
    assert len(load_corpus(corpus_dir)) == n


def test_interrupted_run_leaves_nothing_a_reader_accepts(corpus_dir: Path) -> None:
    def boom(sample: Sample) -> None:
        if sample.id.endswith("000100"):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        build_corpus(CorpusConfig(samples=300, seed=9), corpus_dir, force=True, on_sample=boom)
    with pytest.raises(DataError, match="manifest"):
        load_corpus(corpus_dir)
    assert not list(corpus_dir.glob(".*.tmp"))


def test_non_empty_folder_needs_force(corpus_dir: Path) -> None:
    with pytest.raises(DataError, match="--force"):
        build_corpus(SMALL, corpus_dir)


def test_output_that_cannot_be_a_folder_is_an_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(DataError, match="file"):
        build_corpus(SMALL, blocker)
    with pytest.raises(DataError, match="cannot create"):
        build_corpus(SMALL, blocker / "sub")


def test_missing_manifest_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="manifest"):
        list(iter_corpus(tmp_path))


def test_bad_line_is_rejected(tmp_path: Path) -> None:
    good = {
        "id": "x",
        "speaker": "ada",
        "fold": 0,
        "plan_in": ["?"],
        "text": "go straight",
        "plan_out": ["forward", "?"],
        "question": "What do I do after going straight?",
        "category": "need-last",
        "source": "generated",
    }
    assert Sample.from_json(good).plan_out.tokens == ("forward", "?")
    with pytest.raises(DataError, match="do not match"):
        Sample.from_json({**good, "question": "Got it. Thanks!"})
    with pytest.raises(DataError, match="bad plan"):
        Sample.from_json({**good, "plan_out": ["forward"]})
    with pytest.raises(DataError, match="fields"):
        Sample.from_json({"id": "x"})


def test_real_tts_asr_samples_are_a_shard_of_their_own(corpus_dir: Path) -> None:
    real = tts_asr_samples()
    assert len(real) >= 200
    assert {s.source for s in real} == {"tts-asr"}
    manifest = json.loads((corpus_dir / MANIFEST).read_text())
    entry = next(e for e in manifest["shards"] if e["file"] == "tts-asr.jsonl")
    assert entry["lines"] == len(real) == manifest["counts"]["tts-asr"]
    assert len(load_corpus(corpus_dir, sources=["tts-asr"])) == len(real)
    only_ada = tts_asr_samples({"ada"})
    assert only_ada
    assert {s.speaker for s in only_ada} == {"ada"}


def test_force_replaces_the_old_corpus_and_keeps_other_files(corpus_dir: Path) -> None:
    (corpus_dir / "notes.txt").write_text("mine")
    (corpus_dir / "dialogue-v2-00042.jsonl").write_text("stale")
    build_corpus(CorpusConfig(samples=50, seed=1), corpus_dir, force=True)
    assert (corpus_dir / "notes.txt").read_text() == "mine"
    assert not (corpus_dir / "dialogue-v2-00042.jsonl").exists()
    assert len([s for s in load_corpus(corpus_dir) if s.source != "tts-asr"]) == 50


def test_unwritable_folder_is_a_data_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # root may write anywhere, so a refused write is simulated where the shard file is made
    def refuse(*args: object, **kwargs: object) -> tuple[int, str]:
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr("dialnav._atomic.tempfile.mkstemp", refuse)
    with pytest.raises(DataError, match=r"cannot write in .*Permission denied"):
        build_corpus(CorpusConfig(samples=20, seed=1), tmp_path / "c")
    with pytest.raises(DataError, match="manifest"):
        load_corpus(tmp_path / "c")


def test_write_corpus_of_hand_made_samples(tmp_path: Path) -> None:
    from dialnav.plan import Plan

    rows = [
        Sample.make(
            f"h{i}", "ada", 0, Plan.unknown(), "turn around", Plan.parse("[turn-around, ?]"), "hand"
        )
        for i in range(3)
    ]
    manifest = write_corpus(tmp_path / "hand", rows, shard_size=2, meta={"note": "test"})
    assert manifest["note"] == "test"
    assert [e["lines"] for e in manifest["shards"]] == [2, 1]
    assert load_corpus(tmp_path / "hand") == rows
