"""Test (11): the solver mesh through the Python API. The plugin's result in the model itself
(hexahedra in the part's volume and groups, quadrangles on every surface), a second run replacing
the first, a box with a hole, KeepTets = 1 run twice, Mesh.ElementOrder = 2 giving 27-node
hexahedra, and a two-volume model refused with KeepTets = 1 (its hexahedra would merge into one
volume): the exception, the reason read back with the gmsh.logger recipe of README.md, the model
unchanged; then the same model converted, each volume getting its hexahedra."""
from gmshapi import gmsh, run_plugin, snapshot
from hbtest import check
from solver_mesh import check_groups, check_solver_mesh


def part(order=1):
    gmsh.model.add("part%d" % order)
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 1, 1, 0.5, 1)
    occ.addBox(0.5, 0.5, -1, 1, 1, 3, 2)
    occ.cut([(3, 1)], [(3, 2)])
    occ.synchronize()
    gmsh.model.addPhysicalGroup(3, [1], 1)
    gmsh.model.setPhysicalName(3, 1, "solid")
    bottom = [t for d, t in gmsh.model.getEntitiesInBoundingBox(-0.1, -0.1, -0.1, 1.1, 1.1, 0.01, 2)]
    walls = [t for d, t in gmsh.model.getEntities(2) if t not in bottom]
    gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, bottom), "bottom")
    gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, walls), "walls")
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.12 if order == 1 else 0.2)
    gmsh.option.setNumber("Mesh.ElementOrder", order)
    gmsh.model.mesh.generate(3)


GROUPS = {(3, "solid"): [1], (2, "bottom"): None, (2, "walls"): None}
gmsh.initialize()
part()
ok, log = run_plugin(NumThreads=2)
check(ok, "the plugin ran with its defaults")
n1 = check_solver_mesh("API", [1])
check_groups("API", GROUPS)
nviews = len(gmsh.view.getTags())
check(nviews >= 4, "frame and block views (%d)" % nviews)
ok, log = run_plugin(HexSize=0.2)
n2 = check_solver_mesh("API, second run", [1])
check(ok and n2 != n1, "the second run replaced the first (%d -> %d hexahedra)" % (n1, n2))
check_groups("API, second run", GROUPS)
check(len(gmsh.view.getTags()) == nviews, "the second run's views replaced the first's (%d)"
      % len(gmsh.view.getTags()))
check(all(gmsh.option.getNumber("View[%d].Visible" % i) == 0 for i in range(nviews)),
      "the views are hidden: the mesh shows first")

gmsh.plugin.setNumber("HexBlocks", "HexSize", 0)
# A box with a hole (a curved surface, curves closed on themselves): the hole's group too.
gmsh.model.add("hole")
gmsh.model.occ.addBox(0, 0, 0, 2, 2, 0.5, 1)
gmsh.model.occ.addCylinder(1, 1, -1, 0, 0, 3, 0.4, 2)
gmsh.model.occ.cut([(3, 1)], [(3, 2)])
gmsh.model.occ.synchronize()
hole = [t for _, t in gmsh.model.getEntitiesInBoundingBox(0.5, 0.5, -0.1, 1.5, 1.5, 0.6, 2)]
gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, [1]), "solid")
gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, hole), "hole")
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.1)
gmsh.model.mesh.generate(3)
ok, log = run_plugin()
check(ok, "box with a hole: the plugin ran")
check_solver_mesh("box with a hole", [1])
check_groups("box with a hole", {(3, "solid"): [1], (2, "hole"): hole})
# Re-meshing from 1D after the plugin starts again from the CAD (the hex mesh's nodes are owned
# as Gmsh's own meshers own theirs): tetrahedra again, and the plugin runs on them.
gmsh.model.mesh.generate(1)
gmsh.model.mesh.generate(3)
check(list(gmsh.model.mesh.getElements(3, 1)[0]) == [4], "box with a hole: Mesh 1 + Mesh 3 after the plugin: tets")
ok, log = run_plugin()
check(ok and list(gmsh.model.mesh.getElements(3, 1)[0]) == [5], "box with a hole: the plugin again on the new tets")

# A cylinder: the hex mesh has no node at the points where its circles start and end (on the
# seam) until the plugin moves the circles' nearest nodes there; then Mesh 2 on the hexahedra's 1D
# mesh is one Gmsh error about the seam's surface (no crash), and Mesh 1 + Mesh 3 re-mesh it.
gmsh.model.add("cylinder")
gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, 1, 0.5)
gmsh.model.occ.synchronize()
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.15)
gmsh.model.mesh.generate(3)
ok, log = run_plugin()
check(ok and "2 of 2 points without a hex node got the nearest node of their curves" in log,
      "cylinder: the circles' points got a hex node")
check_solver_mesh("cylinder", [1])
# (Gmsh 4.8.4 throws that error from where the API cannot catch it: not as an exception.)
gmsh.option.setNumber("General.AbortOnError", 0)
gmsh.logger.start()
gmsh.model.mesh.generate(2)
errors = [l for l in gmsh.logger.get() if l.startswith("Error")]
gmsh.logger.stop()
gmsh.option.setNumber("General.AbortOnError", 2)
print("info: Mesh 2 after the plugin:", errors)
check(errors and all("periodic surface 1" in e for e in errors),
      "cylinder: Mesh 2 after the plugin ends with Gmsh's error on the seam's surface, no crash")
gmsh.model.mesh.generate(1)
gmsh.model.mesh.generate(3)
check(list(gmsh.model.mesh.getElements(3, 1)[0]) == [4], "cylinder: Mesh 2, then Mesh 1 + Mesh 3: tets again")

part(order=2)
ok, log = run_plugin()
check(ok and "raising the hexahedral mesh to order 2" in log, "Mesh.ElementOrder = 2: the run raised the order")
check_solver_mesh("API, order 2", [1], order=2)

# KeepTets = 1 twice: one hex volume beside the tets, one named group "HexBlocks".
part()
for k in range(2):
    ok, log = run_plugin(KeepTets=1, HexSize=0.2 if k else 0)
    check(ok, "KeepTets = 1, run %d" % (k + 1))
vols = [t for _, t in gmsh.model.getEntities(3)]
groups = [(t, gmsh.model.getPhysicalName(3, t)) for _, t in gmsh.model.getPhysicalGroups(3)]
print("info: volumes %s, groups %s" % (vols, groups))
check(vols == [1, 2] and list(gmsh.model.mesh.getElements(3, 2)[0]) == [5]
      and list(gmsh.model.mesh.getElements(3, 1)[0]) == [4],
      "KeepTets = 1 twice: the tets kept in volume 1, one hex volume 2 beside them")
check(sorted(n for _, n in groups) == ["HexBlocks", "solid"], "one named group 'HexBlocks' (%s)" % groups)
gmsh.plugin.setNumber("HexBlocks", "KeepTets", 0)
gmsh.plugin.setNumber("HexBlocks", "HexSize", 0)

# Two volumes sharing a surface with KeepTets = 1: refused, the reason in the log, the model
# unchanged.
gmsh.model.add("two")
gmsh.option.setNumber("Mesh.ElementOrder", 1)
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.addBox(1, 0, 0, 1, 1, 1)
gmsh.model.occ.fragment([(3, 1)], [(3, 2)])
gmsh.model.occ.synchronize()
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.3)
gmsh.model.mesh.generate(3)
before = snapshot()
gmsh.plugin.setNumber("HexBlocks", "KeepTets", 1)
# The README's recipe: gmsh.plugin.run raises "Unknown plugin or plugin action"; the reason is
# the plugin's error, read from the logger.
gmsh.logger.start()
try:
    gmsh.plugin.run("HexBlocks")
    raised = None
except Exception as e:
    raised = str(e)
reason = [l for l in gmsh.logger.get() if l.startswith("Error: Plugin(HexBlocks)")]
gmsh.logger.stop()
print("info: exception %r, reason %s" % (raised, reason))
check(raised is not None, "two volumes: gmsh.plugin.run raised")
check(len(reason) == 1 and "2 volumes with tetrahedra" in reason[0] and "VolumeTag" in reason[0],
      "two volumes: the logger holds the reason and what to try")
check(snapshot() == before, "two volumes: the model is unchanged")
gmsh.plugin.setNumber("HexBlocks", "KeepTets", 0)
ok, log = run_plugin(VolumeTag=1)
check(not ok and "also bounds volume 2" in log and snapshot() == before,
      "VolumeTag = 1 of two volumes sharing a surface: refused, the model unchanged")
ok, log = run_plugin(VolumeTag=-1, BlockMethod=5)
check(not ok and "try BlockMethod = 0" in log and snapshot() == before,
      "two volumes, BlockMethod = 5 (polycube): refused with the advice to drop it, the model unchanged")
ok, log = run_plugin(BlockMethod=0)
check(ok, "two volumes, KeepTets = 0: converted")
check_solver_mesh("two volumes", [1, 2])

# Four volumes: two boxes side by side, a slab on both (a curve inside the part, where three
# volumes meet), and a ball inside the first box (a curved interface, with its seam and poles
# inside the part). Every inner curve gets lines (check_solver_mesh asks it of every curve between
# two or more surfaces), the ball's surface nodes lie on the sphere, the ball keeps its volume.
gmsh.model.add("four")
occ = gmsh.model.occ
occ.addBox(0, 0, 0, 1, 1, 1)
occ.addBox(1, 0, 0, 1, 1, 1)
occ.addBox(0, 0, 1, 2, 1, 1)
occ.addSphere(0.5, 0.5, 0.5, 0.3)
occ.fragment([(3, 1), (3, 2), (3, 3)], [(3, 4)])
occ.synchronize()
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.2)
gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 16)
gmsh.model.mesh.generate(3)
ok, log = run_plugin()
check(ok, "four volumes: converted")
vols = [t for _, t in gmsh.model.getEntities(3)]
check_solver_mesh("four volumes", vols)
ball = [t for t in vols if gmsh.model.getBoundingBox(3, t)[3] < 0.81][0]
r, centre = 0.3, (0.5, 0.5, 0.5)
sphere = [t for _, t in gmsh.model.getBoundary([(3, ball)], oriented=False)]
tags, xyz, _ = gmsh.model.mesh.getNodes(2, sphere[0], includeBoundary=True)
off = [abs(sum((xyz[3 * i + k] - centre[k]) ** 2 for k in range(3)) ** 0.5 - r) for i in range(len(tags))]
on = sum(1 for d in off if d < 1e-6)
print("info: ball %d, sphere nodes %d, %d within 1e-6, farthest %.2e" % (ball, len(off), on, max(off)))
check(on >= 0.98 * len(off), "four volumes: %d of the sphere's %d nodes on it (1e-6)" % (on, len(off)))
ntags, nxyz, _ = gmsh.model.mesh.getNodes()
at = {int(t): nxyz[3 * i:3 * i + 3] for i, t in enumerate(ntags)}


def six_volume(a, b, c, d):
    u, v, w = [[q[k] - a[k] for k in range(3)] for q in (b, c, d)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
            + u[2] * (v[0] * w[1] - v[1] * w[0]))


_, _, hexes = gmsh.model.mesh.getElements(3, ball)
corners = [int(x) for x in hexes[0]]
volume = 0.
for k in range(0, len(corners), 8):
    p = [at[corners[k + i]] for i in range(8)]
    for a, b, c, d in ((0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)):
        volume += six_volume(p[a], p[b], p[c], p[d]) / 6.
exact = 4. / 3. * 3.141592653589793 * r ** 3
print("info: ball volume %.5f, exact %.5f" % (volume, exact))
check(abs(volume - exact) < 0.02 * exact, "four volumes: the ball's hexahedra fill %.5f of its %.5f" % (volume, exact))

# Two boxes touching without being fragmented: each keeps its own mesh of the shared face, so
# their hexes cannot conform there; converted, with a warning that says how to fix it.
gmsh.model.add("touching")
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.addBox(1, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.3)
gmsh.model.mesh.generate(3)
ok, log = run_plugin()
check(ok and "touch without sharing their mesh" in log and "BooleanFragments" in log,
      "two touching boxes not fragmented: converted, with the warning")

# Two volumes apart: VolumeTag converts one, the other keeps its tets.
gmsh.model.add("apart")
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.addBox(2, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
gmsh.model.mesh.generate(3)
ok, log = run_plugin(VolumeTag=2)
check(ok and list(gmsh.model.mesh.getElements(3, 2)[0]) == [5]
      and list(gmsh.model.mesh.getElements(3, 1)[0]) == [4],
      "VolumeTag = 2 of two volumes apart: volume 2 holds hexahedra, volume 1 its tets")
gmsh.plugin.setNumber("HexBlocks", "VolumeTag", -1)
gmsh.finalize()
print("solver mesh API test passed")
