"""Helpers shared by the Gmsh plugin tests (standard library only)."""
import math
import os
import re
import shutil
import subprocess
import sys

NI_RE = re.compile(r"the (\w+) stage is not implemented")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)
    print("ok:", msg)


def run(cmd, log_name, env=None, timeout=600):
    """Runs cmd, stores stdout+stderr in log_name, returns (returncode, text)."""
    e = dict(os.environ)
    if env:
        e.update(env)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=e, timeout=timeout)
    text = p.stdout.decode("utf-8", "replace")
    with open(log_name, "w") as f:
        f.write(text)
    return p.returncode, text


def copy_here(path):
    """Gmsh resolves the paths of a .geo's Save commands against the .geo's directory."""
    dst = os.path.join(os.getcwd(), os.path.basename(path))
    shutil.copyfile(path, dst)
    return os.path.basename(path)


def not_implemented_stage(log):
    """Name of the stage the plugin reported as not implemented, or None."""
    m = NI_RE.search(log)
    return m.group(1) if m else None


def stages_done(requested, log):
    """Stages (1 field .. 4 blocks) that must have run, from the plugin's warning."""
    ni = not_implemented_stage(log)
    order = ["field", "smooth", "graph", "blocks"]
    return order.index(ni) if ni in order else requested


def parse_msh(path):
    """Minimal MSH 4.1 ASCII reader: node count, and elements per (dim, tag, type)."""
    with open(path) as f:
        lines = f.read().split("\n")
    out = {"nodes": 0, "elements": {}, "views": []}
    i = 0
    while i < len(lines):
        s = lines[i].strip()
        if s == "$Nodes":
            out["nodes"] = int(lines[i + 1].split()[1])
        elif s == "$Elements":
            nb = int(lines[i + 1].split()[0])
            j = i + 2
            for _ in range(nb):
                dim, tag, typ, n = map(int, lines[j].split())
                out["elements"][(dim, tag, typ)] = n
                j += 1 + n
            i = j
            continue
        elif s in ("$NodeData", "$ElementData"):
            j = i + 1
            ns = int(lines[j]); name = lines[j + 1].strip().strip('"'); j += 1 + ns
            nr = int(lines[j]); j += 1 + nr
            ni = int(lines[j]); ints = [int(lines[j + 1 + k]) for k in range(ni)]; j += 1 + ni
            ncomp, count = ints[1], ints[2]
            data = {}
            for k in range(count):
                v = lines[j + k].split()
                data[int(v[0])] = [float(x) for x in v[1:]]
            out["views"].append({"kind": s[1:], "name": name, "ncomp": ncomp, "data": data})
            i = j + count
            continue
        i += 1
    return out


def count_type(msh, typ, dim=None):
    return sum(n for (d, t, ty), n in msh["elements"].items() if ty == typ and (dim is None or d == dim))


def check_frames(vectors, what):
    """vectors: three lists of 3-vectors per node; checks an orthonormal frame at each node."""
    worst = 0.0
    for a, b, c in zip(*vectors):
        for u in (a, b, c):
            worst = max(worst, abs(math.sqrt(sum(x * x for x in u)) - 1))
        for u, v in ((a, b), (a, c), (b, c)):
            worst = max(worst, abs(sum(x * y for x, y in zip(u, v))))
        cross = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        worst = max(worst, max(abs(x - y) for x, y in zip(cross, c)))  # right-handed: a x b = c
    check(worst < 1e-6, "%s: right-handed orthonormal frame at every node (worst deviation %.1e)"
          % (what, worst))
