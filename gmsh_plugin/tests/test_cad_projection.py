"""Test (7): ProjectOnCAD on the cylinder of examples/cylinder.geo (radius 0.5, height 1).
Without the projection the hex boundary nodes lie on the faceted tet surface (radius off by
~1e-3); with it they are at radius 0.5 (and z 0 or 1) to 1e-9, no hexahedron is inverted or
worse than the worst one before, and each projected node carries its CAD parameters: the
cylinder's (u, v) on the lateral surface, u on the circles, which Gmsh maps back to the node."""
from gmshapi import gmsh, run_plugin
from hbtest import check, stages_done

NEIGHBOURS = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]


def scaled_jacobian(h):
    def unit(a, b):
        d = [b[i] - a[i] for i in range(3)]
        n = sum(x * x for x in d) ** 0.5
        return [x / n for x in d]
    worst = 1.0
    for i in range(8):
        a, b, c = (unit(h[i], h[j]) for j in NEIGHBOURS[i])
        det = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
               + a[2] * (b[0] * c[1] - b[1] * c[0]))
        worst = min(worst, det)
    return worst


def cylinder_hexes(project):
    """Meshes the cylinder, runs the plugin; returns (log, hex volume tag, {node: xyz}, hexes)."""
    gmsh.model.add("cylinder%d" % project)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.1)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.1)
    gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, 1, 0.5)
    gmsh.model.occ.synchronize()
    gmsh.model.mesh.generate(3)
    ok, log = run_plugin(Stage=4, NumThreads=2, ProjectOnCAD=project, KeepTets=1, CreateViews=0)
    check(ok, "plugin run with ProjectOnCAD=%d" % project)
    if stages_done(4, log) < 4:
        return log, None, None, None
    vol = max(t for d, t in gmsh.model.getEntities(3))
    tags, nodes = gmsh.model.mesh.getElementsByType(5, vol)
    ntag, coord, _ = gmsh.model.mesh.getNodes(3, vol)
    xyz = {int(t): list(coord[3 * i:3 * i + 3]) for i, t in enumerate(ntag)}
    hexes = [[int(v) for v in nodes[8 * e:8 * e + 8]] for e in range(len(tags))]
    return log, vol, xyz, hexes


def radius(p):
    return (p[0] ** 2 + p[1] ** 2) ** 0.5


def lateral(xyz):
    """Hex nodes on the lateral surface (the next layer inside is a hex size, ~0.1, away)."""
    return [n for n, p in xyz.items() if radius(p) > 0.47]


gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 1)

log0, vol0, xyz0, hexes0 = cylinder_hexes(0)
if vol0 is None:
    print("info: the blocks stage is not implemented for the cylinder: nothing to project")
    gmsh.finalize()
    raise SystemExit(0)
err0 = max(abs(radius(xyz0[n]) - 0.5) for n in lateral(xyz0))
sj0 = min(scaled_jacobian([xyz0[v] for v in h]) for h in hexes0)
print("info: ProjectOnCAD=0: %d lateral nodes, max |r - 0.5| = %.3e, min scaled Jacobian %.4f"
      % (len(lateral(xyz0)), err0, sj0))
check(err0 > 1e-4, "without projection the nodes lie on the faceted surface (%.1e off)" % err0)
check(all(len(gmsh.model.mesh.getNode(n)[1]) == 0 for n in xyz0), "and carry no parameters")

log1, vol1, xyz1, hexes1 = cylinder_hexes(1)
check(len(xyz1) == len(xyz0) and len(hexes1) == len(hexes0), "same hex mesh size both ways")
side = lateral(xyz1)
err1 = max(abs(radius(xyz1[n]) - 0.5) for n in side)
caps = [n for n, p in xyz1.items() if min(abs(p[2]), abs(p[2] - 1)) < 0.05]
errz = max(min(abs(xyz1[n][2]), abs(xyz1[n][2] - 1)) for n in caps)
sj1 = [scaled_jacobian([xyz1[v] for v in h]) for h in hexes1]
print("info: ProjectOnCAD=1: %d lateral nodes, max |r - 0.5| = %.3e, cap |z| error %.1e, "
      "min scaled Jacobian %.4f" % (len(side), err1, errz, min(sj1)))
check(len(side) == len(lateral(xyz0)) and len(side) > 100, "%d lateral nodes" % len(side))
check(err1 < 1e-9, "projected: lateral nodes at radius 0.5 (max error %.1e)" % err1)
check(errz < 1e-12, "cap nodes at z = 0 or 1 (max error %.1e)" % errz)
check(min(sj1) > 0, "no inverted hexahedron (min scaled Jacobian %.4f)" % min(sj1))
check(min(sj1) >= sj0 - 1e-9, "the minimum scaled Jacobian is not lowered (%.4f -> %.4f)"
      % (sj0, min(sj1)))
check("moved back for the quality" in log1, "the plugin reports the projection and its quality check")

# Parameters: (u, v) on the cylinder surface for lateral nodes off the circles, u on the
# circles; Gmsh's own parametrisation maps them back to the node.
cyl = [t for d, t in gmsh.model.getEntities(2) if gmsh.model.getType(d, t) == "Cylinder"]
circles = [t for d, t in gmsh.model.getEntities(1) if gmsh.model.getType(d, t) == "Circle"]
check(len(cyl) == 1 and len(circles) == 2, "one cylinder surface %s and two circles %s" % (cyl, circles))
worst_uv, n2, n1, wrong_count = 0.0, 0, 0, 0
for n in side:
    p = xyz1[n]
    par = list(gmsh.model.mesh.getNode(n)[1])
    on_circle = min(abs(p[2]), abs(p[2] - 1)) < 1e-9
    if on_circle:
        wrong_count += len(par) != 1
        q = min((list(gmsh.model.getValue(1, c, par)) for c in circles),
                key=lambda q: sum((q[i] - p[i]) ** 2 for i in range(3)))
        n1 += 1
    else:
        wrong_count += len(par) != 2
        q = list(gmsh.model.getValue(2, cyl[0], par))
        n2 += 1
    worst_uv = max(worst_uv, max(abs(q[i] - p[i]) for i in range(3)))
print("info: %d surface and %d circle nodes, parameters map back within %.1e" % (n2, n1, worst_uv))
check(wrong_count == 0, "one parameter per circle node, two per surface node (%d wrong)" % wrong_count)
check(n2 > 0 and n1 > 0, "lateral nodes on the surface (%d) and on the circles (%d)" % (n2, n1))
check(worst_uv < 1e-9, "CAD parameters map back to the nodes (worst %.1e)" % worst_uv)
inner = [n for n, p in xyz1.items() if radius(p) < 0.3 and 0.05 < p[2] < 0.95]
check(all(len(gmsh.model.mesh.getNode(n)[1]) == 0 for n in inner), "inner nodes carry no parameters")
gmsh.finalize()
print("cad projection test passed")
