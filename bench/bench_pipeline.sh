#!/usr/bin/env bash
# Runs the hexblocks tool on the bundled examples and on the HexMe models
# (../shared/data/hexme/*.geo, skipped when absent) at two sizes, and prints one table.
# Not part of ctest.
#
#   bench/bench_pipeline.sh [path/to/hexblocks]
#   HB_BENCH_TETS="4000 16000"   target tet counts (--tets), default "4000 16000"
#   HB_BENCH_STAGE=blocks        stage to stop after, default blocks (as far as it goes)
#   HB_BENCH_ARGS="--threads 2"  more options for every run
#   HB_BENCH_OUT=dir             where the reports go, default a temporary directory
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
exe=${1:-}
if [ -z "$exe" ]; then
  for c in "$root"/../build*/bin/hexblocks "$root"/build*/bin/hexblocks; do
    [ -x "$c" ] && exe=$c && break
  done
fi
if [ -z "$exe" ] || [ ! -x "$exe" ]; then
  echo "bench_pipeline: the hexblocks tool was not found; give its path as the first argument" >&2
  exit 2
fi
command -v python3 >/dev/null || { echo "bench_pipeline: python3 is needed for the table" >&2; exit 2; }
sizes=${HB_BENCH_TETS:-4000 16000}
stage=${HB_BENCH_STAGE:-blocks}
out=${HB_BENCH_OUT:-$(mktemp -d /tmp/hexblocks_bench.XXXXXX)}
mkdir -p "$out"

inputs=()
for f in "$root"/examples/*.geo; do
  case $(basename "$f") in plugin_*) ;; *) inputs+=("$f") ;; esac  # plugin_*.geo need the Gmsh plugin
done
hexme="$root/../shared/data/hexme"
if compgen -G "$hexme/*.geo" >/dev/null; then
  inputs+=("$hexme"/*.geo)
else
  echo "bench_pipeline: $hexme not present; HexMe models skipped" >&2
fi

reports=()
for f in "${inputs[@]}"; do
  name=$(basename "$f" .geo)
  for n in $sizes; do
    prefix="$out/${name}_$n"
    # shellcheck disable=SC2086
    "$exe" "$f" --tets "$n" --stage "$stage" --json --quiet -o "$prefix" ${HB_BENCH_ARGS:-} \
      2>"$prefix.stderr"
    rc=$?
    if [ -f "$prefix.json" ]; then
      reports+=("$prefix.json")
    else
      echo "bench_pipeline: $name at $n tets: exit $rc, no report: $(head -n1 "$prefix.stderr")" >&2
    fi
  done
done

python3 - "${reports[@]}" <<'PY'
import json, os, sys

def num(v, fmt):
    return "-" if v is None else format(v, fmt)

cols = ["model", "tets", "mesh_s", "field_s", "smooth_s", "graph_s", "blocks_s", "peak_MB",
        "E_init", "E_smooth", "iters", "lines", "v3", "v5", "improper", "blocks", "hexes",
        "minSJ", "meanSJ", "valid", "stopped"]
rows = []
for path in sys.argv[1:]:
    with open(path) as f:
        r = json.load(f)
    st = {s["name"]: s for s in r["stages"]}
    def secs(name):
        s = st.get(name)
        if not s or s["status"] != "ok":
            return "-" if not s else "n/a"
        return num(s["seconds_engine"] if s["seconds_engine"] is not None else s["seconds"], ".3f")
    sing, blk, fld = r["singularities"], r["blocks"], r["field"]
    valid = blk.get("valid")
    rows.append([
        os.path.basename(path)[:-5], str(r["num_tets"]), secs("mesh"), secs("field"), secs("smooth"),
        secs("graph"), secs("blocks"), num(r["peak_rss_mb"], ".0f"),
        num(fld["energy_init"], ".4g"), num(fld["energy_smooth"], ".4g"), num(fld["smooth_iterations"], "d"),
        num(sing["lines"], "d"), num(sing["lines_valence3"], "d"), num(sing["lines_valence5"], "d"),
        num(sing["improper_faces"], "d"), num(blk["num_blocks"], "d"), num(blk["num_hexes"], "d"),
        num(blk["min_scaled_jacobian"], ".3f"), num(blk["mean_scaled_jacobian"], ".3f"),
        "-" if valid is None else ("yes" if valid else "NO"), r["stopped_after"]])
width = [max(len(c), *(len(row[i]) for row in rows)) if rows else len(c) for i, c in enumerate(cols)]
print("  ".join(c.rjust(w) if i else c.ljust(w) for i, (c, w) in enumerate(zip(cols, width))))
for row in rows:
    print("  ".join(v.rjust(w) if i else v.ljust(w) for i, (v, w) in enumerate(zip(row, width))))
if not rows:
    print("(no run produced a report)")
PY
echo "reports in $out"
