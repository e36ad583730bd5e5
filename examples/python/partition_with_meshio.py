#!/usr/bin/env python3
"""Partitions a mesh in any format meshio reads (.med, .xdmf, .cgns, .exo, ...) and writes the
patches in any format meshio writes, with the patch id as cell data.

  PYTHONPATH=build/python python3 examples/python/partition_with_meshio.py [MESH] [OUTPUT]

Without MESH (or with ""), the bundled plate is first written as an .xdmf file through meshio, then read
back from it. OUTPUT defaults to plate_patches.xdmf. Needs meshio (Debian: python3-meshio).
"""
import os
import sys
import tempfile

try:
    import meshio
except ImportError:
    print("*** SKIPPED: this example needs meshio (apt-get install python3-meshio) ***", file=sys.stderr)
    sys.exit(77)  # ctest's skip code
import surface_partitioning as sp

here = os.path.dirname(os.path.abspath(__file__))
if len(sys.argv) > 1 and sys.argv[1]:
    mesh_path = sys.argv[1]
else:
    points, faces = sp.read_mesh(os.path.join(here, "..", "data", "plate_holes.off"))
    mesh_path = os.path.join(tempfile.mkdtemp(), "plate_holes.xdmf")
    meshio.write(mesh_path, meshio.Mesh(points, [("triangle", faces)]), data_format="XML")
output = sys.argv[2] if len(sys.argv) > 2 else "plate_patches.xdmf"

mesh = meshio.read(mesh_path)
# the surface cells, or the boundary of the volume cells, with each face's cell
points, faces, cells, point_index = sp.from_meshio(mesh)
labels = sp.partition(points, faces)
print("%s: %d faces, %d patches" % (mesh_path, len(faces), len(set(labels.tolist()))))
out = sp.to_meshio(points, faces, labels)
if output.endswith(".xdmf"):
    meshio.write(output, out, data_format="XML")  # no HDF5 needed
else:
    meshio.write(output, out)
print("wrote", output)
