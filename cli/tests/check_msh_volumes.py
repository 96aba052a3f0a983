"""Checks the tool's .msh of a multi-volume input (MSH 4.1 ASCII, read here without Gmsh): the
hexes in one entity per input volume with its physical group, one conforming mesh (no two nodes
at one place), and quads on every surface: each a face of exactly one hex (the outer boundary),
or a face two hexes of different volumes share (a surface between volumes), every such face once.
Arguments: the .msh file, the input volumes' tags (comma-separated), the number of surfaces
between volumes, and optionally TAG:VOLUME: the hexes of that input volume fill VOLUME within 2%."""
import sys

from msh41 import read_msh41

path, volumes, interfaces = sys.argv[1], [int(v) for v in sys.argv[2].split(",")], int(sys.argv[3])
names, coords, blocks = read_msh41(path)
nn = len(coords)
assert len(set(coords)) == nn, "%d nodes at %d places: the interface is duplicated" % (nn, len(set(coords)))
assert sorted(t for d, t, ty, _ in blocks if d == 3 and ty == 5) == sorted(volumes), blocks
for v in volumes:
    assert names.get((3, v)) == "volume_%d" % v, names
FACES = [(0, 3, 2, 1), (0, 1, 5, 4), (0, 4, 7, 3), (1, 2, 6, 5), (2, 3, 7, 6), (4, 5, 6, 7)]
owners = {}
for d, t, ty, es in blocks:
    if d == 3:
        for h in es:
            for f in FACES:
                owners.setdefault(frozenset(h[i] for i in f), []).append(t)
boundary = {f for f, o in owners.items() if len(o) == 1}
between = {f for f, o in owners.items() if len(o) == 2 and o[0] != o[1]}
assert all(len(o) <= 2 for o in owners.values()), "a face of three hexes"
quads = {t: [frozenset(q) for q in es] for d, t, ty, es in blocks if d == 2 and ty == 3}
inner = [t for t, qs in quads.items() if all(q in between for q in qs)]
outer = [t for t, qs in quads.items() if all(q in boundary for q in qs)]
assert len(inner) == interfaces and len(inner) + len(outer) == len(quads), \
    "surfaces: %d between volumes (expected %d), %d outer, %d mixed" % (
        len(inner), interfaces, len(outer), len(quads) - len(inner) - len(outer))
all_quads = [q for qs in quads.values() for q in qs]
assert set(all_quads) == boundary | between and len(all_quads) == len(boundary) + len(between), \
    "%d quads for %d boundary faces and %d faces between volumes" % (len(all_quads), len(boundary), len(between))
def hex_volume(h, xyz):
    """Volume of a hex (Gmsh order) as six tets around its 0-6 diagonal."""
    total = 0.
    for a, b, c, d in ((0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)):
        p = [xyz[h[i] - 1] for i in (a, b, c, d)]
        u, v, w = [[q[k] - p[0][k] for k in range(3)] for q in p[1:]]
        total += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                  + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.
    return total


if len(sys.argv) > 4:
    tag, want = sys.argv[4].split(":")
    xyz = [[float(c) for c in p] for p in coords]
    got = sum(hex_volume(h, xyz) for d, t, ty, es in blocks if d == 3 and t == int(tag) for h in es)
    assert abs(got - float(want)) < 0.02 * float(want), "volume %s: the hexes fill %g of %s" % (tag, got, want)
    print("ok: the hexes of volume %s fill %.6f of %s" % (tag, got, want))
print("ok: %d hexes in volumes %s, %d boundary quads, %d quads on %d surfaces between volumes, %d nodes" % (
    sum(len(es) for d, t, ty, es in blocks if d == 3), volumes, len(boundary), len(between), len(inner), nn))
