#!/bin/bash
# cli_signal_mid_write: SIGTERM, then SIGINT, to hexblocks while it writes a large .msh (a
# 100-wide box at hex size 1: 1e6 hexes, about 100 MB, a write of about a second): the staged
# .hexblocks-PID-* file is removed by the signal handler, the previous output stays whole, and
# the process ends by the signal (cli/output_paths.h, StagedFilesGuard).
# Usage: check_signal_mid_write.sh HEXBLOCKS WORKDIR
set -u
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
{
  printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n'
  printf '1 0 0 0\n2 100 0 0\n3 0 100 0\n4 100 100 0\n5 0 0 100\n6 100 0 100\n7 0 100 100\n8 100 100 100\n'
  printf '$EndNodes\n$Elements\n6\n'
  printf '1 4 2 1 1 1 2 4 8\n2 4 2 1 1 2 1 6 8\n3 4 2 1 1 3 1 4 8\n4 4 2 1 1 1 3 7 8\n5 4 2 1 1 1 5 6 8\n6 4 2 1 1 5 1 7 8\n'
  printf '$EndElements\n'
} > box100.msh
status=0
for sig in TERM INT; do
  echo "previous run" > out_$sig.msh
  "$exe" box100.msh --hex-size 1 --threads 1 --quiet -o out_$sig >/dev/null 2>&1 &
  pid=$!
  seen=0
  for _ in $(seq 1 6000); do  # up to 60 s for the write to begin
    if ls .hexblocks-$pid-* >/dev/null 2>&1; then seen=1; break; fi
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.01
  done
  if [ "$seen" = 0 ]; then
    echo "SIG$sig: no staged file of $pid seen while it ran"
    kill -KILL "$pid" 2>/dev/null
    status=1
    continue
  fi
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  left=$(ls -A | grep '^\.hexblocks-' || true)
  if [ -n "$left" ]; then echo "SIG$sig: staged files left: $left"; status=1; fi
  if [ "$(cat out_$sig.msh)" != "previous run" ]; then echo "SIG$sig: the previous out_$sig.msh was replaced"; status=1; fi
  if [ "$rc" -le 128 ]; then echo "SIG$sig: exit code $rc, not the signal's"; status=1; fi
  echo "SIG$sig: exit $rc, no staged file left, the previous output whole"
done
exit $status
