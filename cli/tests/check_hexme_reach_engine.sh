#!/usr/bin/env bash
# Every CAD file of ../shared/data/hexme/ reaches the engine at the tool's default size: Gmsh
# meshes it (retrying as the tool does) and the field stage runs on the tets (issue 20).
# Usage: check_hexme_reach_engine.sh EXE HEXME_DIR WORKDIR. Exit 77 (skipped) without the data.
set -u
exe=$1 dir=$2 work=$3
if [ ! -d "$dir" ]; then
  echo "skipped: $dir is absent"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failed=0 count=0 t0=$(date +%s)
for f in "$dir"/*.step "$dir"/*.stp "$dir"/*.geo; do
  [ -e "$f" ] || continue
  base=$(basename "${f%.*}")
  count=$((count + 1))
  s=$(date +%s)
  "$exe" "$f" --stage field --threads 1 --quiet --json -o "$base" > "$base.log" 2>&1
  rc=$?
  # The report says the field stage ran ("field" ok), not only that the tool exited 0.
  if [ "$rc" -ne 0 ] || ! python3 -c 'import json,sys; r=json.load(open(sys.argv[1]));
s={x["name"]: x["status"] for x in r["stages"]}; sys.exit(0 if r["num_tets"] > 0 and s.get("field") == "ok" else 1)' "$base.json" 2> /dev/null; then
    echo "FAIL: $base (exit $rc):"
    cat "$base.log"
    failed=$((failed + 1))
  else
    echo "ok: $base, $(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["num_tets"])' "$base.json") tets, $(( $(date +%s) - s )) s"
  fi
done
echo "$((count - failed)) of $count CAD files reached the field stage in $(( $(date +%s) - t0 )) s"
[ "$count" -gt 0 ] && [ "$failed" -eq 0 ]
