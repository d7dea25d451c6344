#!/usr/bin/python3
"""Test of `tendril plot`: run a small scene, plot it with --dump, and check that the PNGs are
non-empty images and that the plotted points are exactly the CSV values."""
import csv
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile

SCENE = """bodies:
  - name: filament
    element: reissner_beam
    material: {E: 1.0e9, nu: 0.3333333333}
    section: {r: 0.0005}
    growth: {type: linear, value0: 1, slope: 1}
    mesh: {generator: ring, radius: 0.0095, elements: 64, perturbation: 1.0e-5, seed: 1}
    boundary:
      - {nodes: [0], fix: [ux, uy, uz]}
      - {nodes: [32], fix: [uy]}
      - {nodes: [16], fix: [uz]}
interactions:
  - {type: rigid_cavity, radius: 0.010}
integrator: {type: static, method: arc_length, load_rate: finite_difference, t_end: 0.25, steps: 25, max_steps: 2000}
observers:
  - {type: order_parameters, every: 2, material: {E: 1.0e9}}
  - {type: vtk, every: 10}
"""

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(tendril):
    tmp = tempfile.mkdtemp(prefix="tendril_plot_")
    try:
        scene = os.path.join(tmp, "scene.yaml")
        with open(scene, "w") as f:
            f.write(SCENE)
        out = os.path.join(tmp, "out")
        p = subprocess.run([tendril, "run", scene, "--out", out, "--quiet"], capture_output=True, text=True)
        check(p.returncode == 0, "run failed: " + p.stderr)
        p = subprocess.run([tendril, "plot", out, "--dump"], capture_output=True, text=True)
        check(p.returncode == 0, "plot failed: " + p.stderr)
        plots = os.path.join(out, "plots")
        # scripts/install-deps installs python3-vtk9 and xvfb, so the snapshot is VTK's.
        check("snapshot.png (VTK)" in p.stdout, "the snapshot was not rendered by VTK: " + p.stdout + p.stderr)
        for name in ("energies.png", "order_parameters.png", "snapshot.png"):
            path = os.path.join(plots, name)
            size = png_size(path) if os.path.isfile(path) else None
            check(size is not None and size[0] > 100 and size[1] > 100, name + ": not a PNG image of some size")
            check(os.path.isfile(path) and os.path.getsize(path) > 5000, name + ": (nearly) empty")

        # The filament is in the picture: a tube in its orange over a visible part of the image.
        snap = os.path.join(plots, "snapshot.png")
        if os.path.isfile(snap):
            import matplotlib.image
            img = matplotlib.image.imread(snap)
            orange = ((img[:, :, 0] > img[:, :, 1] + 0.2) & (img[:, :, 0] > img[:, :, 2] + 0.3)).mean()
            check(orange > 0.005, "snapshot: the filament covers %.4f of the picture" % orange)

        # Every plotted simulation point is a CSV value, and every CSV value in range is plotted.
        data = rows(os.path.join(out, "order_parameters.csv"))
        plotted = rows(os.path.join(plots, "plotted.csv"))
        series = {}
        for r in plotted:
            series.setdefault((r["figure"], r["series"]), []).append((float(r["x"]), float(r["y"])))

        def expected(col, positive):
            pts = []
            for r in data:
                x, y = float(r["l"]), float(r[col]) if r[col] else math.nan
                if math.isfinite(y) and (y > 0 or not positive):
                    pts.append((x, y))
            return pts

        for col in ("bending", "torsion"):
            check(series.get(("energies", "sim:" + col)) == expected(col, True), "energies " + col + " differ from the CSV")
        for col in ("turning_disorder", "chirality", "torsional_order", "winding_number", "loops", "self_contacts"):
            check(series.get(("order_parameters", "sim:" + col)) == expected(col, False),
                  "order parameter " + col + " differs from the CSV")
        check(len(series.get(("order_parameters", "sim:phase"), [])) == len(data), "one phase point per row")

        # The reference curves are the reference CSV's, and eq. 1 is pi at l = 1.
        ref = rows(os.path.join(plots, "reference.csv"))
        for col in ("eq1", "folded_n1", "folded_n3"):
            want = [(float(r["l"]), float(r[col])) for r in ref if r[col] and float(r[col]) > 0]
            check(series.get(("energies", "ref:" + col)) == want, "reference " + col + " differs from reference.csv")
        check(abs(float(ref[0]["l"]) - 1) < 1e-15 and abs(float(ref[0]["eq1"]) - math.pi) < 1e-12, "eq. 1 at l = 1 is pi")

        p = subprocess.run([tendril, "plot", os.path.join(tmp, "nowhere")], capture_output=True, text=True)
        check(p.returncode == 2 and "order_parameters.csv" in p.stderr, "a folder without the CSV is bad input (2)")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
