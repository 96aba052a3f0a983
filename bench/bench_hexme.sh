#!/usr/bin/env bash
# The HexMe benchmark: the hexblocks tool on every CAD model of ../shared/data/hexme/ (30:
# s01-s08, n01-n07, i01-i15) at the tool's default size and at about 50k tets, each hex mesh
# judged by the independent ../shared/tools/hexquality.py against its CAD. Prints one table
# (markdown) and writes it to $OUT/table.md. Not part of ctest: it takes tens of minutes.
#
#   bench/bench_hexme.sh [path/to/hexblocks]
#   HB_BENCH_MODES="default 50000"  sizes: "default" (the tool's own) or a --tets count
#   HB_BENCH_MODELS="s01 i05"        only models whose name starts with one of these
#   HB_BENCH_TIMEOUT=600             seconds per run of the tool (and of the judge)
#   HB_BENCH_ARGS="--threads 2"      more options for every run
#   HB_BENCH_OUT=dir                 where meshes and reports go (default a temporary directory)
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
exe=${1:-$root/build/bin/hexblocks}
[ -x "$exe" ] || { echo "bench_hexme: $exe is not built (cmake --build build)" >&2; exit 2; }
hexme=$root/../shared/data/hexme
judge=$root/../shared/tools/hexquality.py
[ -d "$hexme" ] || { echo "bench_hexme: $hexme is absent: nothing to measure" >&2; exit 2; }
modes=${HB_BENCH_MODES:-default 50000}
limit=${HB_BENCH_TIMEOUT:-600}
out=${HB_BENCH_OUT:-$(mktemp -d /tmp/hexblocks_hexme.XXXXXX)}
mkdir -p "$out"

for cad in "$hexme"/*.step "$hexme"/*.geo; do
  name=$(basename "${cad%.*}")
  if [ -n "${HB_BENCH_MODELS:-}" ]; then
    keep=0
    for m in $HB_BENCH_MODELS; do case $name in "$m"*) keep=1 ;; esac; done
    [ $keep = 1 ] || continue
  fi
  for mode in $modes; do
    prefix=$out/${name}_$mode
    size=()
    [ "$mode" = default ] || size=(--tets "$mode")
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    timeout "$limit" "$exe" "$cad" "${size[@]}" --json --quiet -o "$prefix" ${HB_BENCH_ARGS:-} \
      > "$prefix.stdout" 2> "$prefix.stderr"
    echo "$? $(echo "$(date +%s.%N) - $start" | bc)" > "$prefix.rc"
    if [ -f "$prefix.msh" ] && [ -x /usr/bin/python3 ] && [ -f "$judge" ]; then
      timeout "$limit" /usr/bin/python3 "$judge" "$prefix.msh" --geo "$cad" --json "$prefix.judge.json" --quiet \
        > /dev/null 2> "$prefix.judge.stderr"
    fi
    echo "bench_hexme: $name $mode: exit $(cut -d' ' -f1 "$prefix.rc")" >&2
  done
done

/usr/bin/python3 "$here/hexme_table.py" "$out" | tee "$out/table.md"
echo "bench_hexme: meshes and reports in $out" >&2
