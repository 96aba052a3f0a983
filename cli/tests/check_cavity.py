"""Usage: check_cavity.py REPORT.json MESH.msh VOLUME COMPONENTS

The hex mesh keeps the cavities: its volume is within 1% of VOLUME and its boundary quads (faces
of one hex only) form COMPONENTS connected pieces (through shared nodes)."""
import json
import sys

import gmsh

report_path, mesh_path = sys.argv[1:3]
volume, components = float(sys.argv[3]), int(sys.argv[4])
with open(report_path, encoding="utf-8") as f:
    hex_volume = json.load(f)["blocks"]["hex_volume"]

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.open(mesh_path)
types, _, conns = gmsh.model.mesh.getElements(3)
hexes = [[int(v) for v in c[i:i + 8]] for t, c in zip(types, conns) if t == 5 for i in range(0, len(c), 8)]
gmsh.finalize()
count = {}
for h in hexes:
    for f in ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)):
        key = tuple(sorted(h[k] for k in f))
        count[key] = count.get(key, 0) + 1
parent = {}
def root(v):
    while parent.setdefault(v, v) != v:
        parent[v] = parent[parent[v]]
        v = parent[v]
    return v
for key, n in count.items():
    if n == 1:
        for v in key[1:]:
            parent[root(v)] = root(key[0])
pieces = len({root(v) for v in parent})
error = abs(hex_volume - volume) / volume
print(f"hex volume {hex_volume:.6g} (expected {volume:g}, error {error:.2e}), boundary in {pieces} pieces")
assert error <= 0.01, error
assert pieces == components, pieces
