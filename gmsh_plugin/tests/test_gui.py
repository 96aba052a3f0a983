"""Test (4): the GUI under xvfb-run: run the plugin in a GUI session and keep a screenshot."""
import os
import shutil
import struct
import zlib

from hbtest import check, copy_here, run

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

# Decode the PNG (8-bit RGB(A), no interlace) and count the colours: not a blank picture.
with open("shot.png", "rb") as f:
    png = f.read()
check(png[:8] == b"\x89PNG\r\n\x1a\n", "a PNG file (%d bytes)" % len(png))
pos, idat, w, h, ctype = 8, b"", 0, 0, 2
while pos < len(png):
    n, kind = struct.unpack(">I4s", png[pos:pos + 8])
    body = png[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
bpp = 4 if ctype == 6 else 3
stride = 1 + w * bpp
colours = set()
for y in range(0, h, 7):  # filtered rows still differ when the picture does
    colours.add(raw[y * stride:(y + 1) * stride])
check(w >= 200 and h >= 200 and len(colours) > 10,
      "a %dx%d picture with content (%d distinct sampled rows)" % (w, h, len(colours)))
views = [int(x) for x in __import__("re").findall(r"HB_NUM_VIEWS (\d+)", log)]
visible = [int(x) for x in __import__("re").findall(r"HB_VISIBLE_VIEWS (\d+)", log)]
check(views and views[0] >= 4 and visible == [0],
      "the %s views exist and are hidden (%s visible): the hex mesh shows first" % (views, visible))
