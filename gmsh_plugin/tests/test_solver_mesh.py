"""Test (10): a hex mesh a solver can use, in the stock gmsh (batch, through hexblocks-gmsh).
part.geo: after the plugin the saved .msh holds no tetrahedron, the hexahedra in the part's own
volume with its group, the boundary quadrangles on every surface with their groups, sharing the
hexahedra's nodes; the Abaqus .inp's surface sets are faces of its C3D8 elements; a second run
leaves one hex mesh. two_volumes.geo: a box and a peg sharing a disc get one conforming hex mesh,
each volume its own hexahedra and group, the disc the faces their hexahedra share, one node
wherever they meet, and an .inp whose surface sets are quadrangle faces of the hexahedra.
two_volumes_kept.geo (KeepTets = 1 would merge them): refused, gmsh exits non-zero before its Save."""
import os
import re

from hbtest import check, copy_here, run
import gmshapi  # noqa: F401 (imports gmsh after the loader)
import gmsh
from solver_mesh import check_groups, check_solver_mesh, elements as entity_elements, HEX_FACES

src = os.environ["HB_TEST_SRC"]
for f in ("part.msh", "part.inp", "part_rerun.msh", "two_volumes.msh", "two_volumes.inp",
          "two_volumes_kept.msh"):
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


def check_inp_sets(path, groups):
    """The surface groups' element sets of an .inp are quadrangle faces of its C3D8 hexahedra."""
    elements, sets = read_inp(path)
    print("info: %s element types" % path, {t: len(e) for t, e in elements.items()})
    check({"C3D8", "CPS4"} <= set(elements) <= {"C3D8", "CPS4", "T3D2"},
          "%s: hexahedra and quadrangles (lines where curves are in groups) only" % path)
    faces = {frozenset(h[i] for i in f) for h in elements["C3D8"].values() for f in HEX_FACES}
    for group in groups:
        ids = sets.get(group, [])
        quads = [elements["CPS4"].get(i) for i in ids]
        check(ids and all(q is not None and frozenset(q) in faces for q in quads),
              "%s: the %d elements of set '%s' are quadrangle faces of the C3D8 hexahedra"
              % (path, len(ids), group))
    return elements, sets


elements, sets = check_inp_sets("part.inp", ("bottom", "walls"))
check(len(sets.get("solid", [])) == len(elements["C3D8"]), "part.inp: set 'solid' is the hexahedra")

name = copy_here(os.path.join(src, "two_volumes.geo"))
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
check(rc == 0, "two_volumes.geo: gmsh exited with 0 (got %d)" % rc)
check(not [l for l in log.splitlines() if l.startswith("Error")], "two_volumes.geo: no error")
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open("two_volumes.msh")
n = check_solver_mesh("two_volumes.msh", [1, 2], saved=True)
check_groups("two_volumes.msh", {(3, "box"): [1], (3, "peg"): [2], (2, "outer"): None,
                                 (2, "shared"): None})
tags, xyz, _ = gmsh.model.mesh.getNodes()
places = {tuple(round(c, 12) for c in xyz[3 * i:3 * i + 3]) for i in range(len(tags))}
check(len(places) == len(tags), "two_volumes.msh: %d nodes at %d places (none duplicated on the "
      "interface)" % (len(tags), len(places)))
shared = gmsh.model.getEntitiesForPhysicalGroup(2, [t for d, t in gmsh.model.getPhysicalGroups(2)
                                                    if gmsh.model.getPhysicalName(2, t) == "shared"][0])
disc = sum(len(x) for e in shared for ty, x in entity_elements(2, e).items())
outer = sum(len(x) for e in gmsh.model.getEntities(2) if e[1] not in shared
            for ty, x in entity_elements(2, e[1]).items())
check(disc > 0 and outer > 0, "two_volumes.msh: the shared disc holds %d quadrangles, the other "
      "surfaces %d" % (disc, outer))
gmsh.finalize()
elements, sets = check_inp_sets("two_volumes.inp", ("outer", "shared"))
check(len(sets.get("box", [])) + len(sets.get("peg", [])) == len(elements["C3D8"]) == n,
      "two_volumes.inp: sets 'box' and 'peg' share out the %d hexahedra" % n)

name = copy_here(os.path.join(src, "two_volumes_kept.geo"))
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
errors = [l for l in log.splitlines() if l.startswith("Error")]
print("info: errors", errors)
check(rc != 0, "two_volumes_kept.geo: gmsh exited non-zero (%d)" % rc)
check(errors and "the model has 2 volumes with tetrahedra (1, 2)" in errors[0],
      "two_volumes_kept.geo: the error gives the reason")
check(not os.path.exists("two_volumes_kept.msh"), "two_volumes_kept.geo: the script's Save wrote no file")
print("solver mesh test passed")
