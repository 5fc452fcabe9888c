#!/usr/bin/env bash
# Side-by-side aa_bench of bake/aa at a reference revision (default: main) and in this working tree,
# in one run on one machine: both are compiled from the same benchmark source (tests/bench/aa) with
# the same flags as the release preset, then run alternately ROUNDS times; each number printed is
# the median over the rounds (each round itself a median of repetitions of thread CPU time).
#   bash scripts/aa_bench_compare.sh [REF] [ROUNDS]
set -euo pipefail
cd "$(dirname "$0")/.."
ref=${1:-main}
rounds=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/ref"
git archive "$ref" bake/aa | tar -x -C "$work/ref"
flags=(-O3 -DNDEBUG -std=c++20 -ffp-contract=off -fno-fast-math -fno-tree-loop-distribute-patterns)
echo "building aa_bench against bake/aa of $ref ($(git rev-parse --short "$ref")) and of this tree ..."
g++ "${flags[@]}" -I"$work/ref/bake" tests/bench/aa/aa_bench.cpp "$work"/ref/bake/aa/*.cpp -o "$work/aa_bench_ref"
g++ "${flags[@]}" -Ibake tests/bench/aa/aa_bench.cpp bake/aa/*.cpp -o "$work/aa_bench_now"
for r in $(seq "$rounds"); do
  "$work/aa_bench_ref" --tsv > "$work/ref.$r.tsv"
  "$work/aa_bench_now" --tsv > "$work/now.$r.tsv"
done
/usr/bin/python3 - "$work" "$rounds" "$ref" <<'PY'
import sys, statistics, collections
work, rounds, ref = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def load(kind):
    vals = collections.OrderedDict()
    for r in range(1, rounds + 1):
        for line in open(f"{work}/{kind}.{r}.tsv"):
            row, col, v = line.rstrip("\n").split("\t")
            vals.setdefault((row, col), []).append(float(v))
    return {k: statistics.median(v) for k, v in vals.items()}
a, b = load("ref"), load("now")
rows = list(dict.fromkeys(k[0] for k in a))
print(f"aa_bench, {ref} (before) and this tree (after), medians of {rounds} alternating runs; thread CPU time")
ops = [r for r in rows if not r.startswith("expression")]
cols = ["double", "Interval", "Affine K=8", "Affine K=16", "Affine K=32"]
print(f"\n{'ns/operation':14}" + "".join(f"{c:>22}" for c in cols))
print(f"{'':14}" + "".join(f"{'before  after  ratio':>22}" for c in cols))
for r in ops:
    cells = []
    for c in cols:
        x, y = a[(r, c)], b[(r, c)]
        cells.append(f"{x:8.1f} {y:6.1f} {y / x:6.2f}")
    print(f"{r:14}" + "".join(f"{s:>22}" for s in cells))
for r in [r for r in rows if r.startswith("expression")]:
    print(f"\n{r} (21 operations: sqrt, sin, exp, one division), in point samples (double = 1), and mean width")
    print(f"  double: {a[(r, 'double ns')]:.1f} ns before, {b[(r, 'double ns')]:.1f} ns after")
    for name in ["Interval", "Affine K=8", "Affine K=16", "Affine K=32"]:
        x, y = a[(r, name + ' ps')], b[(r, name + ' ps')]
        wx, wy = a[(r, name + ' width')], b[(r, name + ' width')]
        print(f"  {name:12} {x:7.2f} -> {y:7.2f} point samples (x{x / y:4.2f} faster)   width {wx:.5g} -> {wy:.5g}")
PY
