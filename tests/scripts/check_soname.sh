#!/usr/bin/env bash
# The soname of libhexblocks is libhexblocks.so.<HB_ABI_VERSION>, the header's HB_ABI_VERSION.
#   check_soname.sh <libhexblocks.so.X.Y.Z> <hexblocks.h>
set -euo pipefail
lib=$1
header=$2
abi=$(sed -nE 's/^#define HB_ABI_VERSION ([0-9]+).*/\1/p' "$header")
want="libhexblocks.so.$abi"
got=$(${READELF:-readelf} -d "$lib" | sed -nE 's/.*\(SONAME\).*\[(.*)\].*/\1/p')
if [ "$got" != "$want" ]; then
  echo "FAIL: soname of $lib is '$got', expected '$want' (HB_ABI_VERSION $abi)" >&2
  exit 1
fi
dir=$(dirname "$lib")
if [ ! -e "$dir/$want" ]; then
  echo "FAIL: no $want link next to $lib" >&2
  exit 1
fi
echo "soname $got"
