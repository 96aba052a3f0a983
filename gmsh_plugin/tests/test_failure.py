"""Test (3): runs that fail leave the model (entities, elements, nodes, views) untouched."""
from gmshapi import gmsh, box, run_plugin, snapshot
from hbtest import check

gmsh.initialize()

def expect_failure(what, needle, **options):
    before = snapshot()
    ok, log = run_plugin(**options)
    check(not ok, "%s: the run fails" % what)
    check(needle in log, "%s: the error says '%s'" % (what, needle))
    check("the model is unchanged" in log, "%s: the error says the model is unchanged" % what)
    check(snapshot() == before, "%s: entities, elements, nodes and views unchanged" % what)

# Option values the plugin refuses before anything runs.
box(0.5)
expect_failure("Stage = 7", "option Stage = 7", Stage=7)
expect_failure("Stage = 1.5", "option Stage = 1.5", Stage=1.5)
expect_failure("KeepTets = 2", "option KeepTets = 2", Stage=2, KeepTets=2)
expect_failure("VolumeTag = 99", "no volume 99", KeepTets=1, VolumeTag=99)
# A value the engine refuses (its own range check, reported with hb_last_error's message).
expect_failure("SmoothIterations = -5", "SmoothIterations failed", VolumeTag=-1, SmoothIterations=-5)
gmsh.plugin.setNumber("HexBlocks", "SmoothIterations", 200)
# An unwritable VTK file: the engine ran, but nothing is added.
expect_failure("VTKFile in a missing directory", "cannot open the VTK file",
               Stage=1, VTKFile="/nonexistent-dir/x.vtk")
gmsh.plugin.setString("HexBlocks", "VTKFile", "")

# A surface mesh that does not match the tets' boundary (a triangle listed twice): the boundary
# quadrangles could not be put on the surfaces, so replacing the tets is refused.
gmsh.model.add("unmatched")
box(0.5)
types, tags, nodes = gmsh.model.mesh.getElements(2, 1)
last = max(int(t) for ts in gmsh.model.mesh.getElements()[1] for t in ts)
gmsh.model.mesh.addElementsByType(1, 2, [last + 1], list(nodes[0][:3]))
expect_failure("unmatched surface mesh", "do not match the boundary of the tetrahedra", Stage=4, KeepTets=0)

# A surface mesh only: nothing to convert.
gmsh.model.add("surface only")
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
gmsh.model.mesh.generate(2)
expect_failure("no tetrahedra", "no tetrahedra", Stage=1)

# A mesh the engine rejects: a flat (zero-volume) tetrahedron next to a good one.
gmsh.model.add("degenerate")
vol = gmsh.model.addDiscreteEntity(3)
xyz = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0.5, 0.5, 0]
gmsh.model.mesh.addNodes(3, vol, [1, 2, 3, 4, 5, 6], xyz)
gmsh.model.mesh.addElementsByType(vol, 4, [1, 2], [1, 2, 3, 4, 2, 5, 3, 6])
expect_failure("degenerate tetrahedron", "hb_set_mesh failed", Stage=1)
gmsh.finalize()
print("failure test passed")
