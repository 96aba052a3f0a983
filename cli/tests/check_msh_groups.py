"""Checks that the tool's .msh keeps the input's physical groups: each NAME=DIM:COUNT argument
names a group of that dimension on COUNT entities, every one holding elements (quads for
surfaces, hexes for volumes), and no group named after the tool's own scheme (surface_N,
volume_N) is left. Arguments: the .msh file, then the NAME=DIM:COUNT checks."""
import sys

from msh41 import read_entity_groups, read_msh41

path = sys.argv[1]
names, _, blocks = read_msh41(path)
groups = read_entity_groups(path)
held = {(d, t): len(es) for d, t, ty, es in blocks}
assert not [n for n in names.values() if n.startswith(("surface_", "volume_"))], names
for spec in sys.argv[2:]:
    name, rest = spec.split("=")
    dim, count = (int(x) for x in rest.split(":"))
    tags = [t for (d, t), n in names.items() if d == dim and n == name]
    assert len(tags) == 1, "group %s of dimension %d: %s" % (name, dim, names)
    ents = [e for (d, e), phys in groups.items() if d == dim and tags[0] in phys]
    assert len(ents) == count and all(held.get((dim, e), 0) > 0 for e in ents), \
        "group %s: entities %s (expected %d, each with elements)" % (name, ents, count)
    print("ok: group %s (dimension %d) on %d entities, %d elements" % (name, dim, count, sum(held[(dim, e)] for e in ents)))
