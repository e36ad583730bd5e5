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
# --g1-angle is the crease angle of `curvature` too, as of `partition` (regression: it stayed
# 30 degrees). At 180 degrees nothing is a crease: the fits run across the plate's 90-degree
# edges, and the largest |H| is ten times that of the hole walls at 30 (measured 1.15 and 0.12).
check "curvature --g1-angle 180" 0 "$tool" curvature "$in" -o "$work/c180.txt" --g1-angle 180
check "curvature --g1-angle 30" 0 "$tool" curvature "$in" -o "$work/c30.txt" --g1-angle 30
largest_mean() { awk 'NR > 1 && $3 != "nan" { v = $3 < 0 ? -$3 : $3; if(v > m) m = v } END { print m + 0 }' "$1"; }
awk -v wide="$(largest_mean "$work/c180.txt")" -v sharp="$(largest_mean "$work/c30.txt")" 'BEGIN { exit !(wide > 3 * sharp) }' ||
  { echo "FAIL curvature: --g1-angle does not set the crease angle ($(largest_mean "$work/c180.txt") vs $(largest_mean "$work/c30.txt"))"; fail=1; }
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
check "serve: bad port" 2 "$tool" serve "$in" --port 70000
check "serve: no page" 1 "$tool" serve "$in" --web-dir "$work" --port 0
grep -q "index.html" "$work/err" || { echo "FAIL serve: the message does not name the page"; fail=1; }
check "serve: missing input" 1 "$tool" serve "$work/none.off" --port 0

# an existing output survives a failed run, and the input is never modified
echo "keep me" > "$work/keep.txt"
sum_before=$(md5sum < "$in")
check "failed run" 1 "$tool" partition "$work/trunc.off" --labels "$work/keep.txt"
[ "$(cat "$work/keep.txt")" = "keep me" ] || { echo "FAIL existing output was overwritten"; fail=1; }
[ "$(md5sum < "$in")" = "$sum_before" ] || { echo "FAIL input modified"; fail=1; }
ls "$work" | grep -q '\.tmp' && { echo "FAIL temporary file left behind"; fail=1; }
# The bad-input catalogue (issue 7). Graceful results, documented in the manual ("Bad input"):
P='0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
graceful() { # name, file, report key, minimum count
  check "$1" 0 "$tool" partition "$2" --report "$work/g.json" --labels "$work/g.labels" --quiet
  python3 - "$work/g.json" "$3" "$4" <<'PY' || { echo "FAIL $1: the report does not count it"; fail=1; }
import json, sys
r = json.load(open(sys.argv[1]))
assert r["input"][sys.argv[2]] >= int(sys.argv[3]), r["input"]
PY
}
printf "OFF\n4 5 0\n$P""3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 3 2\n" > "$work/dup.off"
graceful "duplicated face: its edges become non-manifold, split into borders" "$work/dup.off" non_manifold_edges 3
printf "OFF\n5 5 0\n$P""0.5 0 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 4 1\n" > "$work/zero.off"
graceful "zero-area face: counted as degenerate, joins a neighbour" "$work/zero.off" degenerate_faces 1
printf "OFF\n6 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n0 1 0\n1 1 0\n4 0 1 2 3\n3 0 1 5\n" > "$work/collinear.off"
graceful "collinear quad: counted as degenerate" "$work/collinear.off" degenerate_faces 1
printf "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n" > "$work/nm.off"
graceful "non-manifold edge: split" "$work/nm.off" non_manifold_edges 1
printf "OFF\n4 4 0\n$P""3 0 1 2\n3 0 1 3\n3 1 2 3\n3 0 3 2\n" > "$work/orient.off"
graceful "inconsistent orientation: faces reoriented" "$work/orient.off" reoriented_faces 1
printf "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" > "$work/single.off"
graceful "a single face: one patch" "$work/single.off" faces 1
[ "$(sort -u "$work/g.labels")" = "0" ] || { echo "FAIL single face: not one patch 0"; fail=1; }
printf "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n" > "$work/nofaces.off"
check "0 faces" 1 "$tool" partition "$work/nofaces.off"
for e in off msh vtk vtu inp stl ply obj; do
  : > "$work/empty.$e"
  check "empty .$e" 1 "$tool" partition "$work/empty.$e"
  python3 -c "import random, sys; random.seed(7); sys.stdout.buffer.write(bytes(random.getrandbits(8) for _ in range(4000)))" > "$work/garbage.$e"
  check "binary garbage .$e" 1 "$tool" partition "$work/garbage.$e"
  grep -q "garbage.$e" "$work/err" || { echo "FAIL garbage .$e: the message does not name the file"; fail=1; }
done
printf 'OFF\n99999999 99999999 0\n0 0 0\n' > "$work/huge.off"
check "huge counts in a tiny file" 1 "$tool" partition "$work/huge.off"
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4000000000\n1 0 0 0\n' > "$work/huge.msh"
check "huge node count in a tiny .msh" 1 "$tool" partition "$work/huge.msh"
mkdir -p "$work/dir.msh"
check "a directory named .msh" 1 "$tool" partition "$work/dir.msh"

# SIGINT at any moment leaves either the complete output or none, and no temporary file
python3 - "$work/big.off" <<'PY'
import sys
n = 400  # a 2 x 400 x 400 triangle grid, wavy so that G2 has work
with open(sys.argv[1], "w") as f:
    f.write(f"OFF\n{(n + 1) ** 2} {2 * n * n} 0\n")
    import math
    for j in range(n + 1):
        for i in range(n + 1):
            f.write(f"{i / n} {j / n} {0.05 * math.sin(6 * i / n) * math.cos(5 * j / n)}\n")
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            f.write(f"3 {a} {a + 1} {a + n + 2}\n3 {a} {a + n + 2} {a + n + 1}\n")
PY
for delay in 0.3 0.8 1.5 2.5; do
  rm -f "$work/int.ply"
  "$tool" partition "$work/big.off" -o "$work/int.ply" --quiet & pid=$!
  sleep $delay; kill -INT $pid 2>/dev/null; wait $pid; status=$?
  if [ -f "$work/int.ply" ]; then
    [ "$(head -c 3 "$work/int.ply")" = "ply" ] || { echo "FAIL SIGINT after $delay s: partial output"; fail=1; }
  fi
  ls "$work" | grep -q '\.tmp' && { echo "FAIL SIGINT after $delay s: temporary file left"; fail=1; }
  echo "ok   SIGINT after $delay s: exit $status, output $( [ -f "$work/int.ply" ] && echo complete || echo absent ), no temporary file"
done

# On a terminal (a pseudo-terminal from script(1)), partition keeps one progress line on stderr
# with every stage and its time; redirected, it prints none.
if command -v script >/dev/null; then
  script -qec "'$tool' partition '$in' --labels '$work/p.txt'" "$work/typescript" >/dev/null 2>&1
  progress=$(tr '\r' '\n' < "$work/typescript" | grep 'surface_partitioning: read' | tail -1)
  for stage in read G1 curvatures G2 write; do
    echo "$progress" | grep -q "$stage [0-9.]* s" || { echo "FAIL progress line: no time for $stage in '$progress'"; fail=1; }
  done
  "$tool" partition "$in" --labels "$work/p.txt" 2>"$work/err" >/dev/null
  grep -q 'surface_partitioning: read' "$work/err" && { echo "FAIL progress line on a redirected stderr"; fail=1; }
  echo "ok   progress line on a terminal: $progress"
else
  echo "*** progress line not checked: script(1) is absent ***"
fi

# many files at once: each with the same options, a bad one reported, the others written
mkdir -p "$work/many"
"$tool" partition "$in" -o "$work/many/plate.bdf" --g2 off --quiet
"$tool" partition "$in" -o "$work/many/plate.k" --g2 off --quiet
cp "$work/many/plate.k" "$work/many/plate_dyna.k"
echo "not a mesh" > "$work/many/broken.msh"
cp "$work/many/plate.bdf" "$work/many/plate.bdf.before"
check "many files: one bad gives status 1" 1 "$tool" partition "$work/many/plate.bdf" "$work/many/broken.msh" "$work/many/plate_dyna.k" \
  "$in" --out-dir "$work/many/out" -j 2 --out-format vtu
for f in plate.vtu plate_dyna.vtu plate_holes.vtu; do
  [ -s "$work/many/out/$f" ] || { echo "FAIL many files: $f not written"; fail=1; }
done
grep -q "broken.msh" "$work/err" || { echo "FAIL many files: no error line for the bad file"; cat "$work/err"; fail=1; }
grep -q "1 of 4 files failed" "$work/err" || { echo "FAIL many files: no count of the failures"; fail=1; }
[ "$(grep -c 'patches' "$work/out")" = 3 ] || { echo "FAIL many files: not 3 summary lines"; cat "$work/out"; fail=1; }
check "many files: names that collide are a usage error" 2 "$tool" partition "$work/many/plate.bdf" "$work/many/plate.k" \
  --out-dir "$work/many/out" --out-format vtu
check "many files: each in its own format" 0 "$tool" partition "$work/many/plate.bdf" "$work/many/plate.k" "$in" \
  --out-dir "$work/many/own" --quiet
for f in plate.bdf plate.k plate_holes.off; do
  [ -s "$work/many/own/$f" ] || { echo "FAIL many files: $f not written"; fail=1; }
done
check "many files: the input is never the output" 1 "$tool" partition "$work/many/plate.bdf" "$in" --out-dir "$work/many"
cmp -s "$work/many/plate.bdf" "$work/many/plate.bdf.before" || { echo "FAIL many files: the input was modified"; fail=1; }
grep -q "is the input itself" "$work/err" || { echo "FAIL many files: no message for the input as output"; fail=1; }
# one file: -o, --labels or --report naming the input is refused, and the input is unchanged
cp "$in" "$work/own_input.off"
for option in -o --labels --report; do
  check "$option naming the input is refused" 1 "$tool" partition "$work/own_input.off" $option "$work/own_input.off" --quiet
  cmp -s "$in" "$work/own_input.off" || { echo "FAIL $option naming the input modified it"; fail=1; }
done
check "several inputs need --out-dir" 2 "$tool" partition "$in" "$in"
check "-j needs --out-dir" 2 "$tool" partition "$in" -j 2

exit $fail
