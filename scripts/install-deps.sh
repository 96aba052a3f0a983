#!/usr/bin/env bash
# Installs every Debian package HexBlocks needs to build and test (Debian bookworm).
# Idempotent and non-interactive: installs only what dpkg says is missing, runs apt-get update
# once and only when something is missing. Run as root (or with sudo available).
set -euo pipefail

packages=(
  # build
  cmake make g++ gfortran binutils pkg-config
  # engine dependencies
  libeigen3-dev liblbfgspp-dev libtet1.5-dev libboost-graph-dev
  # Gmsh: the program (plugin tests), the SDK (CLI, tests), the private headers (plugin), Python API
  gmsh libgmsh-dev libgmsh-private-headers-dev python3-gmsh
  # tests
  libcmocka-dev xvfb xauth valgrind
  # the clang sanitizer runtimes (thread sanitizer builds)
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  if [ "$status" != installed ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo > /dev/null 2>&1; then
  sudo=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) and not root, no sudo: run as root" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
echo "install-deps: done"
