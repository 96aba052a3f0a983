#!/usr/bin/env bash
# abi_install: installs the build into a staging directory and builds C99, C++ and Fortran
# programs against what was installed (header, .mod, libraries), then runs them.
#   check_install.sh <build dir> <work dir> <cc> <c++> <fortran compiler or ""> <extra flags> <dir of the sources>
set -euo pipefail
build=$1 work=$2 cc=$3 cxx=$4 fc=$5 extra=$6 src=$7

rm -rf "$work"
mkdir -p "$work"
stage=$work/stage
prefix=/opt/hexblocks
# DESTDIR as well as --prefix: a component installing to an absolute path stays inside $stage.
if ! DESTDIR=$stage cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1; then
  cat "$work/install.log" >&2
  echo "FAIL: cmake --install" >&2
  exit 1
fi
root=$stage$prefix
header=$root/include/hexblocks/hexblocks.h
[ -f "$header" ] || { echo "FAIL: $header not installed" >&2; exit 1; }
lib=$(find "$root" -name libhexblocks.so | head -n1)
[ -n "$lib" ] || { echo "FAIL: libhexblocks.so not installed under $root" >&2; exit 1; }
libdir=$(dirname "$lib")
echo "installed: $(cd "$root" && find . -type f -o -type l | sort | tr '\n' ' ')"

# The development link, the soname link, the real file.
[ -L "$libdir/libhexblocks.so" ] || { echo "FAIL: libhexblocks.so is not a symlink" >&2; exit 1; }
[ -e "$libdir/libhexblocks.so.1" ] || { echo "FAIL: libhexblocks.so.1 not installed" >&2; exit 1; }
soname=$(readelf -d "$libdir/libhexblocks.so.1" | sed -nE 's/.*\(SONAME\).*\[(.*)\].*/\1/p')
[ "$soname" = libhexblocks.so.1 ] || { echo "FAIL: installed soname '$soname'" >&2; exit 1; }

# shellcheck disable=SC2086  # $extra holds several flags
"$cc" -std=c99 -pedantic-errors -Wall -Wextra -Werror $extra -I"$root/include" \
  "$src/install_consumer.c" -L"$libdir" -lhexblocks -o "$work/consumer_c"
# shellcheck disable=SC2086
"$cxx" -std=c++11 -pedantic-errors -Wall -Wextra -Werror $extra -I"$root/include" \
  "$src/install_consumer.cpp" -L"$libdir" -lhexblocks -o "$work/consumer_cpp"
for p in consumer_c consumer_cpp; do
  needed=$(readelf -d "$work/$p" | sed -nE 's/.*\(NEEDED\).*\[(libhexblocks[^]]*)\].*/\1/p')
  [ "$needed" = libhexblocks.so.1 ] || { echo "FAIL: $p needs '$needed', not libhexblocks.so.1" >&2; exit 1; }
  LD_LIBRARY_PATH=$libdir "$work/$p"
done

if [ -n "$fc" ]; then
  mod=$(find "$root" -name hexblocks.mod | head -n1)
  [ -n "$mod" ] || { echo "FAIL: hexblocks.mod not installed" >&2; exit 1; }
  # shellcheck disable=SC2086
  "$fc" -std=f2003 -Wall $extra -I"$(dirname "$mod")" "$src/install_consumer.f90" \
    -L"$libdir" -lhexblocks_fortran -lhexblocks -o "$work/consumer_f" -J "$work"
  LD_LIBRARY_PATH=$libdir "$work/consumer_f"
fi
echo "abi_install: OK"
