#!/usr/bin/env python3
"""Partitions a mesh from Python and writes the patches as a .vtu (open it in ParaView), or
shows them with matplotlib when it is installed and --show is given.

  PYTHONPATH=build/python python3 examples/python/partition_mesh.py [MESH] [OUTPUT.vtu] [--show]

MESH defaults to the bundled plate (examples/data/plate_holes.off).
"""
import os
import sys

import numpy as np
import surface_partitioning as sp

here = os.path.dirname(os.path.abspath(__file__))
args = [a for a in sys.argv[1:] if a != "--show"]
mesh = args[0] if args else os.path.join(here, "..", "data", "plate_holes.off")
output = args[1] if len(args) > 1 else "plate_holes_patches.vtu"

points, faces = sp.read_mesh(mesh)
labels, report = sp.partition(points, faces, return_report=True)
print("%s: %d faces, %d G1 patches, %d patches" % (mesh, len(labels), report["g1_patches"], len(report["patches"])))
for patch in report["patches"]:
    print("  patch %3d: %6d faces, area %10.2f, %s" % (patch["id"], patch["faces"], patch["area"], patch["surface"]["type"]))
sp.write_partition(output, points, faces, labels)
print("wrote", output)

if "--show" in sys.argv:
    try:
        import matplotlib.pyplot as plt
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    except ImportError:
        sys.exit("--show needs matplotlib (apt-get install python3-matplotlib)")
    polygons = [points[np.asarray(f)] for f in faces]
    colors = plt.get_cmap("tab20")(np.asarray(labels) % 20)
    ax = plt.figure().add_subplot(projection="3d")
    ax.add_collection3d(Poly3DCollection(polygons, facecolors=colors, linewidths=0))
    ax.auto_scale_xyz(points[:, 0], points[:, 1], points[:, 2])
    plt.show()
