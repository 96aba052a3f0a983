"""Checks a PREFIX_blocks.vtk file (cli/write_vtk.h, write_vtk_blocks): the number of block
faces (POLYGONS, quads), how many of them are inner (other_block >= 0), that each face's
blocks are in range, and that the edge segments (LINES) join distinct points.
   check_blocks_vtk.py FILE NUM_BLOCKS NUM_FACES NUM_INNER_FACES"""
import sys

path, blocks, faces, inner = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
tok = open(path).read().split()
npts = int(tok[tok.index("POINTS") + 1])
i = tok.index("POLYGONS")
nf = int(tok[i + 1])
assert nf == faces, f"{nf} block faces, expected {faces}"
quads = [tok[i + 3 + 5 * k: i + 8 + 5 * k] for k in range(nf)]
assert all(q[0] == "4" and len(set(q[1:])) == 4 for q in quads), "a block face is no quad of 4 corners"
j = tok.index("LINES")
ns = int(tok[j + 1])
segs = [tok[j + 3 + 3 * k: j + 6 + 3 * k] for k in range(ns)]
assert all(s[0] == "2" and s[1] != s[2] and 0 <= int(s[1]) < npts for s in segs), "a bad edge segment"
def scalars(name):
    # SCALARS name int 1 LOOKUP_TABLE default, then the values
    k = next(k for k in range(len(tok) - 1) if tok[k] == "SCALARS" and tok[k + 1] == name)
    return [int(v) for v in tok[k + 6: k + 6 + nf + ns]]
block, other, edge = scalars("block"), scalars("other_block"), scalars("edge")
assert all(0 <= b < blocks for b in block[:nf]), "a face's block out of range"
assert sum(o >= 0 for o in other[:nf]) == inner, "inner faces: %d" % sum(o >= 0 for o in other[:nf])
assert all(o == -1 or b < o < blocks for b, o in zip(block[:nf], other[:nf])), "a face's other block"
assert all(e >= 0 for e in edge[nf:]) and all(e == -1 for e in edge[:nf]), "edge ids"
print(f"{path}: {nf} block faces ({inner} inner), {ns} edge segments, {len(set(edge[nf:]))} block edges")
