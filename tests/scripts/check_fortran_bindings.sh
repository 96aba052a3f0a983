#!/usr/bin/env bash
# The Fortran module binds every function of the C header: bind(C, name="hb_...").
#   check_fortran_bindings.sh <hexblocks.h> <hexblocks.f90>
set -euo pipefail
header=$1
module=$2
declared=$(tr '\n' ' ' < "$header" | grep -oE 'HB_API[^;(]*\(' | grep -oE 'hb_[a-z0-9_]+ *\($' | tr -d ' (' | sort -u)
bad=0
for f in $declared; do
  if ! grep -qiE "bind\(C, *name=\"$f\"\)" "$module"; then
    echo "FAIL: $f has no bind(C, name=\"$f\") interface in $module" >&2
    bad=1
  fi
done
# and every enum value of the header is a parameter of the module, with the same value
while read -r name value; do
  if ! grep -qiE "parameter :: $name = $value\$" "$module"; then
    echo "FAIL: $name = $value is not a parameter of $module" >&2
    bad=1
  fi
done < <(sed -nE 's/^ *(HB_[A-Z0-9_]+) = ([0-9]+).*/\1 \2/p' "$header")
echo "$(wc -w <<< "$declared") functions checked"
exit $bad
