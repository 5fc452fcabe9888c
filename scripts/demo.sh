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
echo "== baking $scene with bake auto (each object gets the products its material needs; see out/demo/auto.json)"
build/release/bake/bake auto "$scene" --out out

export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
chmod 700 "$XDG_RUNTIME_DIR"
if [[ -n "${DISPLAY:-}" ]]; then
  echo "== opening the viewer (drag to orbit, wheel to zoom, 1 texture, 2 glTF, 3 BRDF, 4 light field, arrows move the light, E error overlay, F12 screenshot, Q quit)"
  build/release/app/viewer out/demo
else
  echo "== no display: rendering headless screenshots"
  mkdir -p out/demo/shots
  for mode in texture svbrdf lightfield; do
    for cam in "30,20,9" "150,25,8"; do
      png="out/demo/shots/demo_${mode}_${cam//,/_}.png"
      build/release/app/viewer out/demo --headless --width 1280 --height 720 --mode "$mode" --camera "$cam" --out "$png"
      echo "wrote $png"
    done
  done
fi
