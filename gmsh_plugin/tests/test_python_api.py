"""Test (2a): Plugin(HexBlocks) through Debian's Python API (/usr/bin/python3)."""
from gmshapi import gmsh, box, run_plugin, snapshot, view_name
from hbtest import check, check_frames, stages_done

gmsh.initialize()
box(0.3)
before = snapshot()
n = before["nodes"]

ok, log = run_plugin(Stage=2, NumThreads=2, VTKFile="")
check(ok, "the plugin ran without error")
check("HexBlocks: done" in log, "the plugin reported its end")
done = stages_done(2, log)
print("info: stages done", done)
after = snapshot()
check(after["entities"] == before["entities"] and after["elements"] == before["elements"],
      "no entity or element added below the blocks stage")
new = [t for t in after["views"] if t not in before["views"]]
if done == 0:
    check(new == [], "field stage not implemented: no view")
else:
    check(len(new) == 3, "three frame views (%d)" % len(new))
    stage = "smooth" if done >= 2 else "field"
    vectors = []
    for k, t in enumerate(new):
        kind, tags, data, _, ncomp = gmsh.view.getModelData(t, 0)
        check(kind == "NodeData" and ncomp == 3 and len(tags) == n,
              "view %d: NodeData, 3 components, %d of %d nodes" % (k, len(tags), n))
        check(view_name(t) == "HexBlocks frame axis %d (%s)" % (k + 1, stage), "view %d name" % k)
        order = sorted(range(len(tags)), key=lambda i: tags[i])
        vectors.append([list(data[i]) for i in order])
    check_frames(vectors, "python api")

# Options persist and a second run (Stage=1) replaces the first run's three views by its own.
ok, log = run_plugin(Stage=1)
check(ok, "second run (Stage=1) without error")
again = snapshot()
renewed = [t for t in again["views"] if t not in after["views"]]
check(len(again["views"]) == len(after["views"]) and len(renewed) == len(new),
      "the second run replaced the first run's %d views" % len(new))

# Stage=3 on a cylinder: the singular line view exists once the graph stage runs and finds lines.
gmsh.model.add("cylinder")
gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, 1, 0.5)
gmsh.model.occ.synchronize()
gmsh.option.setNumber("Mesh.CharacteristicLengthMax", 0.15)
gmsh.model.mesh.generate(3)
views0 = list(gmsh.view.getTags())
ok, log = run_plugin(Stage=3)
check(ok, "Stage=3 on a cylinder without error")
done = stages_done(3, log)
names = [view_name(t) for t in gmsh.view.getTags() if t not in views0]
print("info: stages done %d, new views %s" % (done, names))
if done >= 3 and "no singular line" not in log:
    check("HexBlocks singular lines (valence)" in names, "singular line view after the graph stage")
    t = [t for t in gmsh.view.getTags() if t not in views0][names.index("HexBlocks singular lines (valence)")]
    types, counts, _ = gmsh.view.getListData(t)
    check(list(types) == ["SL"] and counts[0] > 0, "singular lines as %d SL segments" % counts[0])
    vals = set(gmsh.view.getListData(t)[2][0][6::8])
    check(vals <= {0.0, 3.0, 5.0}, "line values are valences %s" % sorted(vals))
else:
    check("HexBlocks singular lines (valence)" not in names, "no singular line view without lines")
gmsh.finalize()
print("python api test passed")
