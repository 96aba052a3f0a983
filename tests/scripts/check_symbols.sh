#!/usr/bin/env bash
# The exported symbols of libhexblocks.so: every defined dynamic symbol starts with hb_ (the
# version node HEXBLOCKS_1 of capi/hexblocks.map aside), and every function declared HB_API in
# the public header is exported.
#   check_symbols.sh <libhexblocks.so> <hexblocks.h>
set -euo pipefail
lib=$1
header=$2
nm=${NM:-nm}

syms=$("$nm" -D --defined-only "$lib" | awk '{ print $2, $3 }')
if [ -z "$syms" ]; then
  echo "FAIL: $lib exports no symbol at all" >&2
  exit 1
fi

bad=0
exported=()
while read -r type name; do
  name=${name%%@*}              # hb_create@@HEXBLOCKS_1 -> hb_create
  if [ "$type" = A ] && [[ $name == HEXBLOCKS_* ]]; then
    continue                    # the symbol version node itself
  fi
  if [[ $name != hb_* ]]; then
    echo "FAIL: exported symbol not in the hb_ namespace: $name ($type)" >&2
    bad=1
  else
    exported+=("$name")
  fi
done <<< "$syms"

# Every function of the header is there (HB_API <type> [*]name(...)).
declared=$(tr '\n' ' ' < "$header" | grep -oE 'HB_API[^;(]*\(' | grep -oE 'hb_[a-z0-9_]+ *\($' | tr -d ' (' | sort -u)
for f in $declared; do
  found=0
  for e in "${exported[@]}"; do
    if [ "$e" = "$f" ]; then found=1; break; fi
  done
  if [ $found = 0 ]; then
    echo "FAIL: $f is declared in the header but not exported by $lib" >&2
    bad=1
  fi
done
# And nothing exported that the header does not declare.
for e in "${exported[@]}"; do
  if ! grep -qx "$e" <<< "$declared"; then
    echo "FAIL: $e is exported but not declared in the header" >&2
    bad=1
  fi
done

n_decl=$(wc -w <<< "$declared")
echo "$lib: ${#exported[@]} exported hb_ symbols, $n_decl functions in the header"
exit $bad
