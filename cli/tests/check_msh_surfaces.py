"""Checks the tool's .msh (MSH 4.1 ASCII, read here without Gmsh): the hexes in one volume entity
with its physical group, and every input surface an entity holding the boundary quads of the hexes
(faces of exactly one hex, sharing its nodes) with a physical group of its own.
Arguments: the .msh file, the number of input surfaces, the input volume's tag."""
import sys

from msh41 import read_msh41

path, surfaces, volume = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
names, _, blocks = read_msh41(path)
hexes = [e for d, t, ty, es in blocks if d == 3 and ty == 5 for e in es]
quads = {t: es for d, t, ty, es in blocks if d == 2 and ty == 3}
assert [(d, t, ty) for d, t, ty, _ in blocks if d == 3] == [(3, volume, 5)], blocks
assert names.get((3, volume)) == "volume_%d" % volume, names
assert len(quads) == surfaces, "%d surface entities with quads, expected %d" % (len(quads), surfaces)
for t in quads:
    assert names.get((2, t)) == "surface_%d" % t, (t, names)
FACES = [(0, 3, 2, 1), (0, 1, 5, 4), (0, 4, 7, 3), (1, 2, 6, 5), (2, 3, 7, 6), (4, 5, 6, 7)]
count = {}
for h in hexes:
    for f in FACES:
        key = frozenset(h[i] for i in f)
        count[key] = count.get(key, 0) + 1
boundary = {f for f, n in count.items() if n == 1}
all_quads = [frozenset(q) for es in quads.values() for q in es]
assert set(all_quads) == boundary and len(all_quads) == len(boundary), \
    "%d quads, %d boundary faces of the hexes" % (len(all_quads), len(boundary))
print("ok: %d hexes, %d boundary quads on %d surfaces with their groups" % (len(hexes), len(all_quads), len(quads)))
