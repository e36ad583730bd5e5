#!/usr/bin/env bash
# The command-line tool: exit codes, labels in input order, clear errors, atomic outputs.
set -u
tool=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { # name, expected status, command...
  local name=$1 want=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" != "$want" ]; then echo "FAIL $name: exit $got, expected $want"; cat "$work/err"; fail=1; else echo "ok   $name"; fi
}
in=$data/plate_holes.off
faces=$(sed -n 2p "$in" | awk '{print $2}')

check "partition succeeds" 0 "$tool" partition "$in" --labels "$work/l.txt" --report "$work/r.json" -o "$work/o.ply" --quiet
[ "$(wc -l < "$work/l.txt")" = "$faces" ] || { echo "FAIL labels: not one line per face"; fail=1; }
grep -qv '^[0-9][0-9]*$' "$work/l.txt" && { echo "FAIL labels: non-integer line"; fail=1; }
head -c 3 "$work/o.ply" | grep -q ply || { echo "FAIL ply header"; fail=1; }
grep -q '"patches"' "$work/r.json" || { echo "FAIL report"; fail=1; }
python3 -c "import json,sys; json.load(open('$work/r.json'))" 2>/dev/null || { command -v python3 >/dev/null && { echo "FAIL report is not JSON"; fail=1; }; }
check "off output" 0 "$tool" partition "$in" -o "$work/o.off" --g2 off --quiet
check "g2 single" 0 "$tool" partition "$in" --g2 single --labels "$work/s.txt" --quiet
check "user markers" 0 "$tool" partition "$in" --markers 0:0.01 --labels "$work/m.txt" --quiet
check "planar" 0 "$tool" partition "$in" --planar --curvature k1 --bins 40 --quiet

# labels in input order: the G1 labels of the bundled part reproduce its ground truth grouping
check "g1 labels" 0 "$tool" partition "$in" --g2 off --labels "$work/g1.txt" --quiet
python3 - "$work/g1.txt" "$data/plate_holes.labels" <<'PY' || { echo "FAIL labels not in input order"; fail=1; }
import sys
ours = [int(x) for x in open(sys.argv[1])]
truth = [int(x) for x in open(sys.argv[2])]
assert len(ours) == len(truth)
# every G1 patch of ours must be a union of ground-truth patches (G1 is coarser than G2)
m = {}
for a, b in zip(ours, truth):
    m.setdefault(b, a)
    assert m[b] == a, "a ground-truth patch spans two G1 patches: labels out of order?"
PY

check "curvature" 0 "$tool" curvature "$in" -o "$work/c.txt" --estimator quartic
[ "$(head -c 1 "$work/c.txt")" = "#" ] || { echo "FAIL curvature header"; fail=1; }
[ "$(($(wc -l < "$work/c.txt") - 1))" = "$(sed -n 2p "$in" | awk '{print $1}')" ] || { echo "FAIL curvature: one line per vertex"; fail=1; }
# isolated vertices (0 and 5) get nan lines, in input order
printf 'OFF\n6 4 0\n9 9 9\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 5 5\n3 1 3 2\n3 1 2 4\n3 2 3 4\n3 1 4 3\n' > "$work/iso.off"
check "curvature with isolated vertices" 0 "$tool" curvature "$work/iso.off" -o "$work/iso.txt"
[ "$(wc -l < "$work/iso.txt")" = "7" ] || { echo "FAIL isolated vertices: one line per vertex"; fail=1; }
check "histogram svg" 0 "$tool" histogram "$in" --patch 0 -o "$work/h.svg"
grep -q "<svg" "$work/h.svg" || { echo "FAIL svg"; fail=1; }
check "histogram json" 0 "$tool" histogram "$in" --patch 0 --curvature k1 -o "$work/h.json"

# bad input: status 1 with a message naming the file
check "missing file" 1 "$tool" partition "$work/none.off"
grep -q "none.off" "$work/err" || { echo "FAIL missing-file message"; fail=1; }
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n' > "$work/trunc.off"
check "truncated OFF" 1 "$tool" partition "$work/trunc.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' > "$work/index.off"
check "index out of range" 1 "$tool" partition "$work/index.off"
printf 'OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n' > "$work/nan.off"
check "NaN coordinate" 1 "$tool" partition "$work/nan.off"
cp "$in" "$work/mesh.xyz"
check "unknown extension" 1 "$tool" partition "$work/mesh.xyz"
grep -q "unknown format" "$work/err" || { echo "FAIL unknown-format message"; fail=1; }
check "directory" 1 "$tool" partition "$work"
check "no such patch" 1 "$tool" histogram "$in" --patch 999 -o "$work/h2.json"
# bad usage: status 2
check "no command" 2 "$tool"
check "unknown option" 2 "$tool" partition "$in" --frobnicate
check "bad angle" 2 "$tool" partition "$in" --g1-angle 200
check "bad g2" 2 "$tool" partition "$in" --g2 maybe
check "bad markers" 2 "$tool" partition "$in" --markers x
check "unsorted markers" 1 "$tool" partition "$in" --markers 0:0.2,0.1

# an existing output survives a failed run, and the input is never modified
echo "keep me" > "$work/keep.txt"
sum_before=$(md5sum < "$in")
check "failed run" 1 "$tool" partition "$work/trunc.off" --labels "$work/keep.txt"
[ "$(cat "$work/keep.txt")" = "keep me" ] || { echo "FAIL existing output was overwritten"; fail=1; }
[ "$(md5sum < "$in")" = "$sum_before" ] || { echo "FAIL input modified"; fail=1; }
ls "$work" | grep -q '\.tmp' && { echo "FAIL temporary file left behind"; fail=1; }
exit $fail
