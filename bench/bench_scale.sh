#!/usr/bin/env bash
# The whole pipeline at scale (issue 22): CAD to hexes for a sweepable part, a ring, a stepped
# part and one part that takes the general route, at growing tet counts. Prints per stage the
# seconds (Gmsh's tet meshing inside the tool included), the peak memory (/usr/bin/time -v), the
# block method, and Gmsh's own tet meshing of the same part at the same uniform size
# (gmsh -3, one thread, .msh written), with the ratio of the whole run to it. Not part of ctest.
#
#   bench/bench_scale.sh [path/to/hexblocks]
#   HB_SCALE_TETS="50000 200000"   target tet counts (--tets), default "50000 200000 1000000"
#   HB_SCALE_THREADS=1             --threads of the tool, default 1
#   HB_SCALE_PARTS="sweep ring"    subset of: sweep ring stepped general
#   HB_SCALE_OUT=dir               where the reports go, default a temporary directory
#   HB_SHARED_DIR=dir              where data/hexme is, default ../shared next to the checkout
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
exe=${1:-$root/build/bin/hexblocks}
[ -x "$exe" ] || { echo "bench_scale: $exe not found; give the tool's path" >&2; exit 2; }
for tool in gmsh python3 /usr/bin/time; do
  command -v "$tool" >/dev/null || { echo "bench_scale: $tool is needed" >&2; exit 2; }
done
sizes=${HB_SCALE_TETS:-50000 200000 1000000}
threads=${HB_SCALE_THREADS:-1}
out=${HB_SCALE_OUT:-$(mktemp -d /tmp/hexblocks_scale.XXXXXX)}
mkdir -p "$out"
# The stepped part (HexMe s07, the notch) and the general-route part (HexMe s05, a cube with a
# spherical cavity: the tet split) come from the shared HexMe data.
hexme=${HB_SHARED_DIR:-$root/../shared}/data/hexme
declare -A part=(
  [sweep]="$here/scale/sweep.geo" [ring]="$here/scale/ring.geo" [stepped]="$hexme/s07o_notch.geo"
  [general]="$hexme/s05o_cube_sphere.geo")

rows=()
for name in ${HB_SCALE_PARTS:-sweep ring stepped general}; do
  file=${part[$name]}
  [ -f "$file" ] || { echo "bench_scale: $file not found; $name skipped" >&2; continue; }
  for n in $sizes; do
    prefix="$out/${name}_$n"
    /usr/bin/time -v "$exe" "$file" --tets "$n" --threads "$threads" --json --quiet -o "$prefix" \
      >"$prefix.stdout" 2>"$prefix.time"
    rc=$?
    if [ ! -f "$prefix.json" ]; then
      echo "bench_scale: $name at $n tets: exit $rc, no report: $(grep -v '^\s' "$prefix.time" | head -n1)" >&2
      continue
    fi
    # Gmsh alone at the size the tool used (its report's input.mesh_size).
    h=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["input"]["mesh_size"] or "")' "$prefix.json")
    gmsh_s=""
    if [ -n "$h" ]; then
      cat >"$prefix.gmsh.geo" <<GEO
Merge "$file";
General.NumThreads = 1;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeMin = $h;
Mesh.MeshSizeMax = $h;
GEO
      start=$(date +%s.%N)
      gmsh "$prefix.gmsh.geo" -3 -o "$prefix.gmsh.msh" >"$prefix.gmsh.log" 2>&1
      gmsh_s=$(python3 -c "print($(date +%s.%N) - $start)")
      rm -f "$prefix.gmsh.msh"
    fi
    rows+=("$prefix|$name|$gmsh_s")
  done
done

python3 - "${rows[@]}" <<'PY'
import json, re, sys
cols = ["part", "tets", "method", "gmsh_cli_s", "field_s", "smooth_s", "graph_s", "blocks_s", "outputs_s",
        "total_s", "peak_MB", "B/tet", "hexes", "gmsh_alone_s", "ratio"]
table = []
for arg in sys.argv[1:]:
    prefix, name, gmsh_s = arg.split("|")
    r = json.load(open(prefix + ".json"))
    st = {s["name"]: s for s in r["stages"]}
    def secs(k):
        s = st.get(k)
        if not s or s["status"] != "ok":
            return None
        return s["seconds_engine"] if s["seconds_engine"] is not None else s["seconds"]
    wall = None
    peak_kb = None
    for line in open(prefix + ".time"):
        m = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", line)
        if m:
            wall = int(m.group(1) or 0) * 3600 + int(m.group(2)) * 60 + float(m.group(3))
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", line)
        if m:
            peak_kb = int(m.group(1))
    tets = r["num_tets"]
    staged = sum(v for v in (r["input"]["seconds"], *(secs(k) for k in ("field", "smooth", "graph", "blocks"))) if v)
    g = float(gmsh_s) if gmsh_s else None
    f = lambda v, fmt: "-" if v is None else format(v, fmt)
    table.append([name, str(tets), str(r["blocks"].get("method")), f(r["input"]["seconds"], ".2f"),
                  f(secs("field"), ".2f"), f(secs("smooth"), ".2f"), f(secs("graph"), ".2f"), f(secs("blocks"), ".2f"),
                  f(None if wall is None else wall - staged, ".2f"), f(wall, ".2f"),
                  f(None if peak_kb is None else peak_kb / 1024, ".0f"),
                  f(None if peak_kb is None else peak_kb * 1024 / tets, ".0f"), str(r["blocks"].get("num_hexes")),
                  f(g, ".2f"), f(None if not g or wall is None else wall / g, ".1f")])
w = [max(len(c), *(len(t[i]) for t in table)) if table else len(c) for i, c in enumerate(cols)]
print("  ".join(c.rjust(x) for c, x in zip(cols, w)))
for t in table:
    print("  ".join(v.rjust(x) for v, x in zip(t, w)))
PY
echo "reports in $out"
