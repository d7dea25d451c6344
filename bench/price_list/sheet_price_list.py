#!/usr/bin/python3
"""The price list of the ring growing in the paper's sheet (scenes/paper/ring_in_sheet.yaml):
wall time against error for the sheet's level, the filament's resolution, the time-step
tolerance, the Newton mode and the shell's quadrature, each row one `tendril run` of the
template as a user runs it.

    bench/price_list/sheet_price_list.py [--quick | --past-contact | --levels] [--out DIR] [--tendril PATH]

Errors are against the finest run of the grid (the reference row): the filament's bending energy
U_b and the sheet's membrane energy U_m at l = l_fix (past first sheet contact, before the snap),
each interpolated linearly in l between the accepted steps around it. `--past-contact` runs
through the snap out of the plane (l ~ 2.03) and the filament's first self-contact (l* ~ 2.71)
to l = 3.2 and compares there: l* (where the order parameters' far distance falls to 2r), the
snap's l (the largest kinetic energy), U_b and U_m at l = 3.1, and the strands and phase at the
end. `--levels` compares levels 3 and 4 with a level-5 sheet, the paper's, at l = 1.25.
Writes DIR/sheet_price_list.csv (after every row, so a grid stopped halfway keeps the rows it
ran), DIR/sheet_price_list_context.txt and DIR/sheet_price_list.png (atomically, each through a
temporary file), and keeps every run in DIR/runs/<row>.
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
             ("level3_n128_reuse", 3, 128, {"integrator.newton": "reuse"}),
             # the shell's Gauss points per triangle (the template's: 3)
             ("level3_n128_quad1", 3, 128, {"bodies.sheet.quadrature": "1"}),
             ("level3_n128_quad6", 3, 128, {"bodies.sheet.quadrature": "6"}),
             ("level4_n128_quad6", 4, 128, {"bodies.sheet.quadrature": "6"})])
# The sheet's level against the paper's level 5 (20480 triangles), at the same l as FULL: what
# the level-4 rows of FULL are off by in the sheet.
LEVELS = dict(l_fix=1.25, l_end=1.27, rows=[("reference", 5, 512, {})] +
              [(f"level4_n{n}", 4, n, {}) for n in (512, 256, 128)] + [("level3_n128", 3, 128, {})])
# Past the snap and the first self-contact: the first fold follows at l ~ 3.36 (level 3), beyond
# what a level-4 reference affords here.
PAST = dict(l_fix=3.1, l_end=3.2, rows=[("reference", 4, 256, {})] +
            [(f"level{lv}_n{n}", lv, n, {}) for lv in (2, 3) for n in (64, 128)] +
            [("level3_n128_reuse", 3, 128, {"integrator.newton": "reuse"}),
             ("level4_n128", 4, 128, {})])
QUICK = dict(l_fix=1.08, l_end=1.09, rows=[("reference", 3, 128, {})] +
             [(f"level{lv}_n{n}", lv, n, {}) for lv in (2, 3) for n in (64,)] +
             [("level2_n64_full", 2, 64, {"integrator.newton": "full"})])


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def write_csv(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def write_context(path, start, load0, reference):
    """Writes (atomically) and returns what the numbers were measured with: command, commit,
    machine, load at start and end, BLAS threads, the reference and the total time."""
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    context = (f"command: {' '.join(sys.argv)}\ncommit: {commit}\nmachine: {platform.processor() or platform.machine()}, "
               f"{os.cpu_count()} cores, load {load0[0]:.2f} at start, {os.getloadavg()[0]:.2f} at end\n"
               f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}\n"
               f"reference: {reference}\ntotal: {time.time() - start:.0f} s\n")
    write_atomic(path, context)
    return context


def at_l(rows, l_fix, column):
    """column at l = l_fix, linear in l between the two accepted steps around it."""
    pts = [(math.exp(float(r["time"])), float(r[column])) for r in rows]  # l = exp(lambda t), lambda = 1
    for (l0, v0), (l1, v1) in zip(pts, pts[1:]):
        if l0 <= l_fix <= l1:
            return v0 + (v1 - v0) * (l_fix - l0) / (l1 - l0) if l1 > l0 else v1
    raise ValueError(f"the run does not reach l = {l_fix} (last l = {pts[-1][0]:.4f})")


def run_template(tendril, scene, folder, settings):
    """One `tendril run` of a template with --set values (an ordered dict), as a user runs it;
    its summary, energy.csv and order_parameters.csv rows (empty without that observer), the
    wall time and the command."""
    cmd = [tendril, "run", scene, "--out", folder, "--quiet"]
    for k, v in settings.items():
        cmd += ["--set", f"{k}={v}"]
    t0 = time.time()
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.time() - t0
    if done.returncode != 0:
        raise RuntimeError(f"{folder}: tendril run exited {done.returncode}: {done.stderr.strip().splitlines()[-1:]}")
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "energy.csv")) as f:
        energy = list(csv.DictReader(f))
    order = []
    if os.path.exists(os.path.join(folder, "order_parameters.csv")):
        with open(os.path.join(folder, "order_parameters.csv")) as f:
            order = list(csv.DictReader(f))
    return summary, energy, order, wall, cmd


def run_row(tendril, out, name, level, resolution, extra, l_end):
    return run_template(tendril, SCENE, os.path.join(out, "runs", name),
                        dict({"level": level, "resolution": resolution, "l_end": l_end}, **extra))


FILAMENT_RADIUS = 0.0005  # the template's r (m)


def first_self_contact(order):
    """l where the far distance (between centreline parts more than an eighth of the ring apart)
    first falls to 2r, linear between the accepted steps around it; nan if it never does."""
    pts = [(float(r["l"]), float(r["far_distance"])) for r in order]
    for (l0, d0), (l1, d1) in zip(pts, pts[1:]):
        if d0 > 2 * FILAMENT_RADIUS >= d1:
            return l0 + (l1 - l0) * (d0 - 2 * FILAMENT_RADIUS) / (d0 - d1)
    return math.nan


def snap(energy):
    """l at the largest kinetic energy of filament and sheet: the snap out of the plane."""
    best = max(energy, key=lambda r: float(r["filament.kinetic"]) + float(r["sheet.kinetic"]))
    return math.exp(float(best["time"]))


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
    save_figure(fig, path)


def save_figure(fig, path):
    """Lays out and writes a picture atomically (through a temporary file beside it)."""
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a smaller grid (levels 2-3, 64 elements) to check it runs")
    ap.add_argument("--past-contact", action="store_true",
                    help="through the snap and the first self-contact to l = 3.2 (about two hours)")
    ap.add_argument("--levels", action="store_true",
                    help="levels 3 and 4 against a level-5 sheet (the paper's) at l = 1.25 (about an hour)")
    ap.add_argument("--out", default=None,
                    help="output folder (default out/sheet_price_list[_quick|_past_contact|_levels])")
    ap.add_argument("--tendril", default=os.path.join(ROOT, "build", "bin", "tendril"))
    a = ap.parse_args()
    if a.quick + a.past_contact + a.levels > 1:
        ap.error("--quick, --past-contact and --levels are different grids: choose one")
    grid = QUICK if a.quick else PAST if a.past_contact else LEVELS if a.levels else FULL
    suffix = "_quick" if a.quick else "_past_contact" if a.past_contact else "_levels" if a.levels else ""
    out = a.out or os.path.join(ROOT, "out", "sheet_price_list" + suffix)
    os.makedirs(out, exist_ok=True)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    start, load0 = time.time(), os.getloadavg()
    rows, ref = [], None
    csv_path = os.path.join(out, "sheet_price_list.csv")
    for name, level, resolution, extra in grid["rows"]:
        summary, energy, order, wall, cmd = run_row(a.tendril, out, name, level, resolution, extra, grid["l_end"])
        if summary.get("status") != "finished":
            raise RuntimeError(f"{name}: the run stopped before l_end ({summary.get('stop_reason')})")
        ub, um = at_l(energy, grid["l_fix"], "filament.bending"), at_l(energy, grid["l_fix"], "sheet.membrane")
        l_star, l_snap = first_self_contact(order), snap(energy)
        if ref is None:
            ref = (ub, um, l_star, l_snap)
        row = {"row": name, "level": level, "resolution": resolution,
               "settings": " ".join(f"{k}={v}" for k, v in extra.items()) or "template defaults",
               "l_fix": grid["l_fix"], "wall_s": f"{wall:.2f}", "steps": summary["steps"],
               "rejected": summary["rejected_steps"], "refused": summary["refused_steps"],
               "newton_iterations": summary["newton_iterations"],
               "factorizations": summary["factorizations"], "U_b": f"{ub:.9e}", "U_m": f"{um:.9e}",
               "U_b_error": f"{abs(ub / ref[0] - 1):.3e}", "U_m_error": f"{abs(um / ref[1] - 1):.3e}"}
        if a.past_contact:
            last = order[-1] if order else {}
            row.update({"l_star": f"{l_star:.5f}", "l_star_error": f"{l_star - ref[2]:+.5f}",
                        "l_snap": f"{l_snap:.4f}", "l_snap_error": f"{l_snap - ref[3]:+.4f}",
                        "strands_end": last.get("strands", ""), "phase_end": last.get("phase", "")})
        rows.append(row)
        print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
        write_csv(csv_path, rows)
    context = write_context(os.path.join(out, "sheet_price_list_context.txt"), start, load0,
                            f"the first row ({grid['rows'][0][1]}, {grid['rows'][0][2]} elements), errors at l = {grid['l_fix']}")
    plot(rows, os.path.join(out, "sheet_price_list.png"))
    print(f"wrote {csv_path}\n{context}", end="")


if __name__ == "__main__":
    main()
