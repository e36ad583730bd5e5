#!/bin/bash
# Issue 33: bench_pipeline --large with a plain .off ran zcat on it, left an empty
# /tmp/sp_bench_large.off that broke every later run, and aborted nine minutes in. Now:
#  - the bench's large-mesh path runs on a small .off and on its .off.gz (--large-only);
#  - a missing, non-OFF or non-gzip --large (or --tessellated) gives one line and a non-zero exit within seconds,
#    and leaves no file in /tmp;
#  - every example and benchmark program, given a missing file, ends with a non-zero exit
#    status and a message naming it, never with an abort (a signal).
#   test_programs_bad_input.sh BIN_DIR MESH.off WORK_DIR
set -u
bin="$1"; mesh="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
fail=0
missing="$work/no_such_mesh.off"

# ends(status): an exit status from 1 to 125, not a signal (128 + n) nor 0
ends_cleanly() { [ "$1" -ge 1 ] && [ "$1" -le 125 ]; }

# the bench on a small mesh, plain and gzipped
cp "$mesh" "$work/small.off"
gzip -c "$mesh" > "$work/small.off.gz"
for large in "$work/small.off" "$work/small.off.gz"; do
  if ! timeout 300 "$bin/bench_pipeline" --large "$large" --large-only > "$work/bench.out" 2> "$work/bench.err"; then
    echo "FAIL: bench_pipeline --large $large --large-only failed:"; cat "$work/bench.err"; fail=1
  elif ! grep -q "^large .*read (ours" "$work/bench.out"; then
    echo "FAIL: bench_pipeline --large $large printed no row of the large mesh"; cat "$work/bench.out"; fail=1
  fi
done
# the tessellated row (issue 31) takes the same path
if ! timeout 300 "$bin/bench_pipeline" --tessellated "$work/small.off" --large-only > "$work/bench.out" 2> "$work/bench.err"; then
  echo "FAIL: bench_pipeline --tessellated small.off --large-only failed:"; cat "$work/bench.err"; fail=1
elif ! grep -q "^tessellated .*read (ours" "$work/bench.out" || grep -q "^large " "$work/bench.out"; then
  echo "FAIL: bench_pipeline --tessellated small.off --large-only: not the tessellated rows alone"; cat "$work/bench.out"; fail=1
fi

# bad --large: one line, non-zero, at once
cp "$mesh" "$work/small.txt"
printf 'not a mesh\n' > "$work/bad.off"
printf 'OFF\n3 1 0\n0 0 0\n' > "$work/truncated.off"
cp "$work/bad.off" "$work/bad.off.gz" # not gzip
for option in --large --tessellated; do
for large in "$missing" "$work/bad.off" "$work/truncated.off" "$work/bad.off.gz" "$work/small.txt"; do
  start=$(date +%s)
  timeout 60 "$bin/bench_pipeline" $option "$large" > "$work/bench.out" 2> "$work/bench.err"
  status=$?
  seconds=$(( $(date +%s) - start ))
  lines=$(wc -l < "$work/bench.err")
  if ! ends_cleanly $status; then echo "FAIL: bench_pipeline $option $large: exit status $status"; fail=1; fi
  if [ "$lines" -ne 1 ]; then echo "FAIL: bench_pipeline $option $large: $lines lines on stderr:"; cat "$work/bench.err"; fail=1; fi
  if ! grep -q "$(basename "$large")" "$work/bench.err"; then echo "FAIL: bench_pipeline $option $large: the message does not name the file"; fail=1; fi
  if [ "$seconds" -gt 20 ]; then echo "FAIL: bench_pipeline $option $large took $seconds s to fail"; fail=1; fi
  if [ -s "$work/bench.out" ]; then echo "FAIL: bench_pipeline $option $large printed rows before failing"; fail=1; fi
done
done
# nonsense options
for args in "--large" "--tessellated" "--frobnicate" "--large-only"; do
  timeout 60 "$bin/bench_pipeline" $args > /dev/null 2> "$work/bench.err"
  status=$?
  ends_cleanly $status || { echo "FAIL: bench_pipeline $args: exit status $status"; fail=1; }
done

# every example and benchmark program, given a missing file
check_missing() { # NAME, then the command line
  local name="$1"; shift
  timeout 120 "$@" > "$work/out" 2> "$work/err"
  local status=$?
  if ! ends_cleanly $status; then echo "FAIL: $name on a missing file: exit status $status"; cat "$work/err"; fail=1; fi
  if ! grep -q "no_such_mesh" "$work/err"; then echo "FAIL: $name on a missing file: no message naming it"; cat "$work/err"; fail=1; fi
}
for example in g1_partition_example hybrid_partition_example interactive_refinement_example fe_boundary_example; do
  [ -x "$bin/$example" ] && check_missing "$example" "$bin/$example" "$missing"
done
check_missing "fe_boundary_example (.msh)" "$bin/fe_boundary_example" "$work/no_such_mesh.msh" "$work/out_patches"
[ -x "$bin/score_against_ground_truth" ] && check_missing score_against_ground_truth "$bin/score_against_ground_truth" "$work/no_such_mesh"
check_missing bench_pipeline "$bin/bench_pipeline" --large "$missing"
[ -x "$bin/surface_partitioning" ] && check_missing surface_partitioning "$bin/surface_partitioning" partition "$missing"

[ $fail -eq 0 ] && echo "OK: the bench's large mesh, plain and gzipped; bad input ends every program cleanly"
exit $fail
