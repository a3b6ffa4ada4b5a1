#!/usr/bin/env bash
# Renders the Blender evaluation set again into tests/data/blender (views.csv and images/, JPEG
# quality 95) with Debian's blender (3.4, Cycles on the CPU), installed here first if missing.
# The test suite only reads the committed set: it never needs Blender. Each view is drawn from
# its own seed (tests/blender/generate.py), so the same set comes out again.
#   scripts/render-blender-set.sh [VIEWS]   (default 400; about a second a view on two cores)
set -euo pipefail
cd "$(dirname "$0")/.."
views=${1:-400}
if ! command -v blender >/dev/null; then
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends blender
fi
out=tests/data/blender
rm -rf "$out/images" "$out"/views*.csv
mkdir -p "$out"
blender -b --python tests/blender/generate.py -- --out "$out" --views "$views" --first 0 \
  >"$out/render.log" 2>&1 || { tail -30 "$out/render.log"; exit 1; }
rm -f "$out/render.log"
mv "$out/views-0000.csv" "$out/views.csv"
echo "render-blender-set: $views views in $out ($(du -sh "$out" | cut -f1))"
