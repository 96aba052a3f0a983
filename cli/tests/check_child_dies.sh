#!/bin/bash
# cli_gmsh_child_dies_with_parent: SIGTERM (then SIGINT, then SIGKILL) to the hexblocks process
# alone while Gmsh meshes in its child: the child must be gone within 2 s, not left running
# with PPID 1 (cli/isolated.cpp: PR_SET_PDEATHSIG and the parent's handler).
# Usage: check_child_dies.sh HEXBLOCKS GEO WORKDIR
set -u
exe=$1 geo=$2 work=$3
mkdir -p "$work" && cd "$work" || exit 1
status=0
for sig in TERM INT KILL; do
  # A fine mesh of the box (past the work limit): Gmsh meshes for a minute or more.
  "$exe" "$geo" --size 0.004 --no-work-limit --quiet -o child_$sig >/dev/null 2>&1 &
  parent=$!
  child=""
  for _ in $(seq 1 100); do  # up to 10 s for the fork
    child=$(pgrep -P "$parent" | head -1)
    [ -n "$child" ] && break
    sleep 0.1
  done
  if [ -z "$child" ]; then
    echo "SIG$sig: no child process of $parent seen"
    kill -KILL "$parent" 2>/dev/null
    status=1
    continue
  fi
  sleep 1
  kill -"$sig" "$parent"
  gone=0
  for _ in $(seq 1 20); do
    if ! kill -0 "$child" 2>/dev/null; then gone=1; break; fi
    # a zombie of a reaped parent is gone too
    [ "$(ps -o stat= -p "$child" 2>/dev/null | cut -c1)" = "Z" ] && { gone=1; break; }
    sleep 0.1
  done
  wait "$parent" 2>/dev/null
  if [ $gone -eq 0 ]; then
    echo "SIG$sig: the Gmsh child $child outlived its parent $parent (PPID now $(ps -o ppid= -p "$child"))"
    kill -KILL "$child" 2>/dev/null
    status=1
  else
    echo "SIG$sig: child $child ended with its parent"
  fi
done
exit $status
