#!/usr/bin/env bash
# Regenerates the seed corpora tests/fuzz/corpus/<reader>/ from examples/box.geo: Gmsh meshes
# the box coarsely (tets of size 1: 12 boundary triangles) and writes the Gmsh-read formats;
# python3 writes the surface formats from Gmsh's STL of the same box. Tiny on purpose: libFuzzer
# mutates them thousands of times per CI run.
#   bash tests/fuzz/make_seeds.sh        (needs the gmsh program and python3)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$here/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rm -rf "$out"/{gmsh,stl,off,ply,poly,smesh}
mkdir -p "$out"/{gmsh,stl,off,ply,poly,smesh}
cat > "$tmp/seeds.geo" <<GEO
Merge "$root/examples/box.geo";
Mesh.MeshSizeMin = 1; Mesh.MeshSizeMax = 1;
Mesh 3;
Mesh.MshFileVersion = 4.1; Mesh.Binary = 0; Save "$out/gmsh/box_v41.msh";
Mesh.MshFileVersion = 4.1; Mesh.Binary = 1; Save "$out/gmsh/box_v41_binary.msh";
Mesh.MshFileVersion = 2.2; Mesh.Binary = 0; Save "$out/gmsh/box_v22.msh";
Mesh.MshFileVersion = 2.2; Mesh.Binary = 1; Save "$out/gmsh/box_v22_binary.msh";
Mesh.Binary = 0;
Save "$out/gmsh/box.mesh";
Save "$out/gmsh/box.vtk";
Save "$tmp/box.stl";
GEO
gmsh -v 0 - "$tmp/seeds.geo"
python3 - "$tmp/box.stl" "$out" <<'PY'
import struct, sys
stl, out = sys.argv[1], sys.argv[2]
pts, index, tris = [], {}, []
corner = []
for line in open(stl):
    w = line.split()
    if w and w[0] == "vertex":
        p = tuple(float(x) for x in w[1:4])
        if p not in index:
            index[p] = len(pts)
            pts.append(p)
        corner.append(index[p])
        if len(corner) == 3:
            tris.append(tuple(corner))
            corner = []
def g(x): return "%.6g" % x
with open(out + "/stl/box.stl", "w") as f:
    f.write("solid box\n")
    for t in tris:
        f.write(" facet normal 0 0 0\n  outer loop\n")
        for v in t: f.write("   vertex %s\n" % " ".join(g(c) for c in pts[v]))
        f.write("  endloop\n endfacet\n")
    f.write("endsolid box\n")
with open(out + "/stl/box_binary.stl", "wb") as f:
    f.write(b"binary box".ljust(80, b" ") + struct.pack("<I", len(tris)))
    for t in tris:
        f.write(struct.pack("<3f", 0, 0, 0))
        for v in t: f.write(struct.pack("<3f", *pts[v]))
        f.write(b"\0\0")
with open(out + "/off/box.off", "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
    for p in pts: f.write(" ".join(g(c) for c in p) + "\n")
    for t in tris: f.write("3 %d %d %d\n" % t)
head = "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n" \
       "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % (len(pts), len(tris))
with open(out + "/ply/box.ply", "w") as f:
    f.write("ply\nformat ascii 1.0\n" + head)
    for p in pts: f.write(" ".join(g(c) for c in p) + "\n")
    for t in tris: f.write("3 %d %d %d\n" % t)
with open(out + "/ply/box_binary.ply", "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\n" + head).encode())
    for p in pts: f.write(struct.pack("<3f", *p))
    for t in tris: f.write(struct.pack("<B3i", 3, *t))
nodes = "".join("%d %s\n" % (i + 1, " ".join(g(c) for c in p)) for i, p in enumerate(pts))
with open(out + "/poly/box.poly", "w") as f:
    f.write("# box.geo's boundary, TetGen .poly (1-based)\n%d 3 0 0\n%s%d 1\n" % (len(pts), nodes, len(tris)))
    for t in tris: f.write("1 0 1\n3 %d %d %d\n" % tuple(v + 1 for v in t))
    f.write("0\n0\n")
with open(out + "/smesh/box.smesh", "w") as f:
    f.write("# box.geo's boundary, TetGen .smesh (1-based)\n%d 3 0 0\n%s%d 1\n" % (len(pts), nodes, len(tris)))
    for t in tris: f.write("3 %d %d %d 1\n" % tuple(v + 1 for v in t))
    f.write("0\n0\n")
PY
ls -l "$out"/*
