#!/usr/bin/env python3
"""The Python module on numpy arrays, against the command-line tool on the same meshes.

  test_python_module.py MODULE_DIR TOOL DATA_DIR WORKDIR

1. read_mesh + partition on the bundled plate give the CLI's labels (16 patches), from an
   int array and from a list of lists; return_report gives the --report dict.
2. curvatures on an icosphere of radius 2: mean 0.5, gaussian 0.25.
3. Bad input raises ValueError with the library's message.
4. The GIL is released: another thread runs while partition() computes.
5. Where Gmsh's Python API is present: the bundled .brep meshed in memory, Gmsh's nodes and
   triangles passed straight to partition(), the patch count equal to the CLI's on that mesh.
6. Where meshio is present: to_meshio() gives a meshio.Mesh with the patches as cell data,
   which meshio writes as .xdmf and reads back; from_meshio() of a hexahedral block gives its
   boundary with the map back to the cells; the plate through meshio partitions as read_mesh's.
Exit 77 (skipped) when the module was not built (no pybind11) or numpy is absent.
"""
import os
import subprocess
import sys
import threading
import time

module_dir, tool, data, work = sys.argv[1:5]
sys.path.insert(0, module_dir)
try:
    import numpy as np
except ImportError:
    print("\n*** SKIPPED: python3-numpy is not installed ***\n")
    sys.exit(77)
try:
    import surface_partitioning as sp
except ImportError as e:
    print("\n*** SKIPPED: the Python module was not built (pybind11 absent?): %s ***\n" % e)
    sys.exit(77)
os.makedirs(work, exist_ok=True)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def cli_labels(mesh_path, name):
    out = os.path.join(work, name + ".labels")
    subprocess.run([tool, "partition", mesh_path, "--labels", out, "--quiet"], check=True)
    return np.loadtxt(out, dtype=np.int64)


# ---- 1. the bundled plate ------------------------------------------------------------------
plate = os.path.join(data, "plate_holes.off")
points, faces = sp.read_mesh(plate)
check(points.dtype == np.float64 and points.shape[1] == 3, "read_mesh: (n, 3) float64 points")
check(faces.ndim == 2 and faces.shape[1] == 3 and np.issubdtype(faces.dtype, np.integer), "read_mesh: (m, 3) int faces")
labels = sp.partition(points, faces)
check(labels.dtype == np.int32 and labels.shape == (len(faces),), "partition: one int32 id per face")
check(len(np.unique(labels)) == 16, "partition: 16 patches on the plate (got %d)" % len(np.unique(labels)))
check(np.array_equal(labels, cli_labels(plate, "plate")), "partition equals the CLI's labels")
check(np.array_equal(sp.partition(points, faces.tolist()), labels), "faces as a list of lists: the same labels")
check(np.array_equal(sp.partition(points, faces.astype(np.int32)), labels)
      and len(sp.partition(points.astype(np.float32), faces)) == len(faces), "float32 points and int32 faces are accepted")
labels_g1 = sp.partition(points, faces, g2="off")
check(len(np.unique(labels_g1)) == 9, "g2='off': the 9 G1 patches")
labels_r, report = sp.partition(points, faces, return_report=True)
check(np.array_equal(labels_r, labels), "return_report: the same labels")
check(isinstance(report, dict) and len(report["patches"]) == 16 and report["g1_patches"] == 9
      and report["input"]["faces"] == len(faces), "return_report: the --report dict (16 patches, 9 G1 patches)")
check(sum(p["faces"] for p in report["patches"]) == len(faces), "report: the patches hold every face")
written = os.path.join(work, "plate_patches.off")
sp.write_partition(written, points, faces, labels)
written_points, written_faces = sp.read_mesh(written)
check(np.allclose(written_points, points) and np.array_equal(written_faces, faces), "write_partition: the mesh reads back")
vtu = os.path.join(work, "plate_patches.vtu")
sp.write_partition(vtu, points, faces, labels)
check(os.path.getsize(vtu) > 0 and not [f for f in os.listdir(work) if f.endswith(".tmp")],
      "write_partition: a .vtu, no temporary file left")
# a mixed mesh: one quad split into two triangles stays a list of lists on read
quad_points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]], float)
mixed = [[0, 1, 2, 3], [1, 4, 2]]
check(len(sp.partition(quad_points, mixed)) == 2, "mixed quads and triangles as a list of lists")
mixed_off = os.path.join(work, "mixed.off")
with open(mixed_off, "w") as f:
    f.write("OFF\n5 2 0\n" + "".join("%g %g %g\n" % tuple(p) for p in quad_points) + "4 0 1 2 3\n3 1 4 2\n")
_, mixed_read = sp.read_mesh(mixed_off)
check(mixed_read == mixed, "read_mesh: a mixed mesh comes back as a list of lists")


# ---- 2. curvatures on an icosphere --------------------------------------------------------
def icosphere(levels, radius):
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    v = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(levels):
        cache, g = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                m = v[a] + v[b]
                v.append(m / np.linalg.norm(m))
                cache[key] = len(v) - 1
            return cache[key]
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            g += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = g
    return radius * np.array(v), np.array(f, dtype=np.int64)


sphere_points, sphere_faces = icosphere(4, 2.0)  # 5120 faces, edges of about 0.08 R
k = sp.curvatures(sphere_points, sphere_faces)
check(k.shape == (len(sphere_points), 5) and k.dtype == np.float64, "curvatures: an (n, 5) float64 array")
# The quadric fit on a sphere this fine is within 1 % (see test_vertex_curvatures.cpp); 2 % here.
check(np.allclose(k[:, 2], 0.5, rtol=0.02), "curvatures: mean 1/R = 0.5 within 2 %% (max error %.4f)" % np.abs(k[:, 2] - 0.5).max())
check(np.allclose(k[:, 3], 0.25, rtol=0.04), "curvatures: gaussian 1/R^2 = 0.25 within 4 %")
check(np.allclose(k[:, 0], k[:, 1], atol=0.02) and np.abs(k[:, 4]).max() < 0.02, "curvatures: umbilic (k1 = k2, k12 = 0)")
check(len(np.unique(sp.partition(sphere_points, sphere_faces))) == 1, "partition: a sphere is one patch")


# ---- 3. bad input -------------------------------------------------------------------------
def raises(call, needle, what):
    try:
        call()
    except ValueError as e:
        check(needle in str(e), "%s: ValueError '%s'" % (what, e))
        return
    except Exception as e:  # noqa: BLE001 - any other exception is a failure here
        check(False, "%s: %s instead of ValueError" % (what, type(e).__name__))
        return
    check(False, what + ": no exception")


tri = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
raises(lambda: sp.partition(tri, [[0, 1, 5]]), "out of range", "an index out of range")
raises(lambda: sp.partition(tri, [[0, 1, -1]]), "partition(): face 0 has vertex index -1 (negative)", "a negative index")
raises(lambda: sp.partition(np.array([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]]), [[0, 1, 2]]), "non-finite", "NaN")
raises(lambda: sp.partition(tri, np.zeros((0, 3), dtype=np.int64)), "no faces", "no faces")
raises(lambda: sp.partition(tri[:, :2], [[0, 1, 2]]), "(n, 3)", "points of the wrong shape")
raises(lambda: sp.partition(tri, np.array([[0.0, 1.0, 2.0]])), "integer", "faces of floats")
raises(lambda: sp.partition(tri, np.array([0, 1, 2])), "(m, 3)", "faces of the wrong shape")
raises(lambda: sp.partition(tri, [[0, 1, "x"]]), "integer", "a face with a string")
raises(lambda: sp.partition(tri, [[0, 1, 2]], g2="sometimes"), "g2", "an unknown g2 mode")
raises(lambda: sp.partition(tri, [[0, 1, 2]], curvature="wobbly"), "curvature", "an unknown curvature type")
raises(lambda: sp.partition(tri, [[0, 1, 2]], estimator="guess"), "estimator", "an unknown estimator")
raises(lambda: sp.partition(tri, [[0, 1, 2]], g1_angle=200), "dihedral_angle_threshold", "an angle above 180")
raises(lambda: sp.partition(tri, [[0, 1, 2]], markers={3: [0.1]}), "G1 patch 3", "markers of a missing G1 patch")
raises(lambda: sp.partition(points, faces, markers={0: [0.2, 0.1]}), "increasing", "markers not increasing")
raises(lambda: sp.read_mesh(os.path.join(work, "missing.off")), "no such file", "read_mesh of a missing file")
unknown_format = os.path.join(work, "plate.xyz")
with open(unknown_format, "w") as f:
    f.write("0 0 0\n")
raises(lambda: sp.read_mesh(unknown_format), "unknown format", "read_mesh of an unknown format")
raises(lambda: sp.curvatures(tri, [[0, 1, 9]]), "out of range", "curvatures: an index out of range")
raises(lambda: sp.write_partition(os.path.join(work, "w.off"), tri, [[0, 1, 2]], [0, 1]), "one id per face",
       "write_partition: labels of the wrong length")
raises(lambda: sp.write_partition(os.path.join(work, "w.xyz"), tri, [[0, 1, 2]], [0]), "unknown output format", "write_partition: an unknown format")

# ---- 4. the GIL is released -------------------------------------------------------------------
big_points, big_faces = icosphere(6, 1.0)  # 81920 faces
span = {}


def worker():
    span["start"] = time.perf_counter()
    sp.partition(big_points, big_faces)
    span["end"] = time.perf_counter()


ticks = []
thread = threading.Thread(target=worker)
thread.start()
while thread.is_alive():
    ticks.append(time.perf_counter())
    time.sleep(0.001)
thread.join()
duration = span["end"] - span["start"]
inside = [t for t in ticks if span["start"] + 0.1 * duration < t < span["end"] - 0.1 * duration]
check(duration > 0.05 and len(inside) >= 3,
      "the GIL is released: the main thread ran %d times during the %.2f s of partition()" % (len(inside), duration))

# ---- 5. Gmsh's arrays straight in ---------------------------------------------------------
try:
    import gmsh
except ImportError:
    gmsh = None
if gmsh is None:
    print("\n*** SKIPPED part 5: python3-gmsh is not installed; Gmsh's arrays are not passed in ***\n")
else:
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(os.path.join(data, "plate_holes.brep"))
    gmsh.option.setNumber("Mesh.MeshSizeMax", 3.0)
    gmsh.model.mesh.generate(2)
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    tri_types, tri_nodes = gmsh.model.mesh.getElementsByType(2)
    msh = os.path.join(work, "plate_surface.msh")
    gmsh.write(msh)
    gmsh.finalize()
    index = np.zeros(int(node_tags.max()) + 1, dtype=np.int64)
    index[node_tags.astype(np.int64)] = np.arange(len(node_tags))
    gmsh_points = coords.reshape(-1, 3)
    gmsh_faces = index[tri_nodes.astype(np.int64)].reshape(-1, 3)
    gmsh_labels = sp.partition(gmsh_points, gmsh_faces)
    cli = cli_labels(msh, "plate_surface")
    check(len(np.unique(gmsh_labels)) == len(np.unique(cli)),
          "Gmsh's arrays: %d patches, the CLI on Gmsh's .msh: %d" % (len(np.unique(gmsh_labels)), len(np.unique(cli))))

# ---- 6. meshio ----------------------------------------------------------------------------
try:
    import meshio
except ImportError:
    meshio = None
if meshio is None:
    print("\n*** SKIPPED part 6: python3-meshio is not installed; from_meshio and to_meshio are not checked ***\n")
else:
    m = sp.to_meshio(points, faces, labels)
    check(isinstance(m, meshio.Mesh) and m.cells[0].type == "triangle" and len(m.cells[0].data) == len(faces),
          "to_meshio: one block of %d triangles" % len(faces))
    check(np.array_equal(m.cell_data["patch"][0], labels), "to_meshio: the patches as cell data 'patch'")
    xdmf = os.path.join(work, "plate_patches.xdmf")
    meshio.write(xdmf, m, data_format="XML")
    back = meshio.read(xdmf)
    p2, f2, cells, point_index = sp.from_meshio(back)
    check(len(f2) == len(faces) and np.array_equal(cells[:, 0], np.zeros(len(faces))) and np.array_equal(cells[:, 1], np.arange(len(faces)))
          and np.all(cells[:, 2] == -1), "from_meshio on the .xdmf: the triangles, each mapped to its cell")
    check(np.array_equal(sp.partition(p2, f2), labels), "the plate through meshio's .xdmf partitions as read_mesh's")
    check(np.array_equal(back.cell_data["patch"][0], labels), "meshio reads the patches back from the .xdmf")
    # a block of 2 x 1 x 1 hexahedra and a line that is skipped
    grid = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1, 2)], float)
    n = lambda x, y, z: x + 3 * y + 6 * z
    hexes = [[n(i, 0, 0), n(i + 1, 0, 0), n(i + 1, 1, 0), n(i, 1, 0), n(i, 0, 1), n(i + 1, 0, 1), n(i + 1, 1, 1), n(i, 1, 1)]
             for i in (0, 1)]
    block = meshio.Mesh(grid, [("line", np.array([[0, 1]])), ("hexahedron", np.array(hexes))])
    bp, bf, bc, bi = sp.from_meshio(block)
    check(len(bf) == 10 and np.all(bc[:, 0] == 1) and set(bc[:, 1]) == {0, 1} and set(bc[:, 2]) <= set(range(6)),
          "from_meshio of two hexahedra: 10 boundary quads, each with its cell block, cell and local face")
    check(np.allclose(bp, grid[bi]), "from_meshio: point_index maps the surface's points to mesh.points")
    try:
        sp.from_meshio(meshio.Mesh(grid, [("triangle", np.array([[0, 1, 99]]))]))
        check(False, "from_meshio: a bad point index raises ValueError")
    except ValueError as e:
        check("point index 99" in str(e), "from_meshio: a bad point index raises ValueError (%s)" % e)

if failures:
    print("\n%d check(s) failed" % len(failures))
    sys.exit(1)
print("\nall checks passed")
