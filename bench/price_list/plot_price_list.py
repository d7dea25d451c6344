#!/usr/bin/python3
"""Draws bench_price_list's table: wall time against each of its three errors (l*, U_b at the
fixed l, the shape at l*), one marker per integrator setting (hollow: the static path, filled:
newmark), one colour per filament resolution. Writes price_list.png next to the CSV (atomically: a temporary file in the same
folder, then a rename) and prints the cheapest settings that meet the sweep's accuracy bar
(l* error below 1e-3 and U_b error below 1 %), overall and per method.

    /usr/bin/python3 bench/price_list/plot_price_list.py OUT/price_list.csv
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

L_STAR_BAR, BENDING_BAR = 1e-3, 1e-2
MARKERS = "os^vDP*X<>ph"
COLUMNS = [("error_l_star", "|l* - l*_ref|", L_STAR_BAR),
           ("error_bending", "|U_b / U_b,ref - 1| at the fixed l", BENDING_BAR),
           ("shape_rms_over_r", "shape at l*: RMS distance / r (aligned)", None)]


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_rows(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for key in ("error_l_star", "error_bending", "shape_rms_over_r", "wall_s", "l_star", "bending_at_l"):
            r[key] = number(r[key])
        r["elements"] = int(r["elements"])
        r["name"] = r["method"] + " " + r["setting"]
    return rows


def passes(r):
    return r["status"] == "ok" and r["error_l_star"] < L_STAR_BAR and r["error_bending"] < BENDING_BAR


def cheapest(rows):
    """The cheapest passing row overall and per method (the reference row, error 0, excluded)."""
    ok = [r for r in rows if passes(r) and r["error_l_star"] > 0]
    picks = {}
    for r in sorted(ok, key=lambda r: r["wall_s"]):
        picks.setdefault("any", r)
        picks.setdefault(r["method"], r)
    return picks


def plotted(r, key):
    return r[key] > 0 and r["wall_s"] > 0  # not the reference (error 0), not failed runs (nan)


def draw(rows, out):
    # Markers are numbered per method, so static and newmark settings share shapes but not fills.
    shown = [r for r in rows if any(plotted(r, k) for k, _, _ in COLUMNS)]
    names = sorted(dict.fromkeys(r["name"] for r in shown), key=lambda n: not n.startswith("static"))
    marker = {}
    for n in names:
        method = n.split()[0]
        marker[n] = MARKERS[sum(1 for m in marker if m.split()[0] == method) % len(MARKERS)]
    hollow = {n: n.startswith("static") for n in names}
    sizes = sorted({r["elements"] for r in shown})
    colours = plt.cm.viridis([i / max(1, len(sizes) - 1) for i in range(len(sizes))])
    fig, axes = plt.subplots(1, 3, figsize=(16, 6.5), sharey=True)
    for ax, (key, label, bar) in zip(axes, COLUMNS):
        for r in rows:
            if not plotted(r, key):
                continue
            c = colours[sizes.index(r["elements"])]
            if hollow[r["name"]]:
                ax.scatter(r[key], r["wall_s"], marker=marker[r["name"]], s=46, facecolors="none", edgecolors=c,
                           linewidths=1.4)
            else:
                ax.scatter(r[key], r["wall_s"], marker=marker[r["name"]], s=42, color=c, edgecolors="black",
                           linewidths=0.4)
        if bar:
            ax.axvline(bar, color="red", linestyle="--", linewidth=1)
            ax.text(bar, 1, " sweep bar", color="red", transform=ax.get_xaxis_transform(), va="top", fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("wall time to first self-contact (s, median)")
    setting_handles = [plt.Line2D([], [], linestyle="", marker=marker[n], markeredgecolor="black",
                                  markerfacecolor="none" if hollow[n] else "grey", label=n) for n in names]
    size_handles = [plt.Line2D([], [], linestyle="", marker="s", color=colours[i], label=f"{n} elements")
                    for i, n in enumerate(sizes)]
    fig.legend(handles=setting_handles, loc="lower left", ncol=3, fontsize=7, frameon=False,
               bbox_to_anchor=(0.04, 0.0))
    fig.legend(handles=size_handles, loc="lower right", ncol=2, fontsize=8, frameon=False,
               bbox_to_anchor=(0.98, 0.0))
    fig.suptitle("Price list: the ring growing in a rigid sphere (sigma = 20) to its first self-contact")
    fig.tight_layout(rect=(0, 0.22, 1, 0.96))
    tmp = os.path.join(os.path.dirname(out) or ".", "." + os.path.basename(out) + ".tmp")
    fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
    os.replace(tmp, out)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_price_list.py OUT/price_list.csv")
    path = sys.argv[1]
    rows = read_rows(path)
    out = os.path.join(os.path.dirname(path) or ".", "price_list.png")
    draw(rows, out)
    print(f"wrote {out}")
    for what, r in cheapest(rows).items():
        print(f"cheapest passing ({what}): {r['name']}, {r['elements']} elements: {r['wall_s']:.3g} s, "
              f"l* error {r['error_l_star']:.2g}, U_b error {r['error_bending']:.2g}, "
              f"shape {r['shape_rms_over_r']:.2g} r")


if __name__ == "__main__":
    main()
