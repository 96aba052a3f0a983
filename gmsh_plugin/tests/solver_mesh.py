"""Checks that the current Gmsh model holds a hex mesh a solver can use, written independently of
the plugin: hexahedra only in the volumes, boundary quadrangles (faces of exactly one hexahedron,
sharing its nodes) on every surface, hexahedron edges as lines on every curve, a node on every
point, the physical groups holding them, no tetrahedron or triangle left."""
from hbtest import check

HEX_FACES = [(0, 3, 2, 1), (0, 1, 5, 4), (0, 4, 7, 3), (1, 2, 6, 5), (2, 3, 7, 6), (4, 5, 6, 7)]
HEX_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
# Gmsh element types: 1 line, 2 triangle, 3 quadrangle, 4 tetrahedron, 5 hexahedron, 15 point,
# and their second-order kin (8 line3, 10 quad9, 12 hex27, 16 quad8, 17 hex20).
LINE, QUAD, HEX, POINT = {1, 8}, {3, 10, 16}, {5, 12, 17}, {15}


def elements(dim, tag):
    """{type: [node tuples]} of one entity."""
    import gmsh
    types, _, nodes = gmsh.model.mesh.getElements(dim, tag)
    out = {}
    for t, ns in zip(types, nodes):
        n = gmsh.model.mesh.getElementProperties(int(t))[3]
        out[int(t)] = [tuple(int(v) for v in ns[k:k + n]) for k in range(0, len(ns), n)]
    return out


def hex_faces_and_edges(hexes):
    """Faces (as node sets) with their hex count, and edges (as node sets), of first-order corners."""
    faces, edges = {}, set()
    for h in hexes:
        for f in HEX_FACES:
            key = frozenset(h[i] for i in f)
            faces[key] = faces.get(key, 0) + 1
        for a, b in HEX_EDGES:
            edges.add(frozenset((h[a], h[b])))
    return faces, edges


def feature(dim, tag):
    """A curve between two surfaces, or a point where three curves meet: not a seam of a closed
    surface or the seam's end on a circle, where the hex mesh has no edge or node of its own."""
    import gmsh
    up = set(gmsh.model.getAdjacencies(dim, tag)[0])
    return len(up) >= (2 if dim == 1 else 3)


def interface_faces(hexes_of):
    """The faces two hexahedra of different volumes share: {volume pair: set of node sets}."""
    owner, out = {}, {}
    for v, hexes in hexes_of.items():
        for h in hexes:
            for f in HEX_FACES:
                key = frozenset(h[i] for i in f)
                if key in owner and owner[key] != v:
                    out.setdefault(tuple(sorted((owner[key], v))), set()).add(key)
                owner[key] = v
    return out


def check_solver_mesh(what, volumes, order=1, saved=False):
    """volumes: the volume tags that must hold the hexahedra; saved: the model was read from a
    file, which holds the curves' and points' elements only where they are in a physical group
    (Mesh.SaveAll = 0). Feature curves and corners must hold lines and a node, every other curve
    and point may. A surface between two of the volumes must hold the faces their hexahedra
    share, and only those. Returns the number of hexahedra."""
    import gmsh
    ents = gmsh.model.getEntities()
    check(sorted(t for d, t in ents if d == 3) == sorted(volumes),
          "%s: the volumes are the model's own %s (no volume added)" % (what, volumes))
    hexes, hexes_of = [], {}
    for v in volumes:
        e = elements(3, v)
        check(set(e) and set(e) <= HEX and len(e) == 1,
              "%s: volume %d holds hexahedra only (types %s)" % (what, v, sorted(e)))
        for t in e:
            hexes_of[v] = [h[:8] for h in e[t]]
            hexes += hexes_of[v]
    faces, edges = hex_faces_and_edges(hexes)
    boundary = {f for f, n in faces.items() if n == 1}
    between = interface_faces(hexes_of)
    quads = []
    simplices = [(d, t) for d, t in ents if set(elements(d, t)) & {2, 4, 9, 11}]
    check(not simplices, "%s: no triangle or tetrahedron on any entity %s" % (what, simplices))
    for d, t in ents:
        e = elements(d, t)
        if d == 2:
            q = [x[:4] for ty in e for x in e[ty]]
            check(q and set(e) <= QUAD, "%s: surface %d holds %d quadrangles only" % (what, t, len(q)))
            pair = tuple(sorted(int(x) for x in gmsh.model.getAdjacencies(2, t)[0]))
            if len(pair) == 2:
                check(all(frozenset(x) in between.get(pair, ()) for x in q),
                      "%s: every quadrangle of surface %d is a face the hexahedra of volumes %s share"
                      % (what, t, pair))
            else:
                check(all(frozenset(x) in boundary for x in q),
                      "%s: every quadrangle of surface %d is a boundary face of a hexahedron" % (what, t))
            quads += q
        elif d == 1 and (e or (not saved and feature(d, t))):
            lines = [x[:2] for ty in e for x in e[ty]]
            check(lines and set(e) <= LINE and all(frozenset(x) in edges for x in lines),
                  "%s: curve %d holds %d lines, each an edge of a hexahedron" % (what, t, len(lines)))
        elif d == 0 and (e or (not saved and feature(d, t))):
            check(len(e.get(15, [])) == 1, "%s: point %d holds its corner node" % (what, t))
    inner = sum(len(f) for f in between.values())
    check(len(quads) == len(boundary) + inner and len(set(frozenset(q) for q in quads)) == len(quads),
          "%s: the %d quadrangles are the hexahedra's %d boundary faces and %d faces between "
          "volumes, each once" % (what, len(quads), len(boundary), inner))
    if order == 1:
        used = set(v for h in hexes for v in h)
        tags = set(int(x) for x in gmsh.model.mesh.getNodes()[0])
        check(tags == used, "%s: the %d nodes are the hexahedra's %d (shared, none left over)"
              % (what, len(tags), len(used)))
    want = {1: 5, 2: 12}[order]
    check(all(set(elements(3, v)) == {want} for v in volumes),
          "%s: hexahedra of order %d (type %d)" % (what, order, want))
    return len(hexes)


def check_groups(what, groups):
    """groups: {(dim, name): expected entity tags or None for 'any'}: each group has elements."""
    import gmsh
    names = {(d, gmsh.model.getPhysicalName(d, t)): t for d, t in gmsh.model.getPhysicalGroups()}
    for (dim, name), ents in groups.items():
        check((dim, name) in names, "%s: physical group %d '%s' exists" % (what, dim, name))
        got = sorted(int(e) for e in gmsh.model.getEntitiesForPhysicalGroup(dim, names[(dim, name)]))
        if ents is not None:
            check(got == sorted(ents), "%s: group '%s' is on entities %s (%s)" % (what, name, ents, got))
        want = HEX if dim == 3 else QUAD
        n = sum(len(x) for e in got for ty, x in elements(dim, e).items() if ty in want)
        check(n > 0, "%s: group '%s' holds %d %s" % (what, name, n, "hexahedra" if dim == 3 else "quadrangles"))
