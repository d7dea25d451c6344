#!/usr/bin/python3
"""tendril plot OUTDIR: the pictures a reader of the paper looks at first, from a run's output.

  energies.png          U_b, U_t, U_m (in E_f I_f / R_f) against l on log axes, with the
                        analytic references of `tendril reference` (eq. 1, eq. 2, folded
                        relation, first contact l*)
  order_parameters.png  D, 1 - S, <theta_3^2> L^2, winding, self-contacts and loops, phase
  snapshot.png          the last saved shape (vtk/*.pvd): filament as a tube, sheets
                        translucent, rendered by VTK (tendril-snapshot, under xvfb-run when
                        there is no display); matplotlib's 3D axes when VTK cannot render

Reads OUTDIR/order_parameters.csv and order_parameters.json (the order_parameters observer)
and OUTDIR/vtk/*.pvd when present. Writes OUTDIR/plots/ (or --out). With --dump it also
writes plots/plotted.csv (every plotted point: figure, series, x, y) and plots/reference.csv.
Exit status: 0 done, 2 bad input (missing files or options), 1 failure.
"""
import argparse
import base64
import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402


def fail(msg, status=2):
    print("tendril plot: " + msg, file=sys.stderr)
    sys.exit(status)


def number(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


class Dump:
    """Every point handed to matplotlib, so a test can compare it with the CSV."""

    def __init__(self):
        self.rows = []

    def series(self, figure, name, xs, ys):
        for x, y in zip(xs, ys):
            self.rows.append((figure, name, x, y))

    def write(self, path):
        tmp = path + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["figure", "series", "x", "y"])
            for fig, name, x, y in self.rows:
                w.writerow([fig, name, repr(x), repr(y)])
        os.replace(tmp, path)


def column(rows, x, y, positive=False):
    xs, ys = [], []
    for r in rows:
        a, b = number(r.get(x)), number(r.get(y))
        if math.isfinite(a) and math.isfinite(b) and (b > 0 or not positive):
            xs.append(a)
            ys.append(b)
    return xs, ys


def reference_table(here, sigma, gamma, l_max):
    exe = os.path.join(here, "tendril-reference")
    if not os.access(exe, os.X_OK):
        fail("cannot find tendril-reference next to " + here, 1)
    cmd = [exe, "--sigma", repr(sigma), "--l", "1:" + repr(max(l_max, 1.1)), "--points", "80", "--n", "1,3,9"]
    if gamma:
        cmd += ["--gamma", repr(gamma)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        fail("tendril-reference failed: " + p.stderr.strip(), 1)
    return p.stdout


def plot_energies(rows, ref_rows, dump, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for name, label, style in (("bending", "$U_b$", "o-"), ("torsion", "$U_t$", "s-"), ("membrane", "$U_m$", "^-")):
        xs, ys = column(rows, "l", name, positive=True)
        if xs:
            ax.plot(xs, ys, style, ms=3, lw=1, label=label + " (simulation)")
            dump.series("energies", "sim:" + name, xs, ys)
    for name, label, style in (("eq1", "eq. 1 (e-cone rim)", "k-"), ("eq2", "eq. 2 (spiral)", "k--"),
                               ("folded_n1", "$n\\pi R_f/R_b$, n = 1", "C7:"),
                               ("folded_n3", "n = 3", "C7-."), ("folded_n9", "n = 9", "C7--")):
        xs, ys = column(ref_rows, "l", name, positive=True)
        if xs:
            ax.plot(xs, ys, style, lw=1.2, label=label)
            dump.series("energies", "ref:" + name, xs, ys)
    if ref_rows:
        for name, style in (("l_star", "C3"), ("l_star_thin", "C1")):
            v = number(ref_rows[0].get(name))
            if math.isfinite(v):
                ax.axvline(v, color=style, lw=0.8, ls=":", label="$l^*$" + (" (r→0)" if name.endswith("thin") else ""))
                dump.series("energies", "ref:" + name, [v], [math.nan])
    ax.set_xscale("log")
    ax.set_yscale("log")
    # An unbent ring starts from ~0 energy: keep the axis on the range the references span.
    bottom, top = ax.get_ylim()
    ax.set_ylim(max(bottom, 1e-2), top)
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())  # 1.2, not 1.2 x 10^0
    ax.xaxis.set_minor_formatter(matplotlib.ticker.ScalarFormatter())
    ax.set_xlabel("$l = L/L_0$")
    ax.set_ylabel("$U R_f / (E_f I_f)$")
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_order_parameters(rows, meta, dump, path):
    panels = (("turning_disorder", "turning disorder $D$", "disorder"),
              ("chirality", "chirality $1-S$", "chirality"),
              ("torsional_order", r"$\langle\vartheta_3^2\rangle L^2$", "torsion"),
              ("winding_number", "winding number $n$", None),
              ("loops", "loops / self-contacts", None),
              ("phase", "phase", None))
    fig, axes = plt.subplots(3, 2, figsize=(8, 8), sharex=True)
    thresholds = meta.get("thresholds", {})
    phases = ["ring", "spiral", "classical", "folded", "warped", "mixed"]
    for ax, (name, label, thr) in zip(axes.flat, panels):
        if name == "phase":
            xs = [number(r["l"]) for r in rows if r.get("phase") in phases]
            ys = [float(phases.index(r["phase"])) for r in rows if r.get("phase") in phases]
            ax.plot(xs, ys, "o", ms=3)
            ax.set_yticks(range(len(phases)))
            ax.set_yticklabels(phases, fontsize=7)
            dump.series("order_parameters", "sim:phase", xs, ys)
        else:
            xs, ys = column(rows, "l", name)
            ax.plot(xs, ys, "o-", ms=3, lw=1)
            dump.series("order_parameters", "sim:" + name, xs, ys)
            if name == "loops":
                xs2, ys2 = column(rows, "l", "self_contacts")
                ax.plot(xs2, ys2, "s--", ms=3, lw=1)
                dump.series("order_parameters", "sim:self_contacts", xs2, ys2)
            if thr and thr in thresholds:
                ax.axhline(thresholds[thr], color="C3", lw=0.8, ls=":")
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, lw=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("$l = L/L_0$")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def read_vtu(path):
    """Points and cells of one VTU written by the vtk observer (ascii or base64, UInt64 headers)."""
    root = ET.parse(path).getroot()
    header = "<Q" if root.get("header_type", "UInt32") == "UInt64" else "<I"
    sizes = {"Float64": ("d", 8), "Float32": ("f", 4), "Int64": ("q", 8), "Int32": ("i", 4), "UInt8": ("B", 1)}

    def values(el):
        code, width = sizes[el.get("type")]
        text = (el.text or "").strip()
        if el.get("format") == "ascii":
            return [float(v) for v in text.split()]
        raw = base64.b64decode(text)
        skip = struct.calcsize(header)
        (nbytes,) = struct.unpack(header, raw[:skip])
        return list(struct.unpack("<%d%s" % (nbytes // width, code), raw[skip:skip + nbytes]))

    piece = root.find("UnstructuredGrid/Piece")
    pts = values(piece.find("Points/DataArray"))
    points = [pts[i:i + 3] for i in range(0, len(pts), 3)]
    arrays = {a.get("Name"): a for a in piece.find("Cells")}
    conn, offsets, types = (values(arrays[k]) for k in ("connectivity", "offsets", "types"))
    cells, start = [], 0
    for off, t in zip(offsets, types):
        cells.append((int(t), [int(c) for c in conn[start:int(off)]]))
        start = int(off)
    return points, cells


def last_datasets(vtk_dir):
    out = []
    for name in sorted(os.listdir(vtk_dir)):
        if not name.endswith(".pvd"):
            continue
        sets = ET.parse(os.path.join(vtk_dir, name)).getroot().findall("Collection/DataSet")
        if sets:
            out.append((name[:-4], os.path.join(vtk_dir, sets[-1].get("file"))))
    return out


def vtk_snapshot(here, vtus, path, radius):
    """The snapshot by VTK (tendril-snapshot); returns None on success, else why not."""
    script = os.path.join(here, "tendril-snapshot")
    if not os.path.isfile(script):
        script = os.path.join(here, "tendril-snapshot.py")
    cmd = [sys.executable, script, "--out", path] + (["--tube-radius", repr(radius)] if radius else []) + vtus
    if not os.environ.get("DISPLAY"):
        xvfb = shutil.which("xvfb-run")
        if not xvfb:
            return "no display and no xvfb-run (Debian's xvfb)"
        cmd = [xvfb, "-a", "-s", "-screen 0 1280x1024x24"] + cmd
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.TimeoutExpired) as e:
        return str(e)
    if p.returncode != 0 or "snapshot: VTK" not in p.stdout:
        lines = (p.stderr or p.stdout).strip().splitlines()
        return lines[-1] if lines else "exit status %d" % p.returncode
    return None


def plot_snapshot(vtk_dir, path):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: F401 (registers 3D axes)
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="3d")
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    drew = False
    for i, (body, vtu) in enumerate(last_datasets(vtk_dir)):
        points, cells = read_vtu(vtu)
        for p in points:
            for k in range(3):
                lo[k], hi[k] = min(lo[k], p[k]), max(hi[k], p[k])
        tris = [[points[c] for c in conn] for t, conn in cells if t == 5]
        if tris:
            ax.add_collection3d(Poly3DCollection(tris, alpha=0.15, facecolor="C0", edgecolor="none"))
            drew = True
        for t, conn in cells:
            if t == 3:
                xs, ys, zs = zip(*(points[c] for c in conn))
                ax.plot(xs, ys, zs, color="C%d" % (1 + i), lw=3, solid_capstyle="round")
                drew = True
    if not drew:
        plt.close(fig)
        return False
    span = max(h - l for h, l in zip(hi, lo)) / 2
    for k, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        mid = (hi[k] + lo[k]) / 2
        setter(mid - span, mid + span)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def main(argv):
    ap = argparse.ArgumentParser(prog="tendril plot", description=__doc__.split("\n")[0])
    ap.add_argument("outdir", help="a run's output folder")
    ap.add_argument("--out", help="where to write the PNGs (default OUTDIR/plots)")
    ap.add_argument("--sigma", type=float, help="R / r for the references (default from order_parameters.json)")
    ap.add_argument("--gamma", type=float, help="(R / h)^2 of the sheet for the references (default: rigid)")
    ap.add_argument("--dump", action="store_true", help="also write plotted.csv and reference.csv")
    ap.add_argument("--no-snapshot", action="store_true", help="skip snapshot.png")
    args = ap.parse_args(argv)

    csv_path = os.path.join(args.outdir, "order_parameters.csv")
    json_path = os.path.join(args.outdir, "order_parameters.json")
    if not os.path.isfile(csv_path):
        fail(csv_path + ": not found (add an order_parameters observer to the scene)")
    rows = read_table(csv_path)
    meta = {}
    if os.path.isfile(json_path):
        with open(json_path) as f:
            meta = json.load(f)
    sigma = args.sigma
    if sigma is None:
        if not meta.get("R_f") or not meta.get("radius"):
            fail(json_path + ": no R_f and radius to take sigma from; give --sigma")
        sigma = meta["R_f"] / meta["radius"] + 1  # rigid cavity: R = R_f + r
    if not sigma > 2:
        fail("--sigma must exceed 2")
    out = args.out or os.path.join(args.outdir, "plots")
    os.makedirs(out, exist_ok=True)

    here = os.path.dirname(os.path.realpath(__file__))
    l_max = max([number(r.get("l")) for r in rows if math.isfinite(number(r.get("l")))] or [1.0])
    ref_text = reference_table(here, sigma, args.gamma, l_max)
    ref_rows = list(csv.DictReader(ref_text.splitlines()))
    dump = Dump()
    plot_energies(rows, ref_rows, dump, os.path.join(out, "energies.png"))
    plot_order_parameters(rows, meta, dump, os.path.join(out, "order_parameters.png"))
    written = ["energies.png", "order_parameters.png"]
    vtk_dir = os.path.join(args.outdir, "vtk")
    if not args.no_snapshot and os.path.isdir(vtk_dir):
        path = os.path.join(out, "snapshot.png")
        vtus = [vtu for _, vtu in last_datasets(vtk_dir)]
        why_not = vtk_snapshot(here, vtus, path, meta.get("radius")) if vtus else "no datasets"
        if why_not is None:
            written.append("snapshot.png (VTK)")
        elif vtus and plot_snapshot(vtk_dir, path):
            print("tendril plot: snapshot drawn with matplotlib; VTK could not render it: " + why_not, file=sys.stderr)
            written.append("snapshot.png (matplotlib)")
    if args.dump:
        dump.write(os.path.join(out, "plotted.csv"))
        with open(os.path.join(out, "reference.csv.tmp"), "w") as f:
            f.write(ref_text)
        os.replace(os.path.join(out, "reference.csv.tmp"), os.path.join(out, "reference.csv"))
    print("tendril plot: wrote " + ", ".join(os.path.join(out, w) for w in written))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
