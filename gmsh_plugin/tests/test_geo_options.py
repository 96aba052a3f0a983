"""Test (12): every option of the plugin can be set from a .geo script. The option names and
defaults are read from PluginOptions.cpp, so that a new option is tested as soon as it exists; a
name the .geo parser takes for a keyword (as `Volume' was) makes the script fail. A relative
VTKFile is resolved as the script's Save is."""
import os
import re

from hbtest import check, run

table = open(os.environ["HB_PLUGIN_OPTIONS"]).read()
options = re.findall(r'\{GMSH_FULLRC, "(\w+)", nullptr, ("[^"]*"|[-0-9.]+)', table)
names = [n for n, _ in options]
print("info: options", names)
check(len(options) >= 13 and "VolumeTag" in names and "ExitOnError" in names,
      "the option table lists %d options" % len(options))
lines = ['SetFactory("OpenCASCADE");', "Box(1) = {0, 0, 0, 1, 1, 1};", "Mesh.MeshSizeMax = 0.5;",
         "Mesh 3;"]
for n, v in options:
    # every option at its default, except a quick first stage and no file
    v = {"Stage": "1", "VTKFile": '""'}.get(n, v)
    lines.append("Plugin(HexBlocks).%s = %s;" % (n, v))
lines += ["Plugin(HexBlocks).Run;", 'Printf("HB_OPTIONS_DONE");']
# The script in a directory of its own, run from here: a relative VTKFile goes next to the
# script, as its Save does.
os.makedirs("sub", exist_ok=True)
for f in ("sub/options.vtk", "sub/options.msh", "options.vtk"):
    if os.path.exists(f):
        os.remove(f)
lines[lines.index('Plugin(HexBlocks).VTKFile = "";')] = 'Plugin(HexBlocks).VTKFile = "options.vtk";'
lines.append('Save "options.msh";')
with open("sub/options.geo", "w") as f:
    f.write("\n".join(lines) + "\n")
rc, log = run([os.environ["HB_GMSH_WRAPPER"], "sub/options.geo", "-"], "options.geo.log")
errors = [l for l in log.splitlines() if l.startswith("Error") or "Unknown" in l or "rror" in l]
check(rc == 0 and not errors, "every option set from the .geo without an error (%d, %s)" % (rc, errors))
check("HexBlocks: done (1 of 1 stages)" in log and "HB_OPTIONS_DONE" in log,
      "the plugin ran with Stage = 1 as set, and the script went on")
check(os.path.exists("sub/options.msh") and os.path.exists("sub/options.vtk")
      and not os.path.exists("options.vtk"), "VTKFile and Save both resolved against the script's directory")
print("geo options test passed")
