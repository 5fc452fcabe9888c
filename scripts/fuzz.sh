#!/usr/bin/env bash
# Fuzzes the loaders with libFuzzer: builds the targets with clang-14 (ASan + UBSan) in build/fuzz,
# then runs each in turn, one worker, under nice, for a bounded time or number of inputs.
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      (default 60 s; default targets: all)
# Targets, one loader each (tests/fuzz/fuzz_entries.hpp):
#   gltf_bake        bake's surface::load_gltf_mesh (.gltf / .glb)
#   gltf_viewer      the viewer's render::load_gltf
#   scene            io::read_scene (scene files)
#   manifest_bake    io::read_manifest (manifest.json, as bake reads it back)
#   manifest_viewer  the viewer's render::load_manifest, in a folder holding a small bake output the
#                    manifest may name (glTF, texture EXRs, light-field container, SVBRDF maps)
#   lightfield       lightfield::load_lightfield (the light-field container)
# Environment: FUZZ_RUNS=N also stops a target after N inputs (libFuzzer -runs; default: no limit,
# the time alone), FUZZ_NICE=n the niceness (default 10).
# Seeds, kept regressions and dictionaries are per format, the target's name before any "_"
# (gltf, scene, manifest, lightfield): the corpus in build/fuzz/corpus/<target> starts from
# tests/fuzz/seeds/<format>, tests/fuzz/regressions/<format> and, for glTF, the shared Khronos
# samples; mutations use tests/fuzz/<format>.dict. A finding is written to
# build/fuzz/findings/<target>/: fix the loader, then keep the input (minimised, or rewritten by
# hand) in tests/fuzz/regressions/<format>/, where fuzz_regressions_test replays it through every
# loader of that format in the default test run. The log of a run is build/fuzz/<target>.log; its
# last line (executions, exec/s, cov, ft, corpus) is printed. Exits 1 when a target found
# something, 2 when it cannot build.
# Needs clang-14 and its runtime (Debian: apt-get install clang-14 libclang-rt-14-dev).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(gltf_bake gltf_viewer scene manifest_bake manifest_viewer lightfield)
runs=()
[ -n "${FUZZ_RUNS:-}" ] && runs=(-runs="$FUZZ_RUNS")
niceness="${FUZZ_NICE:-10}"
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
nice -n "$niceness" cmake --build "$build" -j2 $(printf -- '--target fuzz_%s ' "${targets[@]}") "${extra[@]}" || exit 2

status=0
for t in "${targets[@]}"; do
  format="${t%%_*}"
  corpus="$build/corpus/$t" findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  cp -n "$root/tests/fuzz/seeds/$format/"* "$corpus/" 2>/dev/null || true
  cp -n "$root/tests/fuzz/regressions/$format/"* "$corpus/" 2>/dev/null || true
  if [ "$format" = gltf ] && [ -d "$shared/gltf-samples" ]; then
    find "$shared/gltf-samples" \( -name '*.gltf' -o -name '*.glb' \) -exec cp -n {} "$corpus/" \;
  fi
  [ "$t" = lightfield ] && "$build/make_lightfield_seed" "$corpus"
  rm -f "$corpus"/*.md
  echo "fuzz.sh: $t for ${seconds} s${FUZZ_RUNS:+ or $FUZZ_RUNS inputs} (corpus $corpus)"
  # One worker: the machine is shared. Inputs up to 64 KiB; an input running over 10 s or using
  # over 2 GiB counts as a finding.
  if ! (cd "$findings" && nice -n "$niceness" "$build/fuzz_$t" -max_total_time="$seconds" "${runs[@]}" \
          -max_len=65536 -timeout=10 -dict="$root/tests/fuzz/$format.dict" \
          -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
          >"$build/$t.log" 2>&1); then
    echo "fuzz.sh: $t FOUND A PROBLEM (log $build/$t.log, input under $findings/):" >&2
    grep -E "ERROR|SUMMARY|uncaught|abort" "$build/$t.log" | head -5 >&2 || true
    status=1
  else
    echo "fuzz.sh: $t clean: $(grep -E '^stat::number_of_executed_units' "$build/$t.log" | awk '{print $2}') inputs run," \
         "corpus $(ls "$corpus" | wc -l) files; $(grep -E '^#[0-9]+' "$build/$t.log" | tail -1)"
  fi
done
exit $status
