"""The parts of an MSH 4.1 ASCII file the CLI checks read, without Gmsh."""


def read_msh41(path):
    """(physical names {(dim, tag): name}, node coordinate strings [(x, y, z)] in node order,
    element blocks [(dim, entity tag, element type, [node tuples])])."""
    lines = open(path).read().split("\n")
    i = lines.index("$PhysicalNames")
    names = {}
    for k in range(int(lines[i + 1])):
        dim, tag, name = lines[i + 2 + k].split(" ", 2)
        names[(int(dim), int(tag))] = name.strip('"')
    i = lines.index("$Nodes")
    nn = int(lines[i + 1].split()[1])
    coords = [tuple(lines[i + 3 + nn + k].split()) for k in range(nn)]  # one block of nn nodes
    i = lines.index("$Elements")
    j, blocks = i + 2, []
    for _ in range(int(lines[i + 1].split()[0])):
        dim, tag, typ, n = map(int, lines[j].split())
        blocks.append((dim, tag, typ, [tuple(int(x) for x in lines[j + 1 + k].split()[1:]) for k in range(n)]))
        j += 1 + n
    return names, coords, blocks


def read_entity_groups(path):
    """{(dim, entity tag): [physical tags]} of the surface and volume entities of an MSH 4.1 file
    (the tool writes neither points nor curves)."""
    lines = open(path).read().split("\n")
    i = lines.index("$Entities")
    counts = [int(x) for x in lines[i + 1].split()]
    out, k = {}, i + 2
    for dim in (2, 3):
        for _ in range(counts[dim]):
            f = lines[k].split()
            n = int(f[7])
            out[(dim, int(f[0]))] = [int(x) for x in f[8:8 + n]]
            k += 1
    return out
