#!/usr/bin/env bash
# THE test command of HexBlocks.
#   1. installs the Debian packages (scripts/install-deps.sh);
#   2. build/: configure + build (RelWithDebInfo, everything ON), ctest --output-on-failure;
#   3. build-asan/: the same with -DHB_SANITIZE="address;undefined", and its ctest;
#   4. build-fuzz/: a bounded libFuzzer run on mesh input through the ABI (scripts/fuzz.sh), and
#      the CLI readers' fuzz targets with a fixed seed and a bounded number of runs.
# The plugin is left out of the sanitizer build (-DHB_BUILD_PLUGIN=OFF): it is a shared object
# dlopen'ed by the gmsh program, which is not built with ASan, and the ASan runtime has to be
# the first library of the process ("ASan runtime does not come first in initial library
# list"); preloading it into gmsh (and Xvfb's client) is fragile. The benchmarks are left out
# too (not tests; slow under ASan). The plugin is fully tested in build/.
# Also left out of the sanitizer run: tests labelled `no_asan`, and those matching
# HB_ASAN_EXCLUDE (default: cli_stl_cube_field, whose TetGen is dlopen'ed with RTLD_DEEPBIND
# -- libgmsh holds clashing copies of TetGen's symbols -- and the sanitizer runtimes refuse
# RTLD_DEEPBIND, google/sanitizers#611). They run in build/.
# Exits non-zero on any failure; the last line is "N passed, M failed" (tests of both builds,
# a failed configure or build counting as one failure).
#
# Environment: HB_JOBS (build jobs, default 2), HB_CTEST_JOBS (default 1), HB_SKIP_ASAN=1 to
# skip step 3, HB_TEST_TIMEOUT (seconds per test, default 1500), HB_ASAN_EXCLUDE (regex).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=${HB_JOBS:-2}
ctest_jobs=${HB_CTEST_JOBS:-1}
timeout=${HB_TEST_TIMEOUT:-1500}
start=$(date +%s)

passed=0
failed=0
failures=()

step() { printf '\n==== %s (%ds)\n' "$*" "$(( $(date +%s) - start ))"; }

# ctest_run <build dir> <label>: runs the tests, adds to the counts.
ctest_run() {
  local dir=$1 label=$2 log=$1/ctest.log total nfail
  shift 2
  ( cd "$dir" && ctest --output-on-failure --timeout "$timeout" -j "$ctest_jobs" "$@" ) 2>&1 | tee "$log"
  if grep -q 'No tests were found' "$log"; then
    failures+=("$label: no tests found")
    failed=$((failed + 1))
    return
  fi
  local line
  line=$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -n1)
  if [ -z "$line" ]; then
    failures+=("$label: ctest did not finish")
    failed=$((failed + 1))
    return
  fi
  nfail=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<< "$line")
  total=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\2/' <<< "$line")
  passed=$((passed + total - nfail))
  failed=$((failed + nfail))
  if [ "$nfail" -gt 0 ]; then
    while read -r t; do failures+=("$label: $t"); done < <(sed -n '/The following tests FAILED:/,$p' "$log" | sed -nE 's/^[[:space:]]+[0-9]+ - (.*)$/\1/p')
  fi
}

# build <dir> <label> <cmake args...>: configure + build; counts a failure and returns 1 if not.
build() {
  local dir=$1 label=$2
  shift 2
  if ! cmake -S "$root" -B "$dir" "$@"; then
    failures+=("$label: configure failed")
    failed=$((failed + 1))
    return 1
  fi
  if ! cmake --build "$dir" -j "$jobs"; then
    failures+=("$label: build failed")
    failed=$((failed + 1))
    return 1
  fi
}

step "dependencies"
if ! bash scripts/install-deps.sh; then
  echo "scripts/install-deps.sh failed" >&2
  echo "0 passed, 1 failed"
  exit 1
fi

step "build/ (RelWithDebInfo)"
if build build "build/" -DCMAKE_BUILD_TYPE=RelWithDebInfo; then
  step "build/: ctest"
  ctest_run build "build/"
fi

if [ "${HB_SKIP_ASAN:-0}" != 1 ]; then
  step "build-asan/ (address;undefined)"
  # -O1 keeps the sanitizer build fast to compile and run; no -DNDEBUG, so asserts are on.
  if build build-asan "build-asan/" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
      -DCMAKE_Fortran_FLAGS_RELWITHDEBINFO="-O1 -g" \
      -DHB_SANITIZE="address;undefined" -DHB_BUILD_PLUGIN=OFF -DHB_BUILD_BENCH=OFF; then
    step "build-asan/: ctest"
    # (no strict_string_checks: libgfortran's I/O calls strndup on Fortran strings, which have
    # no terminating NUL -- a false positive in every Fortran program.)
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}" \
    LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}" \
      ctest_run build-asan "build-asan/" -LE no_asan -E "${HB_ASAN_EXCLUDE:-^cli_stl_cube_field\$}"
  fi
fi

# 4. build-fuzz/ (clang, ASan+UBSan; HB_SKIP_FUZZ=1 to skip): a time-bounded libFuzzer run on
# mesh input through the ABI, 60 s by default (HB_FUZZ_SECONDS), counted as one test; then the
# CLI readers' targets (tests/fuzz/: Gmsh's .msh/.mesh/.vtk, and the project's .stl .off .ply
# .poly .smesh readers with TetGen after them), each with a FIXED seed and a bounded number of
# runs (-seed=1 -runs=N: the same inputs on every run, ~10-20 s each), as ctest -L fuzz_reader.
# Gmsh and TetGen run in a child process there as in the CLI (cli/isolated.h), so their own
# crashes are rejected inputs, not failures; the longer manual runs that look for them are
# scripts/fuzz.sh's. The CLI-through-the-program mutation (fuzz/fuzz_cli_inputs.sh) stays manual.
if [ "${HB_SKIP_FUZZ:-0}" != 1 ]; then
  step "build-fuzz/: libFuzzer on the ABI (${HB_FUZZ_SECONDS:-60}s), reader targets built"
  if HB_FUZZ_SECONDS=${HB_FUZZ_SECONDS:-60} HB_FUZZ_READER_SECONDS=0 HB_FUZZ_SKIP_CLI=1 HB_FUZZ_BUILD=build-fuzz \
      bash scripts/fuzz.sh; then
    passed=$((passed + 1))
  else
    failures+=("build-fuzz/: fuzz_mesh_abi found a crash or a fuzz target did not build (build-fuzz/fuzz-artifacts/)")
    failed=$((failed + 1))
  fi
  if [ -x build-fuzz/fuzz_readers/fuzz_read_gmsh ]; then
    step "build-fuzz/: reader fuzz targets, fixed seed (ctest -L fuzz_reader)"
    ctest_run build-fuzz "build-fuzz/" -L fuzz_reader
  fi
fi

step "summary"
if [ ${#failures[@]} -gt 0 ]; then
  echo "failed:"
  for f in "${failures[@]}"; do echo "  $f"; done
fi
echo "total time $(( $(date +%s) - start ))s"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
