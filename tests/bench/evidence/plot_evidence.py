#!/usr/bin/python3
"""Plots of bench_evidence's CSV tables: plot_evidence.py OUT_DIR (writes PNGs beside the CSVs)."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]


def rows(name):
    path = os.path.join(out, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


STYLE = {"ps": ("tab:blue", "o", "point sampling (spp)"), "ia": ("tab:orange", "s", "IA adaptive (tolerance)"),
         "aa": ("tab:green", "^", "AA adaptive (tolerance)")}


def error_panel(ax, shader, data):
    for method, (colour, marker, label) in STYLE.items():
        pts = [(float(r["cpu_seconds"]), float(r["max_error"]), r["param"]) for r in data if r["method"] == method]
        pts = [p for p in pts if p[0] > 0 and p[1] > 0]
        if not pts:
            continue
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker, color=colour, label=label)
        for x, y, param in pts:
            text = param if method == "ps" else "1/%g" % round(1 / float(param)) if float(param) < 1 else param
            ax.annotate(text, (x, y), textcoords="offset points", xytext=(3, 3), fontsize=6, color=colour)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_title(shader, fontsize=9)
    ax.set_xlabel("CPU time (s)", fontsize=8)
    ax.set_ylabel("max error vs reference", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.tick_params(labelsize=7)


err = rows("error.csv")
if err:
    shaders = list(dict.fromkeys(r["shader"] for r in err))
    res = err[0]["resolution"]
    for s in shaders:
        fig, ax = plt.subplots(figsize=(5, 4))
        error_panel(ax, s, [r for r in err if r["shader"] == s])
        ax.legend(fontsize=7)
        fig.suptitle("%s on the teapot at %s^2: time against maximum error" % (s, res), fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "error_%s.png" % s), dpi=120)
        plt.close(fig)
    n = len(shaders)
    cols = min(3, n)
    rws = math.ceil(n / cols)
    fig, axes = plt.subplots(rws, cols, figsize=(4.2 * cols, 3.4 * rws), squeeze=False)
    for k, s in enumerate(shaders):
        error_panel(axes[k // cols][k % cols], s, [r for r in err if r["shader"] == s])
    for k in range(n, rws * cols):
        axes[k // cols][k % cols].axis("off")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("time against maximum error at %s^2 (reference: %s stratified samples per texel)"
                 % (res, next(r["param"] for r in err if r["method"] == "ref")), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error_all.png"), dpi=110)
    plt.close(fig)

sc = rows("scaling.csv")
if sc:
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for shader in dict.fromkeys(r["shader"] for r in sc):
        for threads in dict.fromkeys(r["threads"] for r in sc):
            pts = [(int(r["resolution"]), float(r["seconds"])) for r in sc if r["shader"] == shader and r["threads"] == threads]
            axes[0].plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label="%s, %s thread(s)" % (shader, threads))
        t1 = {int(r["resolution"]): float(r["seconds"]) for r in sc if r["shader"] == shader and r["threads"] == "1"}
        t2 = {int(r["resolution"]): float(r["seconds"]) for r in sc if r["shader"] == shader and r["threads"] == "2"}
        common = sorted(set(t1) & set(t2))
        if common:
            axes[1].plot(common, [t1[x] / t2[x] for x in common], marker="o", label=shader)
    axes[0].set_xscale("log", base=2)
    axes[0].set_yscale("log")
    axes[0].set_xlabel("resolution (texels per side)")
    axes[0].set_ylabel("AA bake time (s)")
    axes[0].grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[1].set_xscale("log", base=2)
    axes[1].set_xlabel("resolution (texels per side)")
    axes[1].set_ylabel("speed-up, 2 threads over 1")
    axes[1].axhline(2.0, color="grey", linestyle="--", linewidth=0.8)
    axes[1].grid(True, alpha=0.3)
    axes[1].legend(fontsize=7)
    fig.suptitle("scaling (tolerance %s)" % sc[0]["tolerance"])
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=110)
    plt.close(fig)

sy = rows("symbols.csv")
if sy:
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for mode, colour in (("fixed", "tab:purple"), ("adaptive", "tab:green")):
        pts = [(int(r["symbols"]), float(r["mean_width"]), float(r["seconds"])) for r in sy if r["mode"] == mode]
        axes[0].plot([p[0] for p in pts], [p[1] for p in pts], marker="o", color=colour,
                     label="%s: mean bound width" % mode)
        axes[1].plot([p[0] for p in pts], [p[2] for p in pts], marker="o", color=colour, label="%s: time" % mode)
    axes[0].set_xlabel("symbol budget K")
    axes[0].set_ylabel("mean per-texel bound width")
    axes[0].set_yscale("log")
    axes[1].set_xlabel("symbol budget K")
    axes[1].set_ylabel("time (s)")
    for a in axes:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle("%s at %s^2: K against bound width and time (fixed: every texel once; adaptive: tolerance %s)"
                 % (sy[0]["shader"], sy[0]["resolution"], sy[0]["tolerance"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "symbols.png"), dpi=110)
    plt.close(fig)
