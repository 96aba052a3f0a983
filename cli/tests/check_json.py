"""Checks a report of the hexblocks tool: it parses, and names tets (num_tets > 0).
Usage: check_json.py REPORT.json [field|hexes|ball|remeshed ...]   ('field': the field stage ran, or
was reported as not implemented; 'hexes': the whole pipeline ran and wrote a valid hex mesh;
'remeshed': a CAD file too coarse for a frame field was meshed at the part's default sizes
(3000-30000 tets), with a
warning; 'ball': the input is a ball, so its block complex has V - E + F - B = 1)."""
import json
import sys

with open(sys.argv[1], encoding="utf-8") as f:
    report = json.load(f)
assert report["num_tets"] > 0, "num_tets is not positive"
assert report["input"]["num_tets"] == report["num_tets"]
assert isinstance(report["stages"], list)
# Every parameter of the library is reported, the last key added too (the default runs: 48).
assert report["parameters"].get("intervals_per_turn") == 48, report["parameters"]
modes = sys.argv[2:]
if "field" in modes:
    names = {s["name"]: s["status"] for s in report["stages"]}
    if report["stop_reason"] == "not_implemented":
        assert "cannot handle this model yet" in report["stop_message"], report["stop_message"]
    else:
        assert names.get("field") == "ok", names
if "remeshed" in modes:
    assert 3000 <= report["num_tets"] <= 30000, report["num_tets"]
    assert any("too few for a good frame field" in w for w in report["warnings"]), report["warnings"]
    assert report["input"]["meshing"].startswith("default sizes"), report["input"]
    assert report["input"]["mesh_size"] > 0, report["input"]
if "hexes" in modes:
    blocks = report["blocks"]
    assert report["stopped_after"] == "blocks", report["stopped_after"]
    assert blocks["num_hexes"] > 0 and blocks["num_blocks"] > 0, blocks
    assert blocks["inverted_hexes"] == 0 and blocks["min_scaled_jacobian"] > 0, blocks
    assert blocks["volume_error"] < 0.01, blocks
    assert blocks["rejected_blocks"] is None, blocks
    print("hexes ok:", blocks["num_hexes"], "hexes in", blocks["num_blocks"], "blocks, min SJ",
          blocks["min_scaled_jacobian"])
if "ball" in modes:
    # The block complex of a ball: V - E + F - B = 1 (Euler characteristic), whatever the blocks.
    blocks = report["blocks"]
    v, e, f, b = (blocks[k] for k in ("num_block_vertices", "num_block_edges", "num_block_faces", "num_blocks"))
    assert v >= 8 and e >= 12 and f >= 6 and v - e + f - b == 1, blocks
    print("ball ok: V %d E %d F %d B %d" % (v, e, f, b))
print("report ok:", report["num_tets"], "tets, stopped after", report["stopped_after"])
