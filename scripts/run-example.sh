#!/usr/bin/env bash
# THE main job command: installs the Debian packages, builds HexBlocks in build/ and runs the
# command-line tool with no argument (its built-in example), in build/example/ so that the
# files it writes (VTK, JSON) do not land in the source tree.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j "${HB_JOBS:-2}"
exe=build/bin/hexblocks
if [ ! -x "$exe" ]; then
  echo "run-example: $exe does not exist: the command-line tool (cli/) is not built yet" >&2
  echo "run-example: (cli/CMakeLists.txt missing or HB_BUILD_CLI=OFF); nothing to run" >&2
  exit 1
fi
mkdir -p build/example
cd build/example
echo "run-example: $exe (output in build/example/)"
exec ../bin/hexblocks
