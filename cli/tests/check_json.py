"""Checks a report of the hexblocks tool: it parses, and names tets (num_tets > 0).
Usage: check_json.py REPORT.json [field]   ('field': the field stage ran, or was reported
as not implemented)."""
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
print("report ok:", report["num_tets"], "tets, stopped after", report["stopped_after"])
