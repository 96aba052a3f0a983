#!/usr/bin/env python3
"""cli_msh_self_check: .msh files that contradict themselves are refused with the line
(cli/msh_self_check.cpp), where Gmsh 4.8 would silently keep the last copy of a node id or the
first elements only. Usage: check_msh_self.py HEXBLOCKS GMSH GEO WORKDIR
"""
import os
import re
import subprocess
import sys

exe, gmsh, geo, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
failures = []


def mesh(fmt):
    path = os.path.join(work, f"box_{fmt}.msh")
    subprocess.run([gmsh, "-3", geo, "-clmax", "2", "-format", fmt, "-o", path], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(path) as f:
        return f.read().split("\n")


def expect(name, lines, rc, pattern):
    path = os.path.join(work, name + ".msh")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    r = subprocess.run([exe, path, "--stage", "field", "--quiet", "-o", os.path.join(work, "out_" + name)],
                       capture_output=True, text=True)
    ok = r.returncode == rc and re.search(pattern, r.stderr)
    print(f"{name}: exit {r.returncode}, {r.stderr.strip()!r}: {'ok' if ok else 'WRONG'}")
    if not ok:
        failures.append(name)


def section(lines, name):
    return lines.index("$" + name) + 1


# MSH 2.2: a node id defined twice (the second copy at (5, 5, 5)), an $Elements count 3 short.
v2 = mesh("msh22")
n = section(v2, "Nodes")
dup = v2[: n] + [str(int(v2[n]) + 1)] + v2[n + 1:]
dup.insert(n + 2, "1 5 5 5")
expect("dup_node_v22", dup, 1, r"line \d+: node 1 is defined twice \(first at line \d+\)")
e = section(v2, "Elements")
short = list(v2)
short[e] = str(int(v2[e]) - 3)
expect("short_elements_v22", short, 1, r"line \d+: \$Elements: the count says \d+, \d+ lines follow")
expect("intact_v22", v2, 0, r"^$")

# MSH 4.1: the last node block's last tag repeats its first; the tet block 3 elements short.
v4 = mesh("msh41")
n = section(v4, "Nodes")
blocks = int(v4[n].split()[0])
i = n + 1
for b in range(blocks):
    count = int(v4[i].split()[3])
    first_tag, last_tag = i + 1, i + count
    i += 1 + 2 * count
dup4 = list(v4)
dup4[last_tag] = v4[first_tag]
expect("dup_node_v41", dup4, 1, r"line \d+: node \d+ is defined twice")
e = section(v4, "Elements")
short4 = list(v4)
head = v4[e].split()
i = e + 1
while v4[i].split()[2] != "4":  # element type 4: tetrahedra
    i += 1 + int(v4[i].split()[3])
block = v4[i].split()
block[3] = str(int(block[3]) - 3)
head[1] = str(int(head[1]) - 3)
short4[e], short4[i] = " ".join(head), " ".join(block)
expect("short_elements_v41", short4, 1, r"line \d+: \$Elements: 3 lines follow the last of its \d+ blocks")
expect("intact_v41", v4, 0, r"^$")

sys.exit(1 if failures else 0)
