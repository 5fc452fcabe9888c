#!/usr/bin/python3
"""The paper's figure 3 from bench_bake_wood's histogram.csv: per-texel bound width histograms for
interval (left) and affine (right) arithmetic. Needs Debian's python3-matplotlib (/usr/bin/python3).

    /usr/bin/python3 tests/bench/bake/plot_wood_histogram.py out/bench/wood
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(folder):
    lo, ia, aa = [], [], []
    with open(f"{folder}/histogram.csv") as f:
        for row in csv.DictReader(f):
            lo.append(float(row["width_lo"]))
            ia.append(int(row["ia_texels"]))
            aa.append(int(row["aa_texels"]))
    step = lo[1] - lo[0]
    total_ia, total_aa = sum(ia), sum(aa)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, counts, total, name in ((axes[0], ia, total_ia, "interval arithmetic"), (axes[1], aa, total_aa, "affine arithmetic")):
        # The last bin holds everything above 50 %: draw it as the last bar, labelled.
        xs = [100 * x for x in lo]
        ax.bar(xs, [100 * c / total for c in counts], width=100 * step, align="edge", color="#a33" if counts is ia else "#36a")
        ax.set_xlabel("per-texel bound width (% of the colour range); last bar: > 50 %")
        ax.set_title(f"wood, {name}")
        for x in (100 / 256, 3, 5, 10):
            ax.axvline(x, color="grey", lw=0.8, ls="--")
        ax.set_xlim(0, 51)
    axes[0].set_ylabel("texels (%)")
    fig.tight_layout()
    fig.savefig(f"{folder}/histogram.png", dpi=110)
    print(f"wrote {folder}/histogram.png")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/bench/wood")
