"""Test (3c): a Gmsh mesh with a zero-volume sliver between boundary faces (the CLI's
cli/tests/data/box_sliver.msh) runs, and the plugin warns that the engine removed it, with the
count, as the CLI does."""
import sys

from gmshapi import gmsh, run_plugin
from hbtest import check

gmsh.initialize()
gmsh.open(sys.argv[1])
ok, log = run_plugin(Stage=1)
check(ok, "the field stage runs on the mesh with a sliver")
needle = "HexBlocks: 1 zero-volume tets between boundary faces (flat slivers from the mesher) were removed"
check(any(line.startswith("Warning") and needle in line for line in log.splitlines()),
      "the plugin warns that 1 sliver was removed")
gmsh.finalize()
print("sliver test passed")
