#!/usr/bin/env bash
# Fuzzes the loaders with libFuzzer (issue 7): builds the targets with clang-14 (ASan + UBSan) in
# build/fuzz, then runs each for a bounded time.
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      (default 60 s; targets: gltf scene, and
#                                                         lightfield where bake/lightfield exists)
# Corpora grow in build/fuzz/corpus/<target>, seeded from tests/fuzz/seeds/<target>, the kept
# regressions and, for glTF, the shared Khronos samples; mutations use a dictionary of the format's
# keys (tests/fuzz/<target>.dict). A finding is written to build/fuzz/findings/<target>/: fix the
# loader, then keep the input (minimised, or rewritten by hand) in tests/fuzz/regressions/<target>/,
# where fuzz_regressions_test replays it in the default test run. Exits 1 when a target found
# something, 2 when it cannot build.
# Needs clang-14 and its runtime (Debian: apt-get install clang-14 libclang-rt-14-dev).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(gltf scene)
  [ -f "$root/bake/lightfield/container.cpp" ] && targets+=(lightfield)
fi
shared="${SHADEBAKE_SHARED_DIR:-$root/shared}"
[ -d "$shared" ] || shared="$root/../shared"
build="$root/build/fuzz"
mkdir -p "$build"

if ! command -v clang++-14 >/dev/null; then
  echo "fuzz.sh: error: clang++-14 not found (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 2
fi
cmake -S "$root/tests/fuzz/standalone" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_COMPILER=clang++-14 >"$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 2; }
extra=()
[[ " ${targets[*]} " == *" lightfield "* ]] && extra=(--target make_lightfield_seed)
cmake --build "$build" -j2 $(printf -- '--target fuzz_%s ' "${targets[@]}") "${extra[@]}"

status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  cp -n "$root/tests/fuzz/seeds/$t/"* "$corpus/" 2>/dev/null || true
  cp -n "$root/tests/fuzz/regressions/$t/"* "$corpus/" 2>/dev/null || true
  if [ "$t" = gltf ] && [ -d "$shared/gltf-samples" ]; then
    find "$shared/gltf-samples" \( -name '*.gltf' -o -name '*.glb' \) -exec cp -n {} "$corpus/" \;
  fi
  [ "$t" = lightfield ] && "$build/make_lightfield_seed" "$corpus"
  rm -f "$corpus"/*.md
  echo "fuzz.sh: $t for ${seconds} s (corpus $corpus)"
  # One worker: the machine is shared. Inputs up to 64 KiB; an input running over 10 s or using
  # over 2 GiB counts as a finding.
  if ! (cd "$findings" && "$build/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
          -dict="$root/tests/fuzz/$t.dict" \
          -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
          >"$build/$t.log" 2>&1); then
    echo "fuzz.sh: $t FOUND A PROBLEM (log $build/$t.log, input under $findings/):" >&2
    grep -E "ERROR|SUMMARY|uncaught|abort" "$build/$t.log" | head -5 >&2 || true
    status=1
  else
    echo "fuzz.sh: $t clean: $(grep -E '^stat::number_of_executed_units' "$build/$t.log" | awk '{print $2}') inputs run," \
         "corpus $(ls "$corpus" | wc -l) files"
  fi
done
exit $status
