#!/usr/bin/python3
"""The price list of the ring growing in the paper's sheet (scenes/paper/ring_in_sheet.yaml):
wall time against error for the sheet's level, the filament's resolution, the time-step
tolerance and the Newton mode, each row one `tendril run` of the template as a user runs it.

    bench/price_list/sheet_price_list.py [--quick] [--out DIR] [--tendril PATH]

Errors are against the finest run of the grid (the reference row): the filament's bending energy
U_b and the sheet's membrane energy U_m at l = l_fix (past first sheet contact, before the snap),
each interpolated linearly in l between the accepted steps around it. Writes DIR/
sheet_price_list.csv, DIR/sheet_price_list_context.txt and DIR/sheet_price_list.png (atomically,
each through a temporary file), and keeps every run in DIR/runs/<row>.
"""
import argparse
import csv
import json
import math
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
SCENE = os.path.join(ROOT, "scenes", "paper", "ring_in_sheet.yaml")

# (name, level, resolution, extra --set values); the first row of each grid is the reference.
FULL = dict(l_fix=1.25, l_end=1.27, rows=[("reference", 4, 512, {})] +
            [(f"level{lv}_n{n}", lv, n, {}) for lv in (2, 3, 4) for n in (64, 128, 256)] +
            [("level3_n128_tol10x", 3, 128, {"integrator.error_tolerance": "1e-3"}),
             ("level3_n128_tol0.1x", 3, 128, {"integrator.error_tolerance": "1e-5"}),
             ("level3_n128_full", 3, 128, {"integrator.newton": "full"}),
             ("level3_n128_reuse", 3, 128, {"integrator.newton": "reuse"})])
QUICK = dict(l_fix=1.08, l_end=1.09, rows=[("reference", 3, 128, {})] +
             [(f"level{lv}_n{n}", lv, n, {}) for lv in (2, 3) for n in (64,)] +
             [("level2_n64_full", 2, 64, {"integrator.newton": "full"})])


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def at_l(rows, l_fix, column):
    """column at l = l_fix, linear in l between the two accepted steps around it."""
    pts = [(math.exp(float(r["time"])), float(r[column])) for r in rows]  # l = exp(lambda t), lambda = 1
    for (l0, v0), (l1, v1) in zip(pts, pts[1:]):
        if l0 <= l_fix <= l1:
            return v0 + (v1 - v0) * (l_fix - l0) / (l1 - l0) if l1 > l0 else v1
    raise ValueError(f"the run does not reach l = {l_fix} (last l = {pts[-1][0]:.4f})")


def run_row(tendril, out, name, level, resolution, extra, l_end):
    folder = os.path.join(out, "runs", name)
    cmd = [tendril, "run", SCENE, "--out", folder, "--set", f"level={level}", "--set", f"resolution={resolution}",
           "--set", f"l_end={l_end}"]
    for k, v in extra.items():
        cmd += ["--set", f"{k}={v}"]
    t0 = time.time()
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.time() - t0
    if done.returncode != 0:
        raise RuntimeError(f"{name}: tendril run exited {done.returncode}: {done.stderr.strip().splitlines()[-1:]}")
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "energy.csv")) as f:
        energy = list(csv.DictReader(f))
    return summary, energy, wall, cmd


def plot(rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("sheet_price_list: no matplotlib, no picture", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, label in ((axes[0], "U_b_error", "|U_b / U_b,ref - 1|"), (axes[1], "U_m_error", "|U_m / U_m,ref - 1|")):
        for r in rows[1:]:
            e = max(float(r[key]), 1e-9)
            ax.loglog(float(r["wall_s"]), e, "o")
            ax.annotate(r["row"], (float(r["wall_s"]), e), fontsize=6)
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("ring in the paper's sheet: error at l = %s against wall time" % rows[0]["l_fix"])
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a smaller grid (levels 2-3, 64 elements) to check it runs")
    ap.add_argument("--out", default=None, help="output folder (default out/sheet_price_list[_quick])")
    ap.add_argument("--tendril", default=os.path.join(ROOT, "build", "bin", "tendril"))
    a = ap.parse_args()
    grid = QUICK if a.quick else FULL
    out = a.out or os.path.join(ROOT, "out", "sheet_price_list" + ("_quick" if a.quick else ""))
    os.makedirs(out, exist_ok=True)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    start, load0 = time.time(), os.getloadavg()
    rows, ref = [], None
    for name, level, resolution, extra in grid["rows"]:
        summary, energy, wall, cmd = run_row(a.tendril, out, name, level, resolution, extra, grid["l_end"])
        ub, um = at_l(energy, grid["l_fix"], "filament.bending"), at_l(energy, grid["l_fix"], "sheet.membrane")
        if ref is None:
            ref = (ub, um)
        row = {"row": name, "level": level, "resolution": resolution,
               "settings": " ".join(f"{k}={v}" for k, v in extra.items()) or "template defaults",
               "l_fix": grid["l_fix"], "wall_s": f"{wall:.2f}", "steps": summary["steps"],
               "rejected": summary["rejected_steps"], "newton_iterations": summary["newton_iterations"],
               "factorizations": summary["factorizations"], "U_b": f"{ub:.9e}", "U_m": f"{um:.9e}",
               "U_b_error": f"{abs(ub / ref[0] - 1):.3e}", "U_m_error": f"{abs(um / ref[1] - 1):.3e}"}
        rows.append(row)
        print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
    csv_path = os.path.join(out, "sheet_price_list.csv")
    tmp = csv_path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, csv_path)
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    context = (f"command: {' '.join(sys.argv)}\ncommit: {commit}\nmachine: {platform.processor() or platform.machine()}, "
               f"{os.cpu_count()} cores, load {load0[0]:.2f} at start, {os.getloadavg()[0]:.2f} at end\n"
               f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}\n"
               f"reference: the first row ({grid['rows'][0][1]}, {grid['rows'][0][2]} elements), errors at l = {grid['l_fix']}\n"
               f"total: {time.time() - start:.0f} s\n")
    write_atomic(os.path.join(out, "sheet_price_list_context.txt"), context)
    plot(rows, os.path.join(out, "sheet_price_list.png"))
    print(f"wrote {csv_path}\n{context}", end="")


if __name__ == "__main__":
    main()
