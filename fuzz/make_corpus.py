#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_mesh_abi (fuzz/corpus/mesh_abi/*.bin), in the input format
described at the top of fuzz/fuzz_mesh_abi.cpp: structured box meshes (the Freudenthal split of
tests/c_support/grid_mesh.h), with and without CAD classification, parameters and cancelling.
Usage: python3 fuzz/make_corpus.py [OUT_DIR]   (default: fuzz/corpus/mesh_abi next to this file)
"""
import itertools
import os
import struct
import sys

PERMS = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]


def grid(n, taper=0.0):
    def node(i, j, k):
        return i + (n + 1) * (j + (n + 1) * k)

    xyz = []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                x, y = i / n, j / n
                xyz.append((x, y, k / n * (1 + taper * x)))
    tets = []
    for k, j, i in itertools.product(range(n), repeat=3):
        for p in PERMS:
            c = [0, 0, 0]
            t = [node(i, j, k)]
            for q in range(2):
                c[p[q]] = 1
                t.append(node(i + c[0], j + c[1], k + c[2]))
            t.append(node(i + 1, j + 1, k + 1))
            a, b, cc, d = (xyz[v] for v in t)
            u = [b[r] - a[r] for r in range(3)]
            v = [cc[r] - a[r] for r in range(3)]
            w = [d[r] - a[r] for r in range(3)]
            vol = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                   + u[2] * (v[0] * w[1] - v[1] * w[0]))
            if vol < 0:
                t[0], t[1] = t[1], t[0]
            tets.append(t)
    return xyz, tets


def faces_of(n, v):
    i, j, k = v % (n + 1), (v // (n + 1)) % (n + 1), v // ((n + 1) ** 2)
    bits = 0
    for a, c in enumerate((i, j, k)):
        if c == 0:
            bits |= 1 << (2 * a)
        if c == n:
            bits |= 1 << (2 * a + 1)
    return bits


def classification(n, num_nodes):
    out = []
    for v in range(num_nodes):
        bits = faces_of(n, v)
        nb = bin(bits).count("1")
        tag = 1 if nb == 0 else (bits.bit_length() if nb == 1 else bits)  # unique per dimension
        out.append((3 - nb, tag))
    return out


def boundary(n, tets):
    tri = []
    for t in tets:
        for f in ((1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)):
            vs = [t[x] for x in f]
            common = 0x3f
            for v in vs:
                common &= faces_of(n, v)
            if common:
                tri.append((vs, (common & -common).bit_length()))
    return tri


def segments(n, tets):
    seen, out = set(), []
    for t in tets:
        for a, b in itertools.combinations(t, 2):
            key = (min(a, b), max(a, b))
            common = faces_of(n, a) & faces_of(n, b)
            if key in seen or bin(common).count("1") < 2:
                continue
            seen.add(key)
            out.append((key, common))
    return out


def encode(xyz, tets, flags, params=(), cls=None, tri=None, seg=None, cancel=None, raw=False):
    flags |= 1 if raw else 0
    b = bytearray([flags, len(xyz), len(tets), len(params)])
    for key, value in params:
        if isinstance(value, float):
            b += bytes([key, 1]) + struct.pack("<d", value)
        else:
            b += bytes([key, 0]) + struct.pack("<q", value)
    for p in xyz:
        for c in p:
            b += struct.pack("<d", c) if raw else struct.pack("<b", int(round(c * 16)))
    for t in tets:
        b += bytes(255 if v < 0 else v for v in t)
    if cls is not None:
        for d, tag in cls:
            b += struct.pack("<bb", d, tag)
    if tri is not None:
        b += bytes([len(tri)])
        for vs, tag in tri:
            b += bytes(vs) + struct.pack("<b", tag)
    if seg is not None:
        b += bytes([len(seg)])
        for (u, v), tag in seg:
            b += bytes([u, v]) + struct.pack("<b", tag)
    if cancel is not None:
        b += bytes([cancel])
    return bytes(b)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "mesh_abi")
    os.makedirs(out, exist_ok=True)
    seeds = {}
    one = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    seeds["one_tet"] = encode(one, [[0, 1, 2, 3]], 3 << 5)
    seeds["one_tet_inverted"] = encode(one, [[1, 0, 2, 3]], 3 << 5)
    seeds["empty"] = encode([], [], 3 << 5)
    for n in (1, 2):
        xyz, tets = grid(n)
        seeds[f"grid{n}_graph"] = encode(xyz, tets, 3 << 5)
        seeds[f"grid{n}_rerun"] = encode(xyz, tets, 4 << 5)
        seeds[f"grid{n}_remesh"] = encode(xyz, tets, 5 << 5)
        seeds[f"grid{n}_out_of_order"] = encode(xyz, tets, 6 << 5)
        cls = classification(n, len(xyz))
        tri = boundary(n, tets)
        seg = segments(n, tets)
        seeds[f"grid{n}_classified"] = encode(xyz, tets, (3 << 5) | 2 | 4 | 8, cls=cls, tri=tri, seg=seg)
        seeds[f"grid{n}_classify_late"] = encode(xyz, tets, (7 << 5) | 2 | 4 | 8, cls=cls, tri=tri, seg=seg)
        seeds[f"grid{n}_cancel"] = encode(xyz, tets, (4 << 5) | 16, cancel=3)
        xyz_t, tets_t = grid(n, taper=0.5)
        seeds[f"grid{n}_taper_raw"] = encode(xyz_t, tets_t, 3 << 5, raw=True)
        params = [(1, 1), (2, 45.0), (3, 1), (4, 5), (5, 1e-3), (6, 0.25), (7, 0), (8, 1.5), (9, 1.0), (10, 0), (11, 0)]
        seeds[f"grid{n}_params"] = encode(xyz, tets, 3 << 5, params=params)
        seeds[f"grid{n}_quadratic"] = encode(xyz, tets, 3 << 5, params=[(3, 2), (4, 3)])
        # Key 15 (no parameter): the tets split among up to 3 volumes (hb_set_tet_volumes).
        seeds[f"grid{n}_volumes"] = encode(xyz, tets, (3 << 5) | 2 | 4 | 8, params=[(15, 5)], cls=cls, tri=tri, seg=seg)
    # Huge extents, hex size 1: the fine grid's node count wraps int64 (issue 21); the blocks
    # stage must refuse it (HB_ERR_OUT_OF_MEMORY, "would need"), not write past a short array.
    box_xyz, box_tets = grid(1)
    for name, ext in (("box_hex_grid_wraps", (214284.0, 16721980.0, 5148019.0)),
                      ("box_hex_grid_2p64", (1048575.0, 1048575.0, 16777215.0))):
        scaled = [tuple(p[r] * ext[r] for r in range(3)) for p in box_xyz]
        seeds[name] = encode(scaled, box_tets, 3 << 5, params=[(6, 1.0)], raw=True)
    for name, data in seeds.items():
        with open(os.path.join(out, name + ".bin"), "wb") as f:
            f.write(data)
    print(f"{len(seeds)} seeds in {out}")


if __name__ == "__main__":
    main()
