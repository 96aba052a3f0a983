"""Runs hexes.geo through hexblocks-gmsh and checks the saved hexes with the Gmsh API:
their number, positive volumes (scaled Jacobian > 0), the part's own physical group holding only hexes
(the tetrahedra replaced), and a hex volume equal to the part's."""
import os
import sys

from hbtest import check, copy_here, run
import gmshapi  # noqa: F401 (imports gmsh after the loader)
import gmsh

name = copy_here(sys.argv[1])
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
check(rc == 0, "gmsh exited with 0 (got %d)" % rc)
check("Done running Plugin(HexBlocks)" in log, "the plugin ran to its end")
check(not [l for l in log.splitlines() if l.startswith("Error")], "no error message")

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open("hexes.msh")
tags, coords, _ = gmsh.model.mesh.getNodes()
xyz = {int(t): coords[3 * i:3 * i + 3] for i, t in enumerate(tags)}
hexes, tets = [], []  # node lists
for dim, tag in gmsh.model.getEntities(3):
    types, _, nodes = gmsh.model.mesh.getElements(dim, tag)
    for t, ns in zip(types, nodes):
        n = 8 if t == 5 else 4
        (hexes if t == 5 else tets if t == 4 else []).extend(
            [[xyz[int(v)] for v in ns[k:k + n]] for k in range(0, len(ns), n)])
print("info: %d hexes, %d tets in hexes.msh" % (len(hexes), len(tets)))
check(len(hexes) > 100, "the saved file holds the hexes (%d)" % len(hexes))


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def det(a, b, c):
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]))


def unit(v):
    n = (v[0] ** 2 + v[1] ** 2 + v[2] ** 2) ** 0.5
    return [x / n for x in v] if n > 0 else v


# Verdict's hex scaled Jacobian, written here independently of the engine: the minimum over the
# 8 corners of the determinant of the three normalised edge vectors (Gmsh = Verdict node order).
NEIGHBOURS = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]


def scaled_jacobian(h):
    return min(det(*[unit(sub(h[j], h[i])) for j in NEIGHBOURS[i]]) for i in range(8))


def hex_volume(h):
    split = [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]
    return sum(det(sub(h[b], h[a]), sub(h[c], h[a]), sub(h[d], h[a])) / 6 for a, b, c, d in split)


sj = [scaled_jacobian(h) for h in hexes]
print("info: scaled Jacobian min %.3f mean %.3f" % (min(sj), sum(sj) / len(sj)))
check(min(sj) > 0, "every hex has a positive volume (min scaled Jacobian %.3f)" % min(sj))
groups = [(d, t, gmsh.model.getPhysicalName(d, t)) for d, t in gmsh.model.getPhysicalGroups(3)]
hex_groups = [g for g in groups if g[2] == "solid"]
check(len(groups) == 1 and len(hex_groups) == 1, "the model's one physical volume 'solid' (%s)" % groups)
for ent in gmsh.model.getEntitiesForPhysicalGroup(3, hex_groups[0][1]):
    types, _, _ = gmsh.model.mesh.getElements(3, ent)
    check(list(types) == [5], "the 'solid' group holds hexahedra only (%s)" % list(types))
check(not tets, "the tetrahedra were replaced (KeepTets = 0)")
vh = sum(hex_volume(h) for h in hexes)
vt = 0.5 - 0.125  # hexes.geo: the 1 x 1 x 0.5 box less a 0.5 x 0.5 x 0.5 corner
print("info: hex volume %.6f, the part's volume %.6f" % (vh, vt))
check(abs(vh - vt) < 0.01 * vt, "hex volume within 1% of the part's volume")
gmsh.finalize()
print("ok")
