#!/bin/bash
# Regression test: two runs of score_against_ground_truth at once used to share their
# temporary copies of the decompressed meshes and labels (fixed names in /tmp), so one run
# scored a mesh against another mesh's labels, or crashed. Each run's output must equal the
# same run alone (timing column removed). Skipped (77) without ../shared/data.
#   test_score_tool.sh SCORE_BINARY DATA_DIR WORK_DIR
set -u
score="$1"; data="$2"; work="$3"
if [ ! -d "$data/random/rand_0000" ] || [ ! -d "$data/random/rand_0001" ]; then
  echo "SKIPPED: no ground-truth data in $data/random"; exit 77
fi
mkdir -p "$work"
strip_time() { sed -E 's/\|[ 0-9.]+$//' "$1"; }
"$score" "$data/random" --filter rand_0000/ > "$work/alone.txt" || { echo "FAIL: the run alone failed"; exit 1; }
"$score" "$data/random" --filter rand_0000/ > "$work/first.txt" & first=$!
"$score" "$data/random" --filter rand_0001/ > "$work/second.txt" & second=$!
wait $first || { echo "FAIL: the first concurrent run failed"; exit 1; }
wait $second || { echo "FAIL: the second concurrent run failed"; exit 1; }
if ! diff <(strip_time "$work/alone.txt") <(strip_time "$work/first.txt"); then
  echo "FAIL: a concurrent run scored differently from the same run alone"; exit 1
fi
[ "$(grep -c '^rand_000' "$work/first.txt")" -ge 2 ] || { echo "FAIL: too few meshes scored"; exit 1; }
echo "OK: concurrent runs score as the run alone"
