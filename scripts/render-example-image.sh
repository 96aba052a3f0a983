#!/usr/bin/env bash
# Renders the bundled example's hex mesh (build/example/cylinder.msh, written by
# scripts/run-example.sh) into docs/images/cylinder_hex.png, the README's picture, with the
# stock Gmsh off screen (xvfb-run). Usage: bash scripts/render-example-image.sh [MSH] [PNG]
set -euo pipefail
cd "$(dirname "$0")/.."
msh=$(realpath "${1:-build/example/cylinder.msh}")
png=$(realpath -m "${2:-docs/images/cylinder_hex.png}")
[ -f "$msh" ] || { echo "render-example-image: $msh missing: run scripts/run-example.sh first" >&2; exit 1; }
geo=$(mktemp --suffix=.geo)
trap 'rm -f "$geo"' EXIT
cat > "$geo" <<GEO
Merge "$msh";
General.GraphicsWidth = 800; General.GraphicsHeight = 900;
General.Trackball = 0; General.RotationX = -60; General.RotationY = 0; General.RotationZ = -20;
General.SmallAxes = 0;
Mesh.SurfaceFaces = 1; Mesh.VolumeFaces = 1; Mesh.VolumeEdges = 1; Mesh.SurfaceEdges = 1;
Mesh.ColorCarousel = 0; Mesh.Color.Hexahedra = {100, 170, 250};
General.Color.Background = White; General.Color.BackgroundGradient = White;
Draw;
Print "$png";
Exit;
GEO
xvfb-run -a gmsh "$geo" > /dev/null
echo "render-example-image: wrote $png"
