#!/usr/bin/python3
"""The price list of the ring growing with friction in the rigid sphere
(scenes/paper/ring_in_rigid_sphere_contact.yaml, Fig. 4a's scene): wall time against error for
the time-step tolerance, how rotations enter the error norm and the Newton mode, each row one
`tendril run` of the template as a user runs it, past first self-contact.

    bench/price_list/friction_price_list.py [--quick] [--out DIR] [--tendril PATH]

For each friction coefficient mu of the grid the rows run to l = l_end and are compared with
that mu's reference row (the finest time-step tolerance): the filament's bending energy U_b at
l = l_fix (linear in l between the accepted steps around it), the first self-contact l* (far
distance = 2r) and the turning disorder D at the end. With friction the path matters (stick or
slip at each contact), so the error in U_b past contact is the one that says whether a setting
follows the converged path. Writes DIR/friction_price_list.csv (after every row),
DIR/friction_price_list_context.txt and DIR/friction_price_list.png, atomically, and keeps
every run in DIR/runs/<row>.
"""
import argparse
import os
import sys
import time

from sheet_price_list import at_l, first_self_contact, run_template, save_figure, write_context, write_csv

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
SCENE = os.path.join(ROOT, "scenes", "paper", "ring_in_rigid_sphere_contact.yaml")

GYRATION = {"integrator.rotation_error": "gyration"}
RADIANS = {"integrator.rotation_error": "radians"}


def tol(value):
    return {"integrator.error_tolerance": value}


# (name, extra --set values); the first row of each mu is its reference.
SETTINGS = [("reference", dict(GYRATION, **tol("1e-5"))),
            ("radians_3e-4", dict(RADIANS, **tol("3e-4"))),  # the template's before 2026-12
            ("radians_3e-4_full", dict(RADIANS, **tol("3e-4"), **{"integrator.newton": "full"})),
            ("radians_1e-4", dict(RADIANS, **tol("1e-4"))),
            ("gyration_3e-4", dict(GYRATION, **tol("3e-4"))),
            ("gyration_1e-4", dict(GYRATION, **tol("1e-4"))),  # the template's
            ("gyration_3e-5", dict(GYRATION, **tol("3e-5")))]
FULL = dict(mus=(0, 0.3, 1), resolution=128, l_fix=2.45, l_end=2.5, rows=SETTINGS)
QUICK = dict(mus=(1,), resolution=64, l_fix=2.15, l_end=2.2,
             rows=[("reference", dict(GYRATION, **tol("3e-5"))), ("radians_3e-4", dict(RADIANS, **tol("3e-4"))),
                   ("template", {})])


def run_row(tendril, out, name, settings):
    summary, energy, order, wall, _ = run_template(tendril, SCENE, os.path.join(out, "runs", name), settings)
    if summary.get("status") != "finished":
        raise RuntimeError(f"{name}: the run stopped before l_end ({summary.get('stop_reason')})")
    return summary, energy, order, wall


def plot(rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("friction_price_list: no matplotlib, no picture", file=sys.stderr)
        return
    mus = sorted({r["mu"] for r in rows}, key=float)
    fig, axes = plt.subplots(1, len(mus), figsize=(4.5 * len(mus), 4), squeeze=False)
    for ax, mu in zip(axes[0], mus):
        for r in rows:
            if r["mu"] != mu or r["row"] == "reference":
                continue
            e = max(float(r["U_b_error"]), 1e-9)
            ax.loglog(float(r["wall_s"]), e, "s" if "radians" in r["row"] else "o")
            ax.annotate(r["row"], (float(r["wall_s"]), e), fontsize=6)
        ax.set_title("mu = %s" % mu, fontsize=9)
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel("|U_b / U_b,ref - 1| at l = %s" % rows[0]["l_fix"])
        ax.grid(True, which="both", alpha=0.3)
    fig.suptitle("ring in the rigid sphere with friction: error against wall time", fontsize=10)
    save_figure(fig, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="mu = 1 at 64 elements to l = 2.2, three rows, to check it runs")
    ap.add_argument("--out", default=None, help="output folder (default out/friction_price_list[_quick])")
    ap.add_argument("--tendril", default=os.path.join(ROOT, "build", "bin", "tendril"))
    a = ap.parse_args()
    grid = QUICK if a.quick else FULL
    out = a.out or os.path.join(ROOT, "out", "friction_price_list" + ("_quick" if a.quick else ""))
    os.makedirs(out, exist_ok=True)
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    start, load0 = time.time(), os.getloadavg()
    rows = []
    csv_path = os.path.join(out, "friction_price_list.csv")
    for mu in grid["mus"]:
        ref = None
        for name, extra in grid["rows"]:
            settings = dict({"mu": mu, "resolution": grid["resolution"], "l_end": grid["l_end"]}, **extra)
            summary, energy, order, wall = run_row(a.tendril, out, f"mu{mu}_{name}", settings)
            ub = at_l(energy, grid["l_fix"], "filament.bending")
            l_star, d_end = first_self_contact(order), float(order[-1]["turning_disorder"])
            if ref is None:
                ref = (ub, l_star, d_end)
            row = {"mu": mu, "row": name, "resolution": grid["resolution"],
                   "settings": " ".join(f"{k}={v}" for k, v in extra.items()) or "template defaults",
                   "l_fix": grid["l_fix"], "wall_s": f"{wall:.2f}", "steps": summary["steps"],
                   "rejected": summary["rejected_steps"], "newton_iterations": summary["newton_iterations"],
                   "factorizations": summary["factorizations"], "U_b": f"{ub:.6e}",
                   "U_b_error": f"{abs(ub / ref[0] - 1):.3e}", "l_star": f"{l_star:.5f}",
                   "l_star_error": f"{l_star - ref[1]:+.5f}", "D_end": f"{d_end:.4f}",
                   "D_error": f"{d_end - ref[2]:+.4f}"}
            rows.append(row)
            print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)
            write_csv(csv_path, rows)
    reference = " ".join(f"{k}={v}" for k, v in grid["rows"][0][1].items())
    context = write_context(os.path.join(out, "friction_price_list_context.txt"), start, load0,
                            f"the first row of each mu ({reference}), {grid['resolution']} elements, "
                            f"U_b at l = {grid['l_fix']}")
    plot(rows, os.path.join(out, "friction_price_list.png"))
    print(f"wrote {csv_path}\n{context}", end="")


if __name__ == "__main__":
    main()
