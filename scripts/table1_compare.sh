#!/usr/bin/env bash
# Side-by-side Table 1 (bench_bake_table1: AA and IA area samples against point samples, per shader)
# of a reference revision (default: main) and of this working tree, in one run on one machine.
# The reference is built in a temporary git worktree with the release preset (only the benchmark
# and what it links); this tree's build/release must be configured. Both are run alternately
# ROUNDS times per surface; each number printed is the median over the rounds (each round itself
# a median of --repeat runs of thread CPU time).
#   bash scripts/table1_compare.sh [REF] [ROUNDS] [SURFACES]    e.g. main 3 "plane teapot"
set -euo pipefail
cd "$(dirname "$0")/.."
ref=${1:-main}
rounds=${2:-3}
surfaces=${3:-plane teapot}
work=$(mktemp -d)
cleanup() {
  git worktree remove --force "$work/ref" > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
git worktree add --detach "$work/ref" "$ref" > /dev/null
echo "building bench_bake_table1 at $ref ($(git rev-parse --short "$ref")) and in this tree ..."
(cd "$work/ref" && cmake --preset release > /dev/null && cmake --build --preset release --target bench_bake_table1 > /dev/null)
cmake --build --preset release --target bench_bake_table1 > /dev/null
bench=tests/bench/bake/bench_bake_table1
for r in $(seq "$rounds"); do
  for s in $surfaces; do
    "$work/ref/build/release/$bench" --surface "$s" --repeat 3 --csv "$work/ref.$s.$r.csv" > /dev/null 2>&1
    "build/release/$bench" --surface "$s" --repeat 3 --csv "$work/now.$s.$r.csv" > /dev/null 2>&1
  done
done
/usr/bin/python3 - "$work" "$rounds" "$ref" "$surfaces" <<'PY'
import csv, statistics, sys
work, rounds, ref, surfaces = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4].split()
def load(kind, s):
    rows = {}
    for r in range(1, rounds + 1):
        for row in csv.DictReader(open(f"{work}/{kind}.{s}.{r}.csv")):
            rows.setdefault(row["shader"], []).append(row)
    med = lambda rs, k: statistics.median(float(x[k]) for x in rs)
    return {sh: {k: med(rs, k) for k in ("ps_ms", "aa_ms", "ratio_aa", "ia_ms", "ratio_ia")} for sh, rs in rows.items()}
print(f"Table 1, {ref} (before) and this tree (after), medians of {rounds} alternating runs; thread CPU time, 1 thread")
for s in surfaces:
    a, b = load("ref", s), load("now", s)
    print(f"\n{s}: 4096 samples (64 x 64 texels)")
    print(f"{'shader':8} {'ps ms':>14} {'aa ms':>16} {'aa:ps':>16} {'ia:ps':>14} {'aa faster':>10}")
    for sh in a:
        x, y = a[sh], b[sh]
        print(f"{sh:8} {x['ps_ms']:6.2f} {y['ps_ms']:6.2f}  {x['aa_ms']:7.1f} {y['aa_ms']:7.1f}  "
              f"{x['ratio_aa']:7.1f} {y['ratio_aa']:7.1f}  {x['ratio_ia']:6.1f} {y['ratio_ia']:6.1f}  "
              f"{x['aa_ms'] / y['aa_ms']:9.2f}x")
PY
