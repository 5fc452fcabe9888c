#!/usr/bin/env bash
# Sets up (Debian 12 packages), builds, bakes the demo scene and shows it: in a window when there
# is a display, otherwise as headless screenshots whose paths are printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bake viewer aa_demo

echo "== affine beside interval arithmetic on a few expressions"
build/release/bake/aa/tools/aa_demo

scene=assets/scenes/demo.json
echo "== baking $scene"
build/release/bake/bake texture "$scene" --out out

export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
chmod 700 "$XDG_RUNTIME_DIR"
if [[ -n "${DISPLAY:-}" ]]; then
  echo "== opening the viewer (drag to orbit, wheel to zoom, E error overlay, F12 screenshot, Q quit)"
  build/release/app/viewer out/demo
else
  echo "== no display: rendering headless screenshots"
  mkdir -p out/demo/shots
  for cam in "30,20,9" "150,25,8" "-60,45,7"; do
    png="out/demo/shots/demo_${cam//,/_}.png"
    build/release/app/viewer out/demo --headless --width 1280 --height 720 --camera "$cam" --out "$png"
    echo "wrote $png"
  done
fi
