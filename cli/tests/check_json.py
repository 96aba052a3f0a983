"""Checks a report of the hexblocks tool: it parses, and names tets (num_tets > 0).
Usage: check_json.py REPORT.json [field|hexes]   ('field': the field stage ran, or was
reported as not implemented; 'hexes': the whole pipeline ran and wrote a valid hex mesh)."""
import json
import sys

with open(sys.argv[1], encoding="utf-8") as f:
    report = json.load(f)
assert report["num_tets"] > 0, "num_tets is not positive"
assert report["input"]["num_tets"] == report["num_tets"]
assert isinstance(report["stages"], list)
if len(sys.argv) > 2 and sys.argv[2] == "field":
    names = {s["name"]: s["status"] for s in report["stages"]}
    if report["stop_reason"] == "not_implemented":
        assert "not implemented yet" in report["stop_message"], report["stop_message"]
    else:
        assert names.get("field") == "ok", names
if len(sys.argv) > 2 and sys.argv[2] == "hexes":
    blocks = report["blocks"]
    assert report["stopped_after"] == "blocks", report["stopped_after"]
    assert blocks["num_hexes"] > 0 and blocks["num_blocks"] > 0, blocks
    assert blocks["inverted_hexes"] == 0 and blocks["min_scaled_jacobian"] > 0, blocks
    assert blocks["volume_error"] < 0.01, blocks
    print("hexes ok:", blocks["num_hexes"], "hexes in", blocks["num_blocks"], "blocks, min SJ",
          blocks["min_scaled_jacobian"])
print("report ok:", report["num_tets"], "tets, stopped after", report["stopped_after"])
