"""Test (8): Ctrl-C (SIGINT) while the engine runs cancels HexBlocks, not gmsh: one error message,
the model unchanged (with ExitOnError = 0 the script goes on and saves no hexahedra; by default
a batch gmsh would stop there, see test_solver_mesh.py), well before the stage would end.
Gmsh 4.8.4 has no abort signal a plugin could see (README.md, "Cancelling")."""
import os
import signal
import subprocess
import time

from hbtest import check, count_type, fail, parse_msh

GEO = """SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0.035;
Mesh.MeshSizeMax = 0.035;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 0.5};
Mesh 3;
Plugin(HexBlocks).Stage = 4;
Plugin(HexBlocks).NumThreads = 2;
Plugin(HexBlocks).SmoothIterations = 100000;
Plugin(HexBlocks).ExitOnError = 0;
Plugin(HexBlocks).Run;
Save "after.msh";
"""
with open("sigint.geo", "w") as f:
    f.write(GEO)

p = subprocess.Popen([os.environ["HB_GMSH_WRAPPER"], "sigint.geo", "-"], stdout=subprocess.PIPE,
                     stderr=subprocess.STDOUT)
out = b""
sent = None
deadline = time.time() + 300
while time.time() < deadline:
    chunk = os.read(p.stdout.fileno(), 65536)
    if not chunk:
        break
    out += chunk
    if sent is None and b"HexBlocks: smooth stage..." in out:
        # At once: on an idle machine these 50k tets smooth in 0.4 s (52 iterations), so a
        # delay here would let the stage end first; the callback runs every iteration.
        p.send_signal(signal.SIGINT)
        sent = time.time()
rc = p.wait(timeout=120)
ended = time.time()
log = out.decode("utf-8", "replace").replace("\r", "\n")
with open("sigint.log", "w") as f:
    f.write(log)
if sent is None:
    fail("the smoothing stage never started (see sigint.log)")
print("info: gmsh exited with %d, %.2f s after SIGINT" % (rc, ended - sent))
check("cancelled by Ctrl-C (SIGINT) during the smooth stage" in log, "the plugin reports the cancellation")
check("the model is unchanged" in log, "the model is left unchanged")
check("Done running Plugin(HexBlocks)" in log or os.path.exists("after.msh"),
      "gmsh itself went on after the cancelled run")
check(os.path.exists("after.msh"), "the script went on to its Save")
msh = parse_msh("after.msh")
check(count_type(msh, 5) == 0 and count_type(msh, 4) > 0,
      "no hexahedra saved, the %d tetrahedra are there" % count_type(msh, 4))
check(ended - sent < 30, "cancelled promptly (%.2f s)" % (ended - sent))
print("sigint test passed")
