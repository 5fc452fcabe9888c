#!/usr/bin/env bash
# Sets up (Debian 12 packages), builds the release preset and runs every default test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release
cmake --build --preset release
ctest --preset release
