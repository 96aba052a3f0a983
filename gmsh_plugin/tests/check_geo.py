"""Runs a .geo through hexblocks-gmsh (`-` = parse and exit) and checks what the plugin did.
Usage: check_geo.py script.geo [--example]"""
import os
import re
import sys

from hbtest import check, copy_here, fail, parse_msh, run, stages_done, not_implemented_stage, check_frames, count_type

geo = sys.argv[1]
example = "--example" in sys.argv
name = copy_here(geo)
for extra in sys.argv[2:]:
    if extra.endswith(".geo"):
        copy_here(extra)  # an included file
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
check(rc == 0, "gmsh exited with 0 (got %d)" % rc)
check("Running Plugin(HexBlocks)" in log, "Plugin(HexBlocks) was found and started")
check("Unknown action" not in log and "Unknown option" not in log, "the parser knew the plugin and its options")
check("Done running Plugin(HexBlocks)" in log and "HexBlocks: done" in log, "the plugin ran to its end")
errors = [l for l in log.splitlines() if l.startswith("Error")]
check(not errors, "no error message (%s)" % errors[:3])
ni = not_implemented_stage(log)
done = stages_done(2, log)
print("info: stages done %d, not implemented: %s" % (done, ni))

if example:
    stem = os.path.splitext(name)[0].replace("plugin_", "")
    check(os.path.exists(stem + "_hexblocks.msh"), "the example saved its mesh")
    sys.exit(0)

# stage2.geo: three frame views saved as view<i>.msh, the model saved as out.msh
m = re.search(r"HB_NUM_VIEWS (\d+)", log)
nviews = int(m.group(1)) if m else -1
model = parse_msh("out.msh")
nnodes = model["nodes"]
check(count_type(model, 4) > 0 and count_type(model, 5) == 0, "tetrahedra kept, no hexahedra below the blocks stage")
if done == 0:
    check(nviews == 0, "field stage not implemented: no view (%d)" % nviews)
    sys.exit(0)
check(nviews == 3, "three frame views after stage %d (%d)" % (done, nviews))
views = [parse_msh("view%d.msh" % i)["views"][0] for i in range(3)]
tag = "smooth" if done >= 2 else "field"
for k, v in enumerate(views):
    check(v["kind"] == "NodeData" and v["ncomp"] == 3, "view %d is vector node data" % k)
    check(v["name"] == "HexBlocks frame axis %d (%s)" % (k + 1, tag), "view %d is named '%s'" % (k, v["name"]))
    check(len(v["data"]) == nnodes, "view %d has one vector per node (%d of %d)" % (k, len(v["data"]), nnodes))
keys = sorted(views[0]["data"])
check_frames([[v["data"][t] for t in keys] for v in views], "stage2.geo")
with open("stage2.vtk") as f:
    head = f.read(4096)
check(("POINTS %d " % nnodes) in head, "VTKFile wrote the %d nodes" % nnodes)
