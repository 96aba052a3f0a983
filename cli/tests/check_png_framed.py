"""Checks that a picture frames its model: every pixel of its 3-pixel border has the background
colour (the top-left pixel's), and the model (pixels of another colour) is in it.
Argument: the .png file (8-bit RGB or RGBA, not interlaced)."""
import sys

from pngread import read_png

w, h, bpp, rows = read_png(sys.argv[1])


def pixel(x, y):
    return rows[y][x * bpp:x * bpp + 3]


bg = pixel(0, 0)
border = [(x, y) for y in range(h) for x in range(w) if min(x, y, w - 1 - x, h - 1 - y) < 3]
touching = [p for p in border if pixel(*p) != bg]
model = sum(1 for y in range(0, h, 4) for x in range(0, w, 4) if pixel(x, y) != bg)
assert model > 100, "no model in the picture (%d pixels)" % model
assert not touching, "the model reaches the border at %d pixels, e.g. %s" % (len(touching), touching[:3])
print("ok: %dx%d picture, the model (%d sampled pixels) inside a background border" % (w, h, model))
