#!/usr/bin/env python3
"""Scores the surface types of our report against the CAD types of ../shared/data/cad.

For every medium mesh: run `surface_partitioning partition --report`, map each of our patches
to the ground-truth patch holding most of its faces, and compare our type with the CAD type
(OpenCASCADE names: Plane, Cylinder, Cone, Sphere, Torus, ...), area-weighted.

    python3 benchmark/score_surface_types.py [build/bin/surface_partitioning] [DATA_DIR]
"""
import collections, glob, json, os, subprocess, sys, tempfile

tool = sys.argv[1] if len(sys.argv) > 1 else "build/bin/surface_partitioning"
data = sys.argv[2] if len(sys.argv) > 2 else "../shared/data/cad"
names = {"Plane": "plane", "Cylinder": "cylinder", "Cone": "cone", "Sphere": "sphere", "Torus": "torus"}
total_area = right_area = 0.0
for off in sorted(glob.glob(os.path.join(data, "*", "*_medium_*.off"))):
    part = os.path.basename(os.path.dirname(off))
    truth = [int(x) for x in open(off[:-4] + ".labels")]
    cad = {p["id"]: names.get(p["type"], "freeform") for p in json.load(open(os.path.join(data, part, part + ".json")))["patches"]}
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([tool, "partition", off, "--labels", d + "/l", "--report", d + "/r.json", "--quiet"], check=True)
        ours = [int(x) for x in open(d + "/l")]
        report = json.load(open(d + "/r.json"))
    votes = collections.defaultdict(collections.Counter)
    for a, b in zip(ours, truth):
        votes[a][b] += 1
    area_ok = area_all = 0.0
    wrong = []
    for p in report["patches"]:
        gt = votes[p["id"]].most_common(1)[0][0]
        ok = p["surface"]["type"] == cad[gt]
        area_all += p["area"]
        area_ok += p["area"] if ok else 0.0
        if not ok:
            wrong.append(f'{p["surface"]["type"]}->{cad[gt]}')
    total_area += area_all
    right_area += area_ok
    print(f"{os.path.basename(off):36s} type accuracy (area) {area_ok / area_all:6.3f}  {' '.join(wrong)}")
print(f"all: {right_area / total_area:.3f} of the area has the CAD surface type")
