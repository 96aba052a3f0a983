#!/usr/bin/env bash
# The tests install_examples and pkgconfig_example (tests/install_examples.cmake).
#   check_install_examples.sh <mode> <build dir> <work dir> <examples dir> <cmake> <cc>
#                             <fortran compiler or ""> <extra flags> <gmsh>
# Both: `cmake --install <build> --prefix <work>/prefix`, a box tet mesh (gmsh -3 box.geo,
# MSH 4.1), then
#   install_examples:  examples/ configured as its own project with -DCMAKE_PREFIX_PATH, built,
#                      the C example (and the Fortran one when there is a Fortran compiler) run;
#   pkgconfig_example: examples/c/hexmesh.c compiled with $(pkg-config --cflags --libs hexblocks)
#                      from <prefix>/lib*/pkgconfig, and run with LD_LIBRARY_PATH.
# Each run must write a MSH 4.1 file whose $Elements hold type-5 (hex) elements, > 0 of them.
set -euo pipefail
mode=$1 build=$2 work=$3 examples=$4 cmake=$5 cc=$6 fc=$7 extra=$8 gmsh=$9

fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
if ! "$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1; then
  cat "$work/install.log" >&2
  fail "cmake --install $build --prefix $prefix"
fi
lib=$(find "$prefix" -name libhexblocks.so | head -n1)
[ -n "$lib" ] || fail "libhexblocks.so not installed under $prefix"
libdir=$(dirname "$lib")

"$gmsh" -3 "$examples/box.geo" -format msh41 -o "$work/box.msh" > "$work/gmsh.log" 2>&1 ||
  { cat "$work/gmsh.log" >&2; fail "gmsh -3 box.geo"; }
grep -qxF "\$Elements" "$work/box.msh" || fail "gmsh wrote no \$Elements"

# Counts the type-5 elements of a MSH 4.1 ASCII file: in $Elements, every block header
# "entityDim entityTag elementType numElementsInBlock" is followed by its elements.
count_hexes() {
  awk '
    /^\$Elements/ { in_el = 1; header = 1; next }
    /^\$EndElements/ { in_el = 0; next }
    in_el && header { header = 0; next }                     # numBlocks numElements min max
    in_el && left == 0 { left = $4; type = $3; if (type == 5) hexes += $4; next }
    in_el && left > 0 { if (type == 5 && NF != 9) bad = 1; left--; next }
    END { if (bad) print -1; else print hexes + 0 }' "$1"
}

run_example() {  # <name> <program>
  local name=$1 prog=$2 out=$work/box_hex_$1.msh
  rm -f "$out"
  echo "--- $name: $prog box.msh $(basename "$out")"
  LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} "$prog" "$work/box.msh" "$out" ||
    fail "$name exited with status $?"
  [ -s "$out" ] || fail "$name wrote no $out"
  head -n2 "$out" | grep -qx '4.1 0 8' || fail "$name: $out is not MSH 4.1 ASCII"
  local n
  n=$(count_hexes "$out")
  [ "$n" -gt 0 ] || fail "$name: $out has no well-formed type-5 (hex) element (count $n)"
  echo "$name: $n hexes in $out"
}

case $mode in
  install_examples)
    cfg=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE=RelWithDebInfo)
    if [ -n "$fc" ]; then cfg+=(-DCMAKE_Fortran_COMPILER="$fc"); else cfg+=(-DHB_EXAMPLES_FORTRAN=OFF); fi
    if [ -n "$extra" ]; then
      cfg+=(-DCMAKE_C_FLAGS="$extra" -DCMAKE_Fortran_FLAGS="$extra" -DCMAKE_EXE_LINKER_FLAGS="$extra")
    fi
    # The installed copy of the examples project (share/hexblocks/examples) is what users get.
    src=$prefix/share/hexblocks/examples
    [ -f "$src/CMakeLists.txt" ] || fail "examples project not installed in $src"
    "$cmake" -S "$src" -B "$work/examples" "${cfg[@]}" > "$work/configure.log" 2>&1 ||
      { cat "$work/configure.log" >&2; fail "configure of the examples project"; }
    grep -q "hexblocks_DIR:PATH=$prefix/" "$work/examples/CMakeCache.txt" ||
      fail "find_package(hexblocks) did not find the installed package in $prefix"
    "$cmake" --build "$work/examples" -j2 > "$work/build.log" 2>&1 ||
      { cat "$work/build.log" >&2; fail "build of the examples project"; }
    if grep -qi 'warning' "$work/build.log"; then cat "$work/build.log" >&2; fail "the examples build warns"; fi
    run_example c "$work/examples/hexmesh"
    if [ -n "$fc" ]; then
      [ -x "$work/examples/hexmesh_f" ] || fail "the Fortran example was not built"
      run_example fortran "$work/examples/hexmesh_f"
    fi
    ;;
  pkgconfig_example)
    command -v pkg-config > /dev/null || fail "pkg-config not found (apt-get install pkg-config)"
    pc=$(find "$prefix" -name hexblocks.pc | head -n1)
    [ -n "$pc" ] || fail "hexblocks.pc not installed"
    pcdir=$(dirname "$pc")
    flags=$(PKG_CONFIG_PATH=$pcdir pkg-config --cflags --libs hexblocks) || fail "pkg-config --cflags --libs hexblocks"
    echo "pkg-config --cflags --libs hexblocks: $flags"
    # shellcheck disable=SC2086  # $extra and $flags hold several flags
    "$cc" -std=c99 -pedantic-errors -Wall -Wextra -Werror $extra "$examples/c/hexmesh.c" $flags \
      -o "$work/hexmesh_pc" || fail "cc hexmesh.c \$(pkg-config --cflags --libs hexblocks)"
    run_example pkgconfig "$work/hexmesh_pc"
    ;;
  *) fail "unknown mode '$mode'" ;;
esac
echo "$mode: OK"
