"""Test (4): the GUI under xvfb-run: run the plugin in a GUI session and keep a screenshot."""
import os
import re
import shutil
import sys

from hbtest import check, copy_here, run

sys.path.insert(0, os.path.join(os.environ["HB_TEST_SRC"], "..", "..", "cli", "tests"))
from pngread import read_png  # noqa: E402 (the CLI tests' PNG reader)

xvfb = os.environ.get("HB_XVFB_RUN") or shutil.which("xvfb-run")
if not xvfb or not os.path.exists(xvfb):
    print("SKIP: xvfb-run is not available")
    raise SystemExit(77)
name = copy_here(os.path.join(os.environ["HB_TEST_SRC"], "gui.geo"))
if os.path.exists("shot.png"):
    os.remove("shot.png")
rc, log = run([xvfb, "-a", "-s", "-screen 0 1280x1024x24", os.environ["HB_GMSH_WRAPPER"], name],
              "gui.log", timeout=300)
check(rc == 0, "gmsh GUI exited with 0 (got %d)" % rc)
check("Done running Plugin(HexBlocks)" in log, "the plugin ran in the GUI session")
check(not [l for l in log.splitlines() if l.startswith("Error")], "no error message")
check(os.path.exists("shot.png"), "the screenshot exists: %s" % os.path.abspath("shot.png"))

# Decode the PNG and count the distinct sampled rows: not a blank picture.
w, h, bpp, rows = read_png("shot.png")
colours = set(rows[y] for y in range(0, h, 7))
check(w >= 200 and h >= 200 and len(colours) > 10,
      "a %dx%d picture with content (%d distinct sampled rows)" % (w, h, len(colours)))
views = [int(x) for x in re.findall(r"HB_NUM_VIEWS (\d+)", log)]
visible = [int(x) for x in re.findall(r"HB_VISIBLE_VIEWS (\d+)", log)]
check(views and views[0] >= 4 and visible == [0],
      "the %s views exist and are hidden (%s visible): the hex mesh shows first" % (views, visible))
