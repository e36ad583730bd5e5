#!/usr/bin/python3
"""Our finite element outputs, checked by the real clients: Gmsh (python3-gmsh), VTK
(python3-vtk9), CalculiX (calculix-ccx) and meshio (python3-meshio).

  test_fe_clients.py TOOL BREP WORKDIR

1. Gmsh meshes the CAD part BREP into tetrahedra (.msh 4.1 ASCII and binary, 2.2, .inp, .vtk)
   and, separately, into its surface triangles; each triangle knows its CAD face.
2. Our tool partitions every form. The boundary of the tetrahedra must partition exactly like
   the surface mesh, and the surface mesh must match the CAD faces (Rand index >= 0.99 and the
   same number of patches: the part is meshed finely enough for every face to be resolved).
3. Gmsh opens our .msh and finds one physical group patch_<id> per patch, with its face count.
4. VTK opens our .vtu and finds the patch, g1_patch and curvature arrays; VTK's own .vtu and
   legacy .vtk (version 5.1, binary) files of the result read back with the same labels.
5. CalculiX solves a static model of the tetrahedral part: our largest patch fixed, our second
   largest loaded by a pressure *DLOAD on our *SURFACE; the run must finish with non-zero
   displacements on the loaded patch.
6. Nastran and LS-DYNA: the tetrahedral part and the surface mesh go through our .bdf and .k
   and come back with the patches of the .msh path, label for label. meshio reads our .bdf
   (the same nodes and elements, the patch as the property id) and we read the .bdf meshio
   writes of the tetrahedra (the same patches).
A client that is not installed is skipped with a loud message (exit 77 if all are missing).
"""
import os
import shutil
import subprocess
import sys

tool, brep, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
failures = []
skipped = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args):
    r = subprocess.run([tool, "partition", *args], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
    check(r.returncode == 0, "surface_partitioning " + " ".join(os.path.basename(a) for a in args))
    return r


def read_labels(path):
    with open(path) as f:
        return [int(x) for x in f.read().split()]


def rand_index(a, b):
    from collections import Counter
    n = len(a)
    pairs = lambda c: sum(v * (v - 1) // 2 for v in c.values())
    same_a, same_b, same_ab = pairs(Counter(a)), pairs(Counter(b)), pairs(Counter(zip(a, b)))
    total = n * (n - 1) // 2
    return (total - same_a - same_b + 2 * same_ab) / total


def W(name):
    return os.path.join(work, name)


try:
    import gmsh
except ImportError:
    gmsh = None
try:
    import vtk
except ImportError:
    vtk = None
ccx = shutil.which("ccx")
try:
    import meshio
except ImportError:
    meshio = None

if gmsh is None:
    print("\n*** SKIPPED: python3-gmsh is not installed; no Gmsh check and no tetrahedral part ***\n")
    skipped.append("gmsh")
    sys.exit(77)

# ---- 1. Gmsh meshes the CAD part ------------------------------------------------------------
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(brep)
gmsh.option.setNumber("Mesh.MeshSizeMax", 3.0)
gmsh.model.mesh.generate(2)
# the surface mesh alone, and each triangle's CAD face
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
gmsh.write(W("part_surface.msh"))
surface_faces = {}
cad_face = []
for dim, tag in gmsh.model.getEntities(2):
    types, elements, nodes = gmsh.model.mesh.getElements(dim, tag)
    for t, el, nd in zip(types, elements, nodes):
        for i in range(len(el)):
            cad_face.append(tag)
number_of_cad_faces = len(gmsh.model.getEntities(2))
gmsh.model.mesh.generate(3)
gmsh.write(W("part_tet.msh"))
gmsh.option.setNumber("Mesh.Binary", 1)
gmsh.write(W("part_tet_binary.msh"))
gmsh.option.setNumber("Mesh.Binary", 0)
gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
gmsh.write(W("part_tet_v22.msh"))
gmsh.write(W("part_tet.inp"))
gmsh.write(W("part_tet.vtk"))
node_tags, coords, _ = gmsh.model.mesh.getNodes()
position = {int(t): (round(coords[3 * i], 9), round(coords[3 * i + 1], 9), round(coords[3 * i + 2], 9)) for i, t in enumerate(node_tags)}
gmsh.finalize()

# ---- 2. our partitions of every form ------------------------------------------------------
run(W("part_surface.msh"), "--labels", W("surface.labels"), "--quiet")
surface_labels = read_labels(W("surface.labels"))
check(len(surface_labels) == len(cad_face), "one label per surface triangle")
ri = rand_index(surface_labels, cad_face)
check(ri >= 0.99 and len(set(surface_labels)) == number_of_cad_faces,
      f"surface mesh vs CAD faces: Rand index {ri:.4f}, {len(set(surface_labels))} patches ({number_of_cad_faces} CAD faces)")

# the tetrahedra's boundary, matched to the surface triangles by their node positions
def face_keys(msh_path):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(msh_path)
    keys = []
    for dim, tag in gmsh.model.getEntities(2):
        types, elements, nodes = gmsh.model.mesh.getElements(dim, tag)
        for t, el, nd in zip(types, elements, nodes):
            k = len(nd) // len(el)
            keys += [tuple(sorted(int(x) for x in nd[i * k:(i + 1) * k])) for i in range(len(el))]
    gmsh.finalize()
    return keys

surface_keys = face_keys(W("part_surface.msh"))
label_of_key = dict(zip(surface_keys, surface_labels))
for name in ["part_tet.msh", "part_tet_binary.msh", "part_tet_v22.msh", "part_tet.inp", "part_tet.vtk"]:
    out = W(name + ".partition.msh")
    run(W(name), "-o", out, "--labels", W(name + ".labels"), "--quiet")
    labels = read_labels(W(name + ".labels"))
    keys = face_keys(out) if name.endswith(".msh") else None
    if keys is not None:
        # our .msh keeps Gmsh's node tags: the boundary faces are the surface mesh's triangles
        gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0); gmsh.open(out)
        ours = {}
        for dim, tag in gmsh.model.getPhysicalGroups():
            pid = int(gmsh.model.getPhysicalName(dim, tag).split("_")[1])
            for e in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                types, elements, nodes = gmsh.model.mesh.getElements(dim, e)
                for t, el, nd in zip(types, elements, nodes):
                    k = len(nd) // len(el)
                    for i in range(len(el)):
                        ours[tuple(sorted(int(x) for x in nd[i * k:(i + 1) * k]))] = pid
        gmsh.finalize()
        common = [k for k in surface_keys if k in ours]
        check(len(common) == len(surface_keys) == len(ours), f"{name}: boundary faces = surface triangles ({len(ours)} / {len(surface_keys)})")
        a = [label_of_key[k] for k in common]
        b = [ours[k] for k in common]
        check(len(common) > 0 and rand_index(a, b) == 1.0 and len(set(a)) == len(set(b)),
              f"{name}: partitions exactly like the surface mesh ({len(set(b))} patches)")
    check(len(labels) == len(surface_labels) and len(set(labels)) == len(set(surface_labels)),
          f"{name}: {len(labels)} boundary faces, {len(set(labels))} patches")

# ---- 3. Gmsh opens our .msh: one physical group per patch -------------------------------------
run(W("part_surface.msh"), "-o", W("ours.msh"), "--quiet")
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(W("ours.msh"))
groups = gmsh.model.getPhysicalGroups(2)
counts = {}
for dim, tag in groups:
    name = gmsh.model.getPhysicalName(dim, tag)
    counts[name] = sum(len(gmsh.model.mesh.getElements(dim, e)[1][0]) for e in gmsh.model.getEntitiesForPhysicalGroup(dim, tag))
gmsh.finalize()
from collections import Counter
expected = {f"patch_{p}": n for p, n in Counter(surface_labels).items()}
check(counts == expected, f"Gmsh reads {len(counts)} physical groups patch_<id> with the right element counts")

# ---- 4. VTK opens our .vtu ------------------------------------------------------------------
if vtk is None:
    print("\n*** SKIPPED: python3-vtk9 is not installed; our .vtu is not checked by VTK ***\n")
    skipped.append("vtk")
else:
    run(W("part_tet.msh"), "-o", W("ours.vtu"), "--labels", W("vtu.labels"), "--quiet")
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(W("ours.vtu"))
    r.Update()
    grid = r.GetOutput()
    cd, pd = grid.GetCellData(), grid.GetPointData()
    check(grid.GetNumberOfCells() == len(surface_labels), f"VTK reads {grid.GetNumberOfCells()} cells")
    check(all(cd.GetArray(n) is not None for n in ["patch", "g1_patch", "mean_curvature"]), "VTK finds cell arrays patch, g1_patch, mean_curvature")
    check(all(pd.GetArray(n) is not None for n in ["k1", "k2", "mean_curvature", "gaussian_curvature"]), "VTK finds point arrays k1, k2, mean, gaussian")
    patch = [int(cd.GetArray("patch").GetValue(i)) for i in range(grid.GetNumberOfCells())]
    check(patch == read_labels(W("vtu.labels")), "VTK's patch array equals our labels")
    # VTK writes the result back: appended zlib .vtu, ASCII .vtu, binary legacy .vtk 5.1
    for name, writer, setup in [
            ("vtk_appended.vtu", vtk.vtkXMLUnstructuredGridWriter(), lambda w: None),
            ("vtk_ascii.vtu", vtk.vtkXMLUnstructuredGridWriter(), lambda w: w.SetDataModeToAscii()),
            ("vtk_binary64.vtu", vtk.vtkXMLUnstructuredGridWriter(), lambda w: (w.SetDataModeToBinary(), w.SetHeaderTypeToUInt64(), w.SetCompressorTypeToNone())),
            ("vtk_legacy_binary.vtk", vtk.vtkUnstructuredGridWriter(), lambda w: w.SetFileTypeToBinary()),
            ("vtk_legacy_ascii.vtk", vtk.vtkUnstructuredGridWriter(), lambda w: w.SetFileTypeToASCII())]:
        writer.SetFileName(W(name))
        writer.SetInputData(grid)
        setup(writer)
        writer.Write()
        run(W(name), "--labels", W(name + ".labels"), "--quiet")
        again = read_labels(W(name + ".labels"))
        check(len(again) == len(patch) and rand_index(again, patch) == 1.0, f"VTK's {name} partitions the same")

# ---- 5. CalculiX solves with our patches --------------------------------------------------------
if ccx is None:
    print("\n*** SKIPPED: calculix-ccx is not installed; our .inp is not checked by CalculiX ***\n")
    skipped.append("ccx")
else:
    run(W("part_tet.msh"), "-o", W("patches.inp"), "--labels", W("inp.labels"), "--quiet")
    sizes = Counter(read_labels(W("inp.labels"))).most_common()
    fixed, loaded = sizes[0][0], sizes[1][0]
    with open(W("deck.inp"), "w") as f:
        f.write(f"""*INCLUDE, INPUT=patches.inp
*MATERIAL, NAME=STEEL
*ELASTIC
210000., 0.3
*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL
*STEP
*STATIC
*BOUNDARY
PATCH_{fixed}, 1, 3, 0.
*DLOAD
PATCH_{loaded}, P, 10.
*NODE PRINT, NSET=PATCH_{loaded}
U
*END STEP
""")
    r = subprocess.run([ccx, "deck"], cwd=work, capture_output=True, text=True)
    check(r.returncode == 0 and "ERROR" not in r.stdout, "CalculiX solves the deck with our *SURFACE and *NSET")
    values = []
    if os.path.exists(W("deck.dat")):
        for line in open(W("deck.dat")):
            parts = line.split()
            if len(parts) == 4 and parts[0].isdigit():
                values.append([float(x) for x in parts[1:]])
    moving = sum(1 for v in values if max(abs(x) for x in v) > 1e-9)
    check(len(values) > 0 and moving > 0.9 * len(values),
          f"CalculiX reports displacements on the loaded patch PATCH_{loaded}: {moving} of {len(values)} nodes move")

# ---- 6. Nastran and LS-DYNA, and meshio's Nastran ------------------------------------------------
tet_labels = read_labels(W("part_tet.msh.labels"))
for model, reference in [("part_tet.msh", tet_labels), ("part_surface.msh", surface_labels)]:
    for ext in [".bdf", ".k"]:
        out = W(model + ".patches" + ext)
        run(W(model), "-o", out, "--quiet")
        run(out, "--labels", out + ".labels", "--quiet")
        check(read_labels(out + ".labels") == reference,
              f"{model} through our {ext}: the same {len(set(reference))} patches, label for label")
if meshio is None:
    print("\n*** SKIPPED: python3-meshio is not installed; our .bdf is not checked by meshio ***\n")
    skipped.append("meshio")
else:
    shells = meshio.read(W("part_surface.msh.patches.bdf"), file_format="nastran")
    gm = meshio.read(W("part_surface.msh"))
    triangles = sum(len(c.data) for c in shells.cells if c.type == "triangle")
    refs = [int(x) for c, r in zip(shells.cells, shells.cell_data["nastran:ref"]) if c.type == "triangle" for x in r]
    check(len(shells.points) == len(gm.points) and triangles == len(surface_labels),
          f"meshio reads our shell .bdf: {len(shells.points)} nodes, {triangles} triangles")
    check(refs == [l + 1 for l in surface_labels], "meshio reads our shell .bdf: the property id of each element is its patch + 1")
    solids = meshio.read(W("part_tet.msh.patches.bdf"), file_format="nastran")
    tets = sum(len(c.data) for c in solids.cells if c.type == "tetra")
    check(tets == sum(len(c.data) for c in meshio.read(W("part_tet.msh")).cells if c.type == "tetra") and tets > 0,
          f"meshio reads our solid .bdf: {tets} tetrahedra")
    # meshio writes the tetrahedra as Nastran; we read its file
    tet_only = meshio.Mesh(solids.points, [(c.type, c.data) for c in solids.cells if c.type == "tetra"])
    meshio.write(W("meshio_tet.bdf"), tet_only, file_format="nastran")
    run(W("meshio_tet.bdf"), "--labels", W("meshio_tet.labels"), "--quiet")
    again = read_labels(W("meshio_tet.labels"))
    check(len(again) == len(tet_labels) and rand_index(again, tet_labels) == 1.0,
          f"meshio's .bdf of the tetrahedra partitions as ours ({len(set(again))} patches)")

if skipped:
    print("\n*** SKIPPED clients: " + ", ".join(skipped) + " ***\n")
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all client checks passed")
