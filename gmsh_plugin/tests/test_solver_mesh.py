"""Test (10): a hex mesh a solver can use, in the stock gmsh (batch, through hexblocks-gmsh).
part.geo: after the plugin the saved .msh holds no tetrahedron, the hexahedra in the part's own
volume with its group, the boundary quadrangles on every surface with their groups, sharing the
hexahedra's nodes; the Abaqus .inp's surface sets are faces of its C3D8 elements; a second run
leaves one hex mesh. two_volumes.geo: the refused model makes gmsh exit non-zero before its Save."""
import os
import re

from hbtest import check, copy_here, run
import gmshapi  # noqa: F401 (imports gmsh after the loader)
import gmsh
from solver_mesh import check_groups, check_solver_mesh, HEX_FACES

src = os.environ["HB_TEST_SRC"]
for f in ("part.msh", "part.inp", "part_rerun.msh", "two_volumes.msh"):
    if os.path.exists(f):
        os.remove(f)

name = copy_here(os.path.join(src, "part.geo"))
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
check(rc == 0, "part.geo: gmsh exited with 0 (got %d)" % rc)
check(not [l for l in log.splitlines() if l.startswith("Error")], "part.geo: no error")
counts = [int(x) for x in re.findall(r"HexBlocks:   hexahedra: (\d+)", log)]
check(len(counts) == 2 and counts[0] != counts[1], "two runs with different hex counts %s" % counts)

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
GROUPS = {(3, "solid"): [1], (2, "bottom"): None, (2, "walls"): None}
gmsh.open("part.msh")
n = check_solver_mesh("part.msh", [1], saved=True)
check(n == counts[0], "part.msh: the first run's %d hexahedra (%d)" % (counts[0], n))
check_groups("part.msh", GROUPS)
surfaces = len(gmsh.model.getEntities(2))
gmsh.clear()
gmsh.open("part_rerun.msh")
n = check_solver_mesh("part_rerun.msh", [1], saved=True)
check(n == counts[1], "part_rerun.msh: only the second run's %d hexahedra (%d)" % (counts[1], n))
check_groups("part_rerun.msh", GROUPS)
gmsh.finalize()


def read_inp(path):
    """Elements per type {type: {id: nodes}} and element sets {name: [ids]} of an Abaqus file."""
    elements, sets, cur, kind = {}, {}, None, None
    for line in open(path):
        line = line.strip()
        if line.startswith("*"):
            m = re.match(r"\*ELEMENT, type=(\w+)", line)
            s = re.match(r"\*ELSET,ELSET=(\w+)", line)
            kind, cur = (("e", m.group(1)) if m else ("s", s.group(1)) if s else (None, None))
            if kind == "e":
                elements.setdefault(cur, {})
            elif kind == "s":
                sets[cur] = []
            continue
        if kind is None:
            continue
        vals = [int(x) for x in line.split(",") if x.strip()]
        if kind == "e":
            elements[cur][vals[0]] = vals[1:]
        elif kind == "s":
            sets[cur] += vals
    return elements, sets


elements, sets = read_inp("part.inp")
print("info: part.inp element types", {t: len(e) for t, e in elements.items()})
check({"C3D8", "CPS4"} <= set(elements) <= {"C3D8", "CPS4", "T3D2"},
      "part.inp: hexahedra and quadrangles (lines where curves are in groups) only")
faces = {frozenset(h[i] for i in f) for h in elements["C3D8"].values() for f in HEX_FACES}
for group in ("bottom", "walls"):
    ids = sets.get(group, [])
    quads = [elements["CPS4"].get(i) for i in ids]
    check(ids and all(q is not None and frozenset(q) in faces for q in quads),
          "part.inp: the %d elements of set '%s' are quadrangle faces of the C3D8 hexahedra"
          % (len(ids), group))
check(len(sets.get("solid", [])) == len(elements["C3D8"]), "part.inp: set 'solid' is the hexahedra")

name = copy_here(os.path.join(src, "two_volumes.geo"))
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
errors = [l for l in log.splitlines() if l.startswith("Error")]
print("info: errors", errors)
check(rc != 0, "two_volumes.geo: gmsh exited non-zero (%d)" % rc)
check(errors and "the model has 2 volumes with tetrahedra (1, 2)" in errors[0],
      "two_volumes.geo: the error gives the reason")
check(not os.path.exists("two_volumes.msh"), "two_volumes.geo: the script's Save wrote no file")
print("solver mesh test passed")
