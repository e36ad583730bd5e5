#!/usr/bin/env python3
"""Scores the surface types of our report against the CAD types of the labelled data.

For every mesh of one density: run `surface_partitioning partition --report`, map each of our
patches to the ground-truth patch holding most of its faces, and compare our type with the CAD
type (OpenCASCADE names: Plane, Cylinder, Cone, Sphere, Torus, ...), area-weighted. The meshes
may be gzip-compressed (../shared/data/random).

    python3 benchmark/score_surface_types.py [TOOL] [DATA_DIR] [DENSITY]
    (defaults: build/bin/surface_partitioning ../shared/data/cad medium)
"""
import collections, glob, gzip, json, os, shutil, subprocess, sys, tempfile

tool = sys.argv[1] if len(sys.argv) > 1 else "build/bin/surface_partitioning"
data = sys.argv[2] if len(sys.argv) > 2 else "../shared/data/cad"
density = sys.argv[3] if len(sys.argv) > 3 else "medium"
names = {"Plane": "plane", "Cylinder": "cylinder", "Cone": "cone", "Sphere": "sphere", "Torus": "torus"}


def plain(path, directory):
    """`path`, or a plain copy in `directory` when only `path`.gz exists."""
    if os.path.exists(path):
        return path
    out = os.path.join(directory, os.path.basename(path))
    with gzip.open(path + ".gz", "rb") as src, open(out, "wb") as dst:
        shutil.copyfileobj(src, dst)
    return out


total_area = right_area = 0.0
confusion = collections.Counter()
meshes = sorted(glob.glob(os.path.join(data, "*", f"*_{density}_*.off")) + [
    m[:-3] for m in glob.glob(os.path.join(data, "*", f"*_{density}_*.off.gz"))])
for off in meshes:
    part = os.path.basename(os.path.dirname(off))
    cad = {p["id"]: names.get(p["type"], "freeform") for p in json.load(open(os.path.join(data, part, part + ".json")))["patches"]}
    with tempfile.TemporaryDirectory() as d:
        mesh = plain(off, d)
        truth = [int(x) for x in open(plain(off[:-4] + ".labels", d))]
        subprocess.run([tool, "partition", mesh, "--labels", d + "/l", "--report", d + "/r.json", "--quiet"], check=True)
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
            confusion[wrong[-1]] += 1
    total_area += area_all
    right_area += area_ok
    print(f"{os.path.basename(off):36s} type accuracy (area) {area_ok / area_all:6.3f}  {' '.join(wrong)}")
print(f"all: {right_area / total_area:.3f} of the area has the CAD surface type")
print("patches with another type (ours->CAD):", ", ".join(f"{k} {n}" for k, n in confusion.most_common()))
