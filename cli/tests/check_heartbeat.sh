#!/bin/bash
# cli_gmsh_heartbeat: on a terminal, a run whose Gmsh meshing takes longer than 2 s shows a
# line counting the seconds (cli/isolated.cpp). The terminal is script(1)'s; the run is stopped
# after 6 s (SIGTERM, which also ends the Gmsh child).
# Usage: check_heartbeat.sh HEXBLOCKS GEO WORKDIR
set -u
exe=$1 geo=$2 work=$3
mkdir -p "$work" && cd "$work" || exit 1
timeout -s TERM 6 script -qfec "'$exe' '$geo' --size 0.004 --no-work-limit -o beat" typescript >/dev/null 2>&1
if grep -aq "working on the input: [3-9] s" typescript; then
  echo "heartbeat seen: $(grep -ao 'working on the input: [0-9]* s' typescript | tail -1)"
  exit 0
fi
echo "no heartbeat in the terminal output:"
cat -v typescript | tail -5
exit 1
