#!/usr/bin/env bash
# ThreadSanitizer run (manual; not part of scripts/test.sh): builds build-tsan/ with
# -DHB_SANITIZE=thread and runs the multi-context thread test (tests/test_abi_threads.c) and the
# determinism tests of tests/test_reliability.c (1 and 2 OpenMP threads) under TSan.
#
# Compiler: clang by default (HB_TSAN_CC=gcc for g++). Why clang: TSan only sees the
# synchronisation it instruments. GCC's libgomp is not built with TSan, so its barriers and
# work sharing (futexes, atomics in libgomp) are invisible and every OpenMP loop shows up as a
# "data race" between the worker threads and the thread that reads the results after the
# region: false positives. LLVM's libomp has the OMPT interface and Archer
# (/usr/lib/llvm-14/lib/libarcher.so, loaded through OMP_TOOL_LIBRARIES) which tells TSan
# about every OpenMP barrier, task and lock, so with clang no OpenMP suppression is needed.
# With gcc, scripts/tsan.supp silences reports that have libgomp in a stack (which also hides
# real races inside parallel regions: prefer clang).
#
# clang does not link the sanitizer runtime into shared objects (the executable carries it and
# exports its symbols), but libhexblocks.so is linked with -Wl,--no-undefined: the link of the
# .so gets -Wl,-z,undefs at the very end of its command line (CMAKE_CXX_STANDARD_LIBRARIES comes
# after the target's own options, and the last of -z defs / -z undefs wins). (-shared-libsan,
# the runtime as a shared object, links but crashes at start-up with clang 14: the
# __cxa_atexit interceptor is called before the runtime is initialised.)
#
#   scripts/tsan.sh                # build + both tests; exit 0 when TSan reports nothing
# Environment: HB_JOBS (default 2), HB_TSAN_BUILD (default build-tsan), HB_TSAN_CC (clang|gcc).
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
dir=${HB_TSAN_BUILD:-build-tsan}
compiler=${HB_TSAN_CC:-clang}
args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g"
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DHB_SANITIZE=thread
      -DHB_BUILD_PLUGIN=OFF -DHB_BUILD_CLI=OFF -DHB_BUILD_FORTRAN=OFF -DHB_BUILD_BENCH=OFF)
if [ "$compiler" = clang ]; then
  export CC=clang CXX=clang++
  args+=(-DCMAKE_CXX_STANDARD_LIBRARIES="-Wl,-z,undefs")
  archer=$(ls /usr/lib/llvm-*/lib/libarcher.so 2> /dev/null | tail -n1)
  [ -n "$archer" ] && export OMP_TOOL_LIBRARIES=$archer
  # libomp itself is not instrumented; Archer asks for this (without it TSan reports a "race"
  # between pthread_mutex_init and pthread_mutex_lock inside libomp, no HexBlocks frame in it)
  tsan_extra=ignore_noninstrumented_modules=1
else
  export CC=gcc CXX=g++
  tsan_extra=
fi
cmake -S "$root" -B "$dir" "${args[@]}" || exit 1
cmake --build "$dir" -j "${HB_JOBS:-2}" --target test_abi_threads test_reliability || exit 1

export TSAN_OPTIONS="${tsan_extra:+$tsan_extra:}halt_on_error=0:exitcode=66:second_deadlock_stack=1:history_size=4:suppressions=$root/scripts/tsan.supp:print_suppressions=0${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
export ARCHER_OPTIONS="${ARCHER_OPTIONS:-verbose=1}"
status=0
run() {
  local name=$1 log=$dir/tsan_$1.log rc reports
  shift
  echo "==== $name under TSan ($compiler${OMP_TOOL_LIBRARIES:+, archer})"
  "$@" > "$log" 2>&1
  rc=$?
  reports=$(grep -c '^WARNING: ThreadSanitizer' "$log")
  tail -n 12 "$log"
  echo "---- $name: exit $rc, $reports ThreadSanitizer reports (full log $log)"
  [ "$rc" -eq 0 ] && [ "$reports" -eq 0 ] || status=1
}
run test_abi_threads "$dir/tests/test_abi_threads"
run test_reliability_determinism "$dir/tests/test_reliability" --determinism
exit $status
