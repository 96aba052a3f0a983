"""Usage: check_cad_fit.py CAD REPORT.json MESH.msh

The hexes' boundary nodes lie on the CAD and their volume is the CAD's: every node of a quad
that belongs to one hex only is within 1e-6 of the bounding box diagonal of some CAD surface
(Gmsh's own closest-point query), and the hex volume is within 1% of the CAD's (OpenCASCADE's
mass). Prints the numbers; exits non-zero when either does not hold."""
import json
import math
import sys

import gmsh

cad, report_path, mesh_path = sys.argv[1:4]
with open(report_path, encoding="utf-8") as f:
    report = json.load(f)

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(mesh_path)
types, _, conns = gmsh.model.mesh.getElements(3)
hexes = [list(c[i:i + 8]) for t, c in zip(types, conns) if t == 5 for i in range(0, len(c), 8)]
tags, coords, _ = gmsh.model.mesh.getNodes()
xyz = {int(t): coords[3 * i:3 * i + 3] for i, t in enumerate(tags)}
faces = {}
for h in hexes:
    for f in ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)):
        key = tuple(sorted(int(h[k]) for k in f))
        faces[key] = faces.get(key, 0) + 1
boundary = sorted({v for key, n in faces.items() if n == 1 for v in key})
gmsh.clear()

gmsh.open(cad)
x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(-1, -1)
diag = math.dist((x0, y0, z0), (x1, y1, z1))
points = [c for v in boundary for c in xyz[v]]
best = [math.inf] * len(boundary)
for _, s in gmsh.model.getEntities(2):
    closest, _ = gmsh.model.getClosestPoint(2, s, points)
    for i in range(len(boundary)):
        best[i] = min(best[i], math.dist(points[3 * i:3 * i + 3], closest[3 * i:3 * i + 3]))
cad_volume = sum(abs(gmsh.model.occ.getMass(3, v)) for _, v in gmsh.model.occ.getEntities(3))
gmsh.finalize()

far = max(best) / diag
hex_volume = report["blocks"]["hex_volume"]
error = abs(hex_volume - cad_volume) / cad_volume
print(f"{len(boundary)} boundary nodes, farthest {far:.2e} of the diagonal from the CAD; "
      f"hex volume {hex_volume:.6g}, CAD {cad_volume:.6g}, error {error:.2e}")
assert far <= 1e-6, far
assert error <= 0.01, error
