#!/usr/bin/env python3
"""Work-precision plot of bench_newmark_work_precision's CSV, as a standalone SVG.

  python3 bench/newmark/plot_work_precision.py work_precision_out/work_precision.csv [out.svg]

Two log-log panels: tip error against wall time, and against factorization count (explicit
runs, which factorize nothing, appear only in the first). Standard library only, so it runs
wherever the benchmark does.
"""
import csv
import math
import sys
from collections import defaultdict

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"]
W, H, M = 460, 360, 60  # panel size and margin


def decades(lo, hi):
    return list(range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1))


def panel(x0, series, xkey, xlabel):
    pts = [(float(r[xkey]), float(r["tip_error_rel"])) for rows in series.values() for r in rows
           if float(r[xkey]) > 0 and float(r["tip_error_rel"]) > 0]
    xs, ys = decades(min(p[0] for p in pts), max(p[0] for p in pts)), decades(min(p[1] for p in pts), max(p[1] for p in pts))
    def px(v):
        return x0 + M + (math.log10(v) - xs[0]) / (xs[-1] - xs[0]) * (W - 2 * M)
    def py(v):
        return H - M - (math.log10(v) - ys[0]) / (ys[-1] - ys[0]) * (H - 2 * M)
    out = [f'<rect x="{x0 + M}" y="{M}" width="{W - 2 * M}" height="{H - 2 * M}" fill="none" stroke="black"/>']
    for d in xs:
        x = px(10.0 ** d)
        out.append(f'<line x1="{x}" y1="{M}" x2="{x}" y2="{H - M}" stroke="#ddd"/>')
        out.append(f'<text x="{x}" y="{H - M + 18}" font-size="11" text-anchor="middle">1e{d}</text>')
    for d in ys:
        y = py(10.0 ** d)
        out.append(f'<line x1="{x0 + M}" y1="{y}" x2="{x0 + W - M}" y2="{y}" stroke="#ddd"/>')
        out.append(f'<text x="{x0 + M - 6}" y="{y + 4}" font-size="11" text-anchor="end">1e{d}</text>')
    out.append(f'<text x="{x0 + W / 2}" y="{H - 15}" font-size="13" text-anchor="middle">{xlabel}</text>')
    out.append(f'<text x="{x0 + 16}" y="{H / 2}" font-size="13" text-anchor="middle" '
               f'transform="rotate(-90 {x0 + 16} {H / 2})">tip error / L</text>')
    for i, (name, rows) in enumerate(series.items()):
        p = [(px(float(r[xkey])), py(float(r["tip_error_rel"]))) for r in rows
             if float(r[xkey]) > 0 and float(r["tip_error_rel"]) > 0]
        if not p:
            continue
        c = COLORS[i % len(COLORS)]
        if len(p) > 1:
            out.append('<polyline fill="none" stroke="%s" points="%s"/>' % (c, " ".join(f"{a:.1f},{b:.1f}" for a, b in p)))
        out += [f'<circle cx="{a:.1f}" cy="{b:.1f}" r="3.5" fill="{c}"/>' for a, b in p]
    return out


def main():
    path = sys.argv[1]
    target = sys.argv[2] if len(sys.argv) > 2 else path.rsplit(".", 1)[0] + ".svg"
    series = defaultdict(list)
    with open(path) as f:
        for r in csv.DictReader(f):
            series[r["method"]].append(r)
    for rows in series.values():
        rows.sort(key=lambda r: float(r["wall_s"]))
    body = panel(0, series, "wall_s", "wall time (s)") + panel(W, series, "factorizations", "factorizations")
    # The legend sits in the second panel's empty upper right; series without a positive
    # error (the reference run itself) are not drawn and not listed.
    legend = [f'<text x="{2 * W - M - 8}" y="{M + 18 + 16 * i}" font-size="12" text-anchor="end" '
              f'fill="{COLORS[i % len(COLORS)]}">{name}</text>'
              for i, (name, rows) in enumerate(series.items()) if any(float(r["tip_error_rel"]) > 0 for r in rows)]
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W}" height="{H}" font-family="sans-serif">'
           '<rect width="100%" height="100%" fill="white"/>' + "".join(body + legend) + "</svg>\n")
    with open(target, "w") as f:
        f.write(svg)
    print("wrote", target)


if __name__ == "__main__":
    main()
