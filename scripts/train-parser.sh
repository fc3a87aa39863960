#!/usr/bin/env bash
# Reproduce the shipped neural parser (docs/models/parser/MODEL_CARD.md, "Data, split,
# commands"): the corpus, two sets of corpora of the hand-written phrasing sets developed on (a-n,
# p-r; never o, s or w, which stay unread) -- 2,000 samples per set for the first network, 4,000
# (other seeds) for the second -- each network trained on speaker folds 0-2, the two combined
# into one ensemble, its gate calibrated on fold 3, and the scores on held-out fold 4. About three
# hours on 2 CPU cores.
#
#   scripts/train-parser.sh OUT            (or: make parser-model OUT=...)
#
# OUT/run/model is the artefact: DIALNAV_PARSER_MODEL=OUT/run/model makes every command use it.
# Rerun the same command to resume an interrupted run. TRAIN_ARGS adds options to `dialnav train
# parser` (for a smoke run: TRAIN_ARGS="--max-samples 200 --max-steps 5").
set -euo pipefail
out=${1:?usage: scripts/train-parser.sh OUT}
python=${PYTHON:-python}
# speakers of folds 0-2 (speaker i is in fold i % 5): phrasing corpora never hold a fold-3
# (calibration) or fold-4 (test) speaker
speakers=$("$python" -c "from dialnav.data.dialogue.speakers import SPEAKER_NAMES as S
print(' '.join(n for i, n in enumerate(S) if i % 5 < 3))")
[ -f "$out/corpus/manifest.json" ] || dialnav data dialogue --out "$out/corpus"
# one network per (samples per set, first seed): its phrasing corpora, then its training
networks=()
for spec in 2000:20000 4000:21000; do
  per_set=${spec%%:*}
  seed=${spec#*:}
  extra=()
  for item in v1:a v1:b v1:c v1:d v1:e v1:f v1:g v1:h v1:i v2:j v2:k v2:l v2:m v2:n v3:p v3:q v3:r; do
    seed=$((seed + 1))
    set_dir="$out/phrasings-$per_set/${item#*:}"
    # shellcheck disable=SC2086  # the speaker names are words
    [ -f "$set_dir/manifest.json" ] || dialnav data dialogue --out "$set_dir" --samples "$per_set" \
      --seed "$seed" --speakers $speakers --phrasings "eval_sets/phrasings-${item%%:*}.json" \
      --phrasings-set "${item#*:}"
    extra+=("$set_dir")
  done
  # shellcheck disable=SC2086  # TRAIN_ARGS are words
  dialnav train parser --corpus "$out/corpus" --also "${extra[@]}" --out "$out/net-$per_set" \
    --folds 0 1 2 --epochs 6 --eval-samples 0 ${TRAIN_ARGS:-}
  networks+=("$out/net-$per_set/model")
done
[ -f "$out/run/model/parser.json" ] || dialnav train parser-ensemble --models "${networks[@]}" \
  --out "$out/run"
dialnav train parser --corpus "$out/corpus" --out "$out/run" --folds 0 1 2 --calibrate-only \
  --calibrate-on 3 --eval-samples 0
DIALNAV_PARSER_MODEL="$out/run/model" dialnav eval parser --parser rule --parser neural \
  --corpus "$out/corpus" --fold 4 --out "$out/eval"
echo "model: $out/run/model; scores: $out/eval"
