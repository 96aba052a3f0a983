"""Test (6): the loader's routes. Without it, the stock Gmsh cannot load the plugin; with it,
through the PLT route (LD_PRELOAD), the constructor route (HB_GMSH_LOADER_EAGER=1, also with a
':'-separated $GMSHPLUGINSHOME) and the link route (the C++ test)."""
import os
import shutil

from hbtest import check, run

src = os.environ["HB_TEST_SRC"]
plugins = os.environ["GMSHPLUGINSHOME"]
loader = os.environ["HB_GMSH_LOADER"]
gmsh_exe = shutil.which("gmsh") or "/usr/bin/gmsh"
with open("probe.geo", "w") as f:
    f.write('Printf(StrCat("HB_ENV [", GetEnv("HEXBLOCKS_GMSH_PLUGIN"), "]"));\n'
            "Plugin(HexBlocks).Stage = 1;\n")

env = {"GMSHPLUGINSHOME": plugins, "LD_PRELOAD": ""}
rc, log = run([gmsh_exe, "probe.geo", "-"], "plain.log", env)
check("Unknown option 'Stage' or plugin 'HexBlocks'" in log, "stock gmsh alone: plugin not available")

env = {"GMSHPLUGINSHOME": plugins, "LD_PRELOAD": loader}
rc, log = run([gmsh_exe, "probe.geo", "-"], "preload.log", env)
check(rc == 0 and "Unknown" not in log and "HB_ENV [0." in log, "LD_PRELOAD route: plugin registered")

env = {"GMSHPLUGINSHOME": "/nonexistent:" + plugins, "LD_PRELOAD": loader, "HB_GMSH_LOADER_EAGER": "1"}
rc, log = run([gmsh_exe, "probe.geo", "-"], "eager.log", env)
check(rc == 0 and "Unknown" not in log and "multiply defined" not in log,
      "constructor route with a ':'-separated GMSHPLUGINSHOME: plugin registered once")

rc, log = run([os.environ["HB_GMSH_WRAPPER"], "probe.geo", "-"], "wrapper.log")
check(rc == 0 and "Unknown" not in log, "hexblocks-gmsh wrapper: plugin registered")
check(os.path.dirname(loader) != plugins, "the loader is not in the plugin directory")
check(sorted(os.listdir(plugins)) == ["HexBlocks.so"], "the plugin directory holds only HexBlocks.so")
