"""Test (9): the revert path in the stock gmsh. revert.geo makes the plugin fail three ways on a
meshed cylinder (KeepTets = 0): after the hexahedra were made and projected onto the CAD (the VTK
file cannot be opened), and on two values the engine's parameters refuse. After each failure the
saved model must be byte-identical to the one saved before (same nodes, the tets intact, no
hexahedra) with no view, and Gmsh must have printed the plugin's one error. A last run with valid
options must change the model: the same comparison then sees the hexes and the deleted tets."""
import filecmp
import os
import re

from hbtest import check, copy_here, count_type, parse_msh, run

name = copy_here(os.path.join(os.environ["HB_TEST_SRC"], "revert.geo"))
rc, log = run([os.environ["HB_GMSH_WRAPPER"], name, "-"], name + ".log")
check(rc in (0, 1), "gmsh ended by itself (exit code %d: 1 after the errors it printed)" % rc)
check("Unknown action" not in log and "Unknown option" not in log,
      "the parser knew the plugin and its options")

# The log of each case: from its HB_CASE marker to the next one.
parts = re.split(r"^HB_CASE (\w+)$", log, flags=re.M)
cases = dict(zip(parts[1::2], parts[2::2]))
check(sorted(cases) == ["end", "hexsize", "iterations", "success", "turns", "vtk"],
      "every case of revert.geo ran (%s)" % sorted(cases))


def errors(text):
    return [l for l in text.splitlines() if l.startswith("Error")]


def views(text):
    m = re.search(r"^HB_VIEWS (\d+)$", text, flags=re.M)
    return int(m.group(1)) if m else -1


before = parse_msh("before.msh")
tets = count_type(before, 4)
check(tets > 1000 and count_type(before, 5) == 0,
      "before: %d tetrahedra, no hexahedra, %d nodes" % (tets, before["nodes"]))

EXPECTED = {
    "vtk": "cannot open the VTK file 'no-such-dir/hexes.vtk' for writing",
    "hexsize": "HexSize failed (parameter value out of range): "
               "parameter 'hex_size' = -1 is outside [0, 1e+300]",
    "iterations": "SmoothIterations failed (parameter value out of range): "
                  "parameter 'smooth_max_iterations' = 2e+06 is outside [0, 1e+06]",
    "turns": "IntervalsPerTurn failed (parameter value out of range): "
             "parameter 'intervals_per_turn' = 1001 is outside [0, 1000]",
}
for case, message in EXPECTED.items():
    text = cases[case]
    line = "Error   : Plugin(HexBlocks): %s; the model is unchanged" % message
    check(errors(text) == [line], "%s: Gmsh printed the plugin's one error %s" % (case, errors(text)))
    check("HexBlocks: volume" not in text and "HexBlocks: done" not in text,
          "%s: the run stopped before changing the model" % case)
    check(views(text) == 0, "%s: no view added (%d)" % (case, views(text)))
    check(filecmp.cmp("before.msh", "after_%s.msh" % case, shallow=False),
          "%s: the saved model is byte-identical to the one before" % case)

# (a) failed only after the engine made the hexahedra and the projection moved their nodes.
m = re.search(r"HexBlocks:   hexahedra: (\d+)", cases["vtk"])
hexes = int(m.group(1)) if m else 0
p = re.search(r"HexBlocks: (\d+) of (\d+) boundary nodes projected onto the CAD", cases["vtk"])
projected = int(p.group(1)) if p else 0
check(hexes > 0, "vtk: the blocks stage made %d hexahedra before the failure" % hexes)
check(projected > 0, "vtk: %d boundary nodes were projected onto the CAD before the failure" % projected)

# (e) the control: the same options without a failure change the model, and the comparison sees it.
ok = cases["success"]
check(not errors(ok) and "HexBlocks: done (4 of 4 stages)" in ok, "success: the valid run ends")
after = parse_msh("after_success.msh")
check(count_type(after, 5) == hexes and count_type(after, 4) == 0,
      "success: the %d hexahedra saved, the tetrahedra deleted (KeepTets = 0)" % count_type(after, 5))
check(views(ok) > 0, "success: %d views added" % views(ok))
# The block structure line of the successful run: the cylinder's O-grid (a square block and four
# around it) swept in one layer of blocks has 2 x 8 corners, 2 x 12 cap edges and 8 along the
# axis, 2 x 5 cap faces and 12 side faces; V - E + F - B = 1 for a ball. The method that made
# it, in brackets, is the sweep.
m = re.search(r"HexBlocks: block structure \(([a-z ]+)\): (\d+) blocks, (\d+) block faces, (\d+) block edges, "
              r"(\d+) block vertices; (\d+) hexahedra, scaled Jacobian min ([0-9.]+) mean ([0-9.]+)", ok)
check(m is not None, "success: the plugin printed the block structure")
if m:
    check(m.group(1) == "sweep", "success: the blocks' method is '%s'" % m.group(1))
    b, f, e, v, nh = (int(m.group(i)) for i in range(2, 7))
    sj_min, sj_mean = float(m.group(7)), float(m.group(8))
    check((b, f, e, v) == (5, 22, 32, 16), "success: blocks, faces, edges, vertices (%d, %d, %d, %d)" % (b, f, e, v))
    check(v - e + f - b == 1, "success: Euler characteristic of the block structure %d" % (v - e + f - b))
    check(nh == hexes, "success: the line's %d hexahedra are the %d made" % (nh, hexes))
    check(0 < sj_min <= sj_mean <= 1, "success: scaled Jacobian min %g <= mean %g in (0, 1]" % (sj_min, sj_mean))
check(not filecmp.cmp("before.msh", "after_success.msh", shallow=False),
      "success: the saved model differs from the one before")
print("revert test passed")
