"""Test (5): the hex path of the plugin, with the stand-in engine (fake_hexblocks.cpp) that makes
a 3x3x3 grid of hexahedra: new volume, own nodes, orientation, physical group, views, KeepTets,
a failure after a successful stage, a not implemented blocks stage (a failure), and a later re-mesh."""
import json
import os

from gmshapi import gmsh, box, run_plugin, snapshot, view_name
from hbtest import check


def hex_volume_signs(vol):
    tags, nodes = gmsh.model.mesh.getElementsByType(5, vol)
    ntag, xyz, _ = gmsh.model.mesh.getNodes(-1, -1, True)
    pos = {int(t): xyz[3 * i:3 * i + 3] for i, t in enumerate(ntag)}
    signs = []
    for e in range(len(tags)):
        p = [pos[int(v)] for v in nodes[8 * e:8 * e + 8]]
        a, b, c = ([p[k][i] - p[0][i] for i in range(3)] for k in (1, 3, 4))
        det = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
               + a[2] * (b[0] * c[1] - b[1] * c[0]))
        signs.append(det > 0)
    return len(tags), all(signs)


os.environ["HB_FAKE_REPORT"] = os.path.abspath("input.json")
gmsh.initialize()

# 1. full pipeline, tets kept, the model has a physical group
box(0.5)
gmsh.model.addPhysicalGroup(3, [1], 1)
before = snapshot()
ok, log = run_plugin(Stage=4, KeepTets=1, NumThreads=2, SmoothIterations=50, HexSize=0,
                     VTKFile="fake.vtk")
check(ok and "HexBlocks: done (4 of 4 stages)" in log, "all four stages ran")
report = json.load(open("input.json"))
print("info: engine input", report)
check(report["nodes"] == 339 and report["dim"] == [8, 60, 204, 67],
      "classification passed: 8 / 60 / 204 / 67 nodes on points / curves / surfaces / volume")
check(report["classified"] == 1 and report["surfaces"] == 6 and report["curves"] == 12,
      "boundary triangles of 6 surfaces, segments of 12 curves")
check("gives no hex node entities: no projection onto the CAD" in log,
      "a library without HB_ARRAY_HEX_NODE_ENTITY: hexes made, nothing projected")
check(report["threads"] == 2 and report["smooth_iterations"] == 50, "options passed as parameters")
after = snapshot()
vols = [t for d, t in after["entities"] if d == 3]
check(len(vols) == 2, "a new volume (%s)" % vols)
hv = max(vols)
nhex, positive = hex_volume_signs(hv)
check(nhex == 27 and positive, "27 hexahedra with positive volume in volume %d" % hv)
check(len(gmsh.model.mesh.getNodes(3, hv)[0]) == 64, "the new volume owns its 64 nodes")
check(after["elements"].get(4) == before["elements"].get(4), "tetrahedra kept (KeepTets=1)")
groups = gmsh.model.getPhysicalGroups(3)
check((3, 2) in groups and gmsh.model.getPhysicalName(3, 2) == "HexBlocks",
      "physical volume 2 'HexBlocks' for the hexahedra")
names = [view_name(t) for t in after["views"]]
print("info: views", names)
check(names[:3] == ["HexBlocks frame axis %d (smooth)" % k for k in (1, 2, 3)]
      and "HexBlocks singular lines (valence)" in names and "HexBlocks block id" in names,
      "frame, singular line and block views")
kind, tags, data, _, ncomp = gmsh.view.getModelData(after["views"][-1], 0)
check(kind == "ElementData" and len(tags) == 27 and sorted(set(d[0] for d in data)) == list(range(8)),
      "block id view: one value per hexahedron, blocks 0..7")
gmsh.write("fake.msh")
check(" 5 27" in open("fake.msh").read() or "\n3 %d 5 27\n" % hv in open("fake.msh").read(),
      "Save writes the hexahedra (physical group present)")
check("CELLS 27 243" in open("fake.vtk").read(), "VTKFile holds the 27 hexahedra")
# a later re-mesh of the whole model must not crash (the hex volume owns its nodes)
gmsh.model.mesh.generate(3)
check(True, "re-meshing after the plugin survives")

# 2. KeepTets=0 and hexahedra the engine gave with negative volume
gmsh.model.add("keep0")
box(0.5)
os.environ["HB_FAKE_MODE"] = "reversed"
before = snapshot()
ok, log = run_plugin(Stage=4, KeepTets=0, VTKFile="")
check(ok and "were reversed" in log, "reversed hexahedra are reported")
after = snapshot()
vols = [t for d, t in after["entities"] if d == 3]
nhex, positive = hex_volume_signs(max(vols))
check(nhex == 27 and positive, "27 hexahedra, all positive after reversal")
check(4 not in after["elements"] and 2 not in after["elements"],
      "KeepTets=0: tetrahedra and triangles deleted")
check(vols == [1], "KeepTets=0: the hexahedra are in the box's own volume")
# This stand-in gives no node entities: every node stays in the volume, and each boundary
# quadrangle goes to the surface of the nearest boundary triangle.
check(len(gmsh.model.mesh.getNodes(3, 1)[0]) == 64, "KeepTets=0: the volume owns the 64 hex nodes")
quads = [len(gmsh.model.mesh.getElementsByType(3, s)[0]) for _, s in gmsh.model.getEntities(2)]
check(quads == [9] * 6, "KeepTets=0: 9 boundary quadrangles on each of the 6 surfaces (%s)" % quads)
new = [t for t in after["views"] if t not in before["views"]]
kind = gmsh.view.getListData(new[0])[0]
check(list(kind) == ["VP"], "frame views are list-based once the tetrahedra are gone")
check(not gmsh.model.getPhysicalGroups(), "no physical group added to a model without any")

# 3. blocks stage not implemented: a failure, nothing added
gmsh.model.add("ni")
box(0.5)
os.environ["HB_FAKE_MODE"] = "blocks_ni"
before = snapshot()
ok, log = run_plugin(Stage=4, KeepTets=1)
check(not ok and "no hexahedral mesh: the blocks stage is not implemented for this model" in log
      and "try a finer tet mesh" in log, "a blocks stage the engine cannot do is a failure, with advice")
check(snapshot() == before, "no view, entity or element added: the tets must not pass for the result")

# 4. a stage failing after a successful one: nothing added at all
gmsh.model.add("fail")
box(0.5)
os.environ["HB_FAKE_MODE"] = "fail_smooth"
before = snapshot()
ok, log = run_plugin(Stage=2)
check(not ok and "fake: non-finite energy" in log and "the model is unchanged" in log,
      "smoothing failure reported with the engine's message")
check(snapshot() == before, "no view, entity or element added although the field stage succeeded")

# 5. Volume option and HexSize
gmsh.model.add("size")
box(0.5)
os.environ["HB_FAKE_MODE"] = ""
ok, log = run_plugin(Stage=4, VolumeTag=1, HexSize=0.25)
nhex, _ = hex_volume_signs(max(t for d, t in gmsh.model.getEntities(3)))
check(ok and nhex == 64, "HexSize reaches the engine (64 hexahedra)")
gmsh.finalize()
print("fake hex test passed")
