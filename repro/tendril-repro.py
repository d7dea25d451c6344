#!/usr/bin/python3
"""tendril repro CASE [--size quick|full] [--out DIR] [--keep]: a result of the paper, rerun.

Each case runs the scenes it needs with the installed tendril, prints what it reproduces, the
paper's value and ours side by side with the wall time, and writes the table it printed to
OUT/CASE.csv. `--size quick` (the default) is the smallest size that still shows the result
(seconds to a minute); `--size full` is the size the comparison in repro/README.md was made at.
`tendril repro --list` names the cases.
Exit status: 0 reproduced within the stated tolerance, 1 not reproduced or a run failed,
2 bad input.
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.realpath(__file__))
# Scenes: installed beside the programs (share/tendril/scenes), else the source tree's
# (the build copies this script with the source folder written below).
SOURCE_SCENES = "@TENDRIL_SOURCE_SCENES@"


class InputError(Exception):
    pass


def scenes_dir():
    for d in (os.environ.get("TENDRIL_SCENES", ""), os.path.join(HERE, "..", "share", "tendril", "scenes"),
              SOURCE_SCENES):
        if d and os.path.isfile(os.path.join(d, "paper", "ring_in_rigid_sphere.yaml")):
            return os.path.realpath(d)
    raise InputError("cannot find the scenes (set TENDRIL_SCENES to the scenes/ folder)")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


class Runner:
    """Runs scenes with the tendril beside this script, each in its own folder under `root`."""

    def __init__(self, root):
        self.root = root
        self.tendril = os.path.join(HERE, "tendril")
        if not os.access(self.tendril, os.X_OK):
            raise InputError(self.tendril + ": not found (tendril repro runs the tendril installed beside it)")
        self.scenes = scenes_dir()

    def run(self, name, scene, settings):
        """Runs scene (relative to scenes/) with --set settings; returns (output folder, wall s)."""
        out = os.path.join(self.root, name)
        shutil.rmtree(out, ignore_errors=True)
        cmd = [self.tendril, "run", os.path.join(self.scenes, scene), "--out", out, "--quiet"]
        for k, v in settings.items():
            cmd += ["--set", "%s=%s" % (k, v)]
        start = time.monotonic()
        p = subprocess.run(cmd, capture_output=True, text=True)
        wall = time.monotonic() - start
        if p.returncode != 0:
            tail = "\n".join((p.stderr or p.stdout).strip().splitlines()[-5:])
            raise RuntimeError("%s failed (exit %d):\n%s\ncommand: %s" % (name, p.returncode, tail, " ".join(cmd)))
        return out, wall

    def reference(self, *args):
        p = subprocess.run([self.tendril, "reference"] + list(args), capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError("tendril reference failed: " + p.stderr.strip())
        return list(csv.DictReader(p.stdout.splitlines()))


def crossing(rows, x_key, y_key, level):
    """The x at which y first falls to `level`, linear between the two rows around it."""
    prev = None
    for r in rows:
        x, y = number(r.get(x_key)), number(r.get(y_key))
        if not (math.isfinite(x) and math.isfinite(y)):
            continue
        if y <= level:
            if prev is None:
                return x
            w = (prev[1] - level) / (prev[1] - y)
            return prev[0] + w * (x - prev[0])
        prev = (x, y)
    return math.nan


def print_table(title, header, rows, csv_path):
    widths = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(header)]
    print(title)
    print("  " + "  ".join(str(h).rjust(w) for h, w in zip(header, widths)))
    for r in rows:
        print("  " + "  ".join(str(c).rjust(w) for c, w in zip(r, widths)))
    tmp = csv_path + ".tmp%d" % os.getpid()
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, csv_path)


# ---------------------------------------------------------------- cases

def first_contact(runner, size, out):
    """First self-contact l* of a ring growing in a rigid frictionless sphere, against sigma.

    The paper: l* = 2.127 for r -> 0 (the m = 2 saddle's far points meet; Guven & Vazquez-
    Montejo 2012). Ours: the l at which the smallest distance between far-apart centreline
    segments (order_parameters' far_distance) falls to 2r, for sigma = 20, 40, 80, against the
    finite-r reference of `tendril reference` at each sigma; then the r -> 0 limit by fitting
    l* = a + b / sigma through the runs.
    """
    quick = size == "quick"
    sigmas = [20, 40] if quick else [20, 40, 80]
    settings = {"resolution": 64, "steps": 60} if quick else {"resolution": 256, "steps": 400}
    tolerance = 0.01 if quick else 0.003  # relative, against the finite-r reference
    rows, ok, fit = [], True, []
    for sigma in sigmas:
        ref = runner.reference("--sigma", str(sigma), "--l", "1:1.01", "--points", "2")[0]
        lstar_ref, lstar_thin = number(ref["l_star"]), number(ref["l_star_thin"])
        # The costly chirality is not needed here (observers.1 is the template's order_parameters).
        run_dir, wall = runner.run("first_contact_sigma%d" % sigma, "paper/ring_in_rigid_sphere.yaml",
                                   dict(settings, sigma=sigma, l_end=round(lstar_thin + 0.1, 3),
                                        **{"observers.1.compute.chirality": "false", "observers.1.compute.phase": "false"}))
        r = 0.0005
        op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
        lstar = crossing(op, "l", "far_distance", 2 * r)
        good = math.isfinite(lstar) and abs(lstar - lstar_ref) <= tolerance * lstar_ref
        ok &= good
        fit.append((1.0 / sigma, lstar))
        rows.append([sigma, "2.127", "%.4f" % lstar_ref, "%.4f" % lstar,
                     "%+.2f%%" % (100 * (lstar / lstar_ref - 1)), "%.1f s" % wall, "yes" if good else "NO"])
    # r -> 0: least squares of l* = a + b x, x = 1 / sigma.
    n = len(fit)
    mx, my = sum(x for x, _ in fit) / n, sum(y for _, y in fit) / n
    b = sum((x - mx) * (y - my) for x, y in fit) / sum((x - mx) ** 2 for x, _ in fit)
    a = my - b * mx
    limit_good = abs(a - 2.127) <= (0.02 if quick else 0.005) * 2.127
    ok &= limit_good
    rows.append(["r->0 (fit)", "2.127", "2.1268", "%.4f" % a, "%+.2f%%" % (100 * (a / 2.127 - 1)), "", "yes" if limit_good else "NO"])
    print_table("first self-contact in a rigid frictionless sphere (paper: l* = 2.127 as r -> 0); tolerance %.1f%% per "
                "sigma against the finite-r reference" % (100 * tolerance),
                ["sigma", "paper r->0", "reference(sigma)", "tendril", "vs reference", "wall", "within"], rows,
                os.path.join(out, "first_contact.csv"))
    return ok


CASES = {"first_contact": first_contact}


# ---------------------------------------------------------------- the polar field (Supplementary Note 3)

def winding_plateaus(rows, min_span=0.1):
    """The folds of a run: maximal stretches of observations on which the centreline winds an
    integer n times about its least-spread axis and a half-plane from that axis cuts n strands
    (order_parameters' winding_number and strands), lasting at least min_span * l. Returns
    [(n, l_first, l_last, rows)] in order, stretches of the same n separated by a short
    transient merged."""
    runs = []
    for r in rows:
        w, strands, l = number(r.get("winding_number")), number(r.get("strands")), number(r.get("l"))
        n = round(abs(w)) if math.isfinite(w) else -1
        clean = n >= 1 and abs(abs(w) - n) < 0.02 and strands == n
        if clean and runs and runs[-1][0] == n and runs[-1][4]:
            runs[-1][2] = l
            runs[-1][3].append(r)
        else:
            runs.append([n if clean else -1, l, l, [r], clean])
    plateaus = []
    for n, l0, l1, rs, clean in runs:
        if not clean or l1 - l0 < min_span * l0:
            continue
        if plateaus and plateaus[-1][0] == n:
            plateaus[-1][2] = l1
            plateaus[-1][3] += rs
        else:
            plateaus.append([n, l0, l1, rs])
    return [tuple(p) for p in plateaus]


def bundle_bending(rows, n):
    """U_b l / (n^2 pi) over the middle half (in l) of a plateau: 1 for a bundle of n strands on
    one circle of radius l R_f / n (U_b R_f / EI = n^2 pi / l), the median of the observations
    (the fold's ends are transients: the fold settling, the bundle buckling again)."""
    l0, l1 = number(rows[0]["l"]), number(rows[-1]["l"])
    mid = [number(r["bending"]) * number(r["l"]) / (n * n * math.pi) for r in rows
           if l0 + 0.25 * (l1 - l0) <= number(r["l"]) <= l1 - 0.25 * (l1 - l0)]
    mid = sorted(v for v in mid if math.isfinite(v))
    return mid[len(mid) // 2] if mid else math.nan


def bundle_buckling(rows, n, tolerance=0.05):
    """The first l, past the first quarter of a plateau, at which the bundle's bending leaves the
    n-fold circle's n^2 pi / l by more than `tolerance`: where the bundle buckles (nan: not in
    the plateau)."""
    l0, l1 = number(rows[0]["l"]), number(rows[-1]["l"])
    for r in rows:
        l, ub = number(r["l"]), number(r["bending"])
        if l >= l0 + 0.25 * (l1 - l0) and ub * l / (n * n * math.pi) > 1 + tolerance:
            return l
    return math.nan


def buckling_onset(rows, tolerance=0.05):
    """The first l at which the ring's bending energy leaves the circle's pi / l (in E I / R_f)
    by more than `tolerance`: where the growing circle buckles."""
    for r in rows:
        l, ub = number(r.get("l")), number(r.get("bending"))
        if math.isfinite(l) and math.isfinite(ub) and ub > (1 + tolerance) * math.pi / l:
            return l
    return math.nan


def polar_field(runner, size, out):
    """Supplementary Note 3: a ring in an attractive polar field folds with windings n = 2k - 1.

    The paper: a ring growing in a polar field Phi ~ rho^p folds in a cascade of windings
    n = 1, 3, 5, ... (m = 2 each time), where a sheet gives n = 3^k. Ours: ring_in_polar_field.yaml
    (kappa = 3, p = 2, Newmark with 5 % damping), the plateaus of order_parameters' winding_number
    and strands against l; per fold the paper's n, ours, the l at which it appears, and two closed
    forms: the circle buckles out of plane at T R^2 / EI = 4, l = (4 / kappa)^(1/3), and an n-fold
    circle of radius l R_f / n stores U_b R_f / EI = n^2 pi / l (the median of U_b l / (n^2 pi)
    over the middle half of a fold's plateau is 1 within 3 %), and a bundle of n frictionless
    strands buckles at kappa (l / n)^3 / n = 4 (where a run sees it; 15 % for the dynamics' lag).
    """
    quick = size == "quick"
    kappa, p = 3.0, 2.0
    settings = {"l_end": 2.6} if quick else {"l_end": 10.0}
    folds_wanted = 2 if quick else 3
    run_dir, wall = runner.run("polar_field", "paper/ring_in_polar_field.yaml", settings)
    op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
    plateaus = winding_plateaus(op)
    rows, ok = [], True
    l_buckle, l_closed = buckling_onset(op), (4 / kappa) ** (1 / (p + 1))
    # Dynamics passes the bifurcation late (the seed load fades, the mode grows from it): 15 %.
    good = math.isfinite(l_buckle) and l_closed <= l_buckle <= 1.15 * l_closed
    ok &= good
    rows.append(["buckling of the circle", "l = (4/kappa)^(1/3) = %.4f" % l_closed, "%.4f" % l_buckle, "", "", "",
                 "yes" if good else "NO"])
    for k in range(1, folds_wanted + 1):
        paper = 2 * k - 1
        if k <= len(plateaus):
            n, l0, l1, on = plateaus[k - 1]
            # The n-fold circle (n >= 3; the single ring's circle is the buckling row above).
            ratio = bundle_bending(on, n) if n >= 3 else math.nan
            good = n == paper and (n < 3 or abs(ratio - 1) < 0.03)
            paper_text = "n = %d" % paper + (" (a sheet: %d)" % 3 ** (k - 1) if k >= 3 else "")
            rows.append(["fold %d" % (k - 1), paper_text, "n = %d" % n, "%.3f" % l0, "%.3f" % l1,
                         "%.4f" % ratio if n >= 3 else "", "yes" if good else "NO"])
            # A bundle of n frictionless strands (n EI, radius l R_f / n) buckles like the ring,
            # at T R^2 / (n EI) = 4: kappa (l / n)^(p+1) / n = 4. Checked when the run sees it.
            l_b = bundle_buckling(on, n) if n >= 3 else math.nan
            if math.isfinite(l_b):
                l_cb = n * (4 * n / kappa) ** (1 / (p + 1))
                good_b = l_cb <= l_b <= 1.15 * l_cb
                ok &= good_b
                rows.append(["bundle of %d buckles" % n, "l = n (4n/kappa)^(1/3) = %.4f" % l_cb, "%.4f" % l_b, "", "", "",
                             "yes" if good_b else "NO"])
        else:
            good = False
            rows.append(["fold %d" % (k - 1), "n = %d" % paper, "none", "", "", "", "NO"])
        ok &= good
    rows.append(["wall", "", "%.1f s" % wall, "", "", "", ""])
    print_table("a ring growing in a polar field (paper, Supplementary Note 3: windings n = 2k - 1, not 3^k); "
                "kappa = %g, p = %g, %s elements, to l = %g" % (kappa, p, "64", settings["l_end"]),
                ["what", "paper / closed form", "tendril", "from l", "to l", "U_b l/(n^2 pi)", "within"], rows,
                os.path.join(out, "polar_field.csv"))
    return ok


def injection_vs_uniform(runner, size, out):
    """Growth by injection and uniform growth at low friction give the same morphology.

    The paper (experiments grow by injection, the simulations uniformly): at low friction the
    morphology does not depend on how the length enters. Ours: the polar-field ring past its
    first self-contact and first fold, grown uniformly (ring_in_polar_field.yaml, per_length = 1:
    the field's pull per unit length kept, as on the injected ring) and by injection at one node
    (ring_injection_in_polar_field.yaml), mu = 0: the same winding n and strands (the paper's
    n = 3 of the first fold), first self-contact l (far_distance = 2r) and fold l within 5 %,
    the bending energy at the end within 3 % of each other, and the fold's bundle the n-fold
    circle (U_b R_f / EI = n^2 pi / l, median over the plateau's middle half) within 3 %.
    """
    quick = size == "quick"
    # The template's growth rate (faster growth did not take fewer CPU seconds: injection's
    # insertions keep Newmark's steps near 2e-6 s).
    l_end, lam = 2.2, 10
    seeds = [1] if quick else [1, 2]
    r = 0.0005
    rows, ok = [], True
    for seed in seeds:
        measured = {}
        for mode, scene, extra in (("uniform", "paper/ring_in_polar_field.yaml", {"per_length": 1}),
                                   ("injection", "paper/ring_injection_in_polar_field.yaml", {})):
            run_dir, wall = runner.run("%s_seed%d" % (mode, seed), scene, dict(extra, l_end=l_end, seed=seed, **{"lambda": lam}))
            op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
            last = op[-1]
            plateaus = winding_plateaus(op)
            measured[mode] = {"n": plateaus[-1][0] if plateaus else -1,
                              "fold": plateaus[-1][1] if plateaus else math.nan,
                              "circle": bundle_bending(plateaus[-1][3], plateaus[-1][0]) if plateaus else math.nan,
                              "contact": crossing(op, "l", "far_distance", 2 * r),
                              "strands": number(last["strands"]), "winding": abs(number(last["winding_number"])),
                              "D": number(last.get("turning_disorder")),
                              "ub": number(last["bending"]), "l": number(last["l"]), "wall": wall}
        u, i = measured["uniform"], measured["injection"]
        same_n = u["n"] == i["n"] == 3
        rel = lambda a, b: abs(a / b - 1) if math.isfinite(a) and math.isfinite(b) and b else math.inf
        close_l = rel(i["contact"], u["contact"]) < 0.05 and rel(i["fold"], u["fold"]) < 0.05
        ub_close = rel(i["ub"], u["ub"]) < 0.03 and all(abs(m["circle"] - 1) < 0.03 for m in (u, i))
        good = same_n and close_l and ub_close
        ok &= good
        for mode, m in (("uniform", u), ("injection", i)):
            rows.append([seed, mode, "n = 3", "%d" % m["n"], "%d" % m["strands"], "%.4f" % m["contact"], "%.3f" % m["fold"],
                         "%.3f" % m["D"], "%.3f" % m["ub"], "%.4f" % m["circle"],
                         "%.1f s" % m["wall"], ("yes" if good else "NO") if mode == "injection" else ""])
    print_table("growth by injection against uniform growth in the polar field, mu = 0, lambda = %g, to l = %g (paper: "
                "the same morphology); tolerance: same n, contact and fold l 5 %%, U_b 3 %%" % (lam, l_end),
                ["seed", "growth", "paper", "n", "strands", "first contact l", "fold l", "D", "U_b R_f/EI at the end",
                 "U_b l/(n^2 pi)", "wall", "same"], rows, os.path.join(out, "injection_vs_uniform.csv"))
    return ok


# ------------------------------------------------ the rigid sphere past first self-contact
# Both cases run scenes/paper/ring_in_rigid_sphere_contact.yaml (Newmark, self-contact, wall and
# self friction mu, a naturally straight filament).

CONTACT_SCENE = "paper/ring_in_rigid_sphere_contact.yaml"


def interpolate(rows, x_key, y_key, x):
    """y at x, linear between the two rows around it (rows ordered by x); nan outside."""
    pts = [(number(r.get(x_key)), number(r.get(y_key))) for r in rows]
    pts = [(a, b) for a, b in pts if math.isfinite(a) and math.isfinite(b)]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1 and x1 > x0:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return math.nan


def grown_to(run_dir, l_end):
    """The run reached l_end: the last observation's growth exp(lambda t), lambda = 1, and its l."""
    op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
    last = op[-1] if op else {}
    # The length may fall short of the growth by the axial compression (2 % in a ring stuck to
    # the wall by friction); a ring that never buckled stays near l = 1.
    return op, math.exp(number(last.get("time"))) >= 0.999 * l_end and number(last.get("l")) >= 0.9 * l_end


def bending_energy(runner, size, out):
    """Fig. 3a: U_b against l past first contact in a rigid frictionless sphere, with eq. 1 and eq. 2.

    The paper: U_b follows eq. 1 (the e-cone rim, an elastica on the sphere) up to the first
    self-contact l*, then eq. 2 (the spiral: a coil of inclination theta and four semicircles at
    the poles), "in excellent agreement" with its simulations, weakly oscillating. Ours: the
    order_parameters observer's `bending` (U_b R_f/(E_f I_f), the beam's bending energy part as in
    energy.csv) at a few l, against `tendril reference` at sigma = 20 (eq. 1 before l*, eq. 2 after).
    The coil inclination theta (the inset): eq. 2's relation l = (R_f/r) sin theta + pi/2 - theta
    against the observer's `coil_inclination`, the angular half-width of the band the coil's turns
    cover (docs/order-parameters.md); within [-0.25, 2] r/R_f of eq. 2's (repro/README.md says
    why). The picture (OUT/bending_energy.png) draws both.
    """
    quick = size == "quick"
    sigma = 20
    settings = {"resolution": 64, "l_end": 4} if quick else {"resolution": 128, "l_end": 4}
    points = [1.5, 2.0, 2.5, 3.0, 3.5, 3.85]
    theta_points = [2.5, 3.0, 3.5, 3.85]
    tol_eq1, tol_eq2 = 0.03, (0.08 if quick else 0.06)  # relative
    # 41 reference points (each eq. 1 point is a shooting solve: 200 took a minute); the checked l
    # are the reference's own points nearest to `points`, ours interpolated between observations.
    ref = runner.reference("--sigma", str(sigma), "--l", "1:%g" % settings["l_end"], "--points", "41")
    grid = [number(r["l"]) for r in ref]
    points = [min(grid, key=lambda g: abs(g - l)) for l in points]
    run_dir, wall = runner.run("bending_energy_sigma%d" % sigma, CONTACT_SCENE, dict(settings, sigma=sigma, mu=0))
    op, complete = grown_to(run_dir, settings["l_end"])
    lstar = number(ref[0]["l_star"])
    rows, ok = [], complete
    for l in points:
        eq = "eq1" if l < lstar else "eq2"
        paper, ours = number(ref[grid.index(l)][eq]), interpolate(op, "l", "bending", l)
        tol = tol_eq1 if eq == "eq1" else tol_eq2
        good = math.isfinite(ours) and abs(ours - paper) <= tol * paper
        ok &= good
        rows.append(["%.4f" % l, "eq. 1" if eq == "eq1" else "eq. 2", "%.3f" % paper, "%.3f" % ours,
                     "%+.1f%%" % (100 * (ours / paper - 1)), "%.0f%%" % (100 * tol), "yes" if good else "NO"])
    print_table("Fig. 3a: U_b R_f/EI of the ring in a rigid frictionless sphere, sigma = %d, %d elements, "
                "mu = 0 (paper: eq. 1 before l* = %.4f, eq. 2 after; run %.1f s%s)"
                % (sigma, settings["resolution"], lstar, wall, "" if complete else ", DID NOT REACH l_end"),
                ["l", "reference", "paper", "tendril", "vs paper", "tolerance", "within"], rows,
                os.path.join(out, "bending_energy.csv"))
    # The inset: theta in units of the tube's angular radius rho = r / R_f (one turn more in the
    # band moves its edge by rho). Eq. 2 counts theta R_f / r turns continuously and assumes the
    # densest coil, so ours is not below it (less the 0.25 rho the two resolutions differ by);
    # ours is wider by the packing's gaps, the shorter S-curves and rearrangements of one turn:
    # at most 2 rho (measured: 0.7 to 1.7 rho at 64 and 128 elements, repro/README.md).
    with open(os.path.join(run_dir, "order_parameters.json")) as f:
        used = json.load(f)  # the observer's r and R_f = L(0) / 2 pi (R - r in the rigid sphere)
    rho = number(used.get("radius")) / number(used.get("R_f"))
    low, high = -0.25, 2.0
    theta_rows = []
    for l in [min(grid, key=lambda g: abs(g - x)) for x in theta_points]:
        paper, ours = number(ref[grid.index(l)]["theta"]), interpolate(op, "l", "coil_inclination", l)
        diff = (ours - paper) / rho
        good = math.isfinite(diff) and low <= diff <= high
        ok &= good
        theta_rows.append(["%.4f" % l, "%.4f" % paper, "%.4f" % ours, "%+.2f" % diff, "%.3f" % interpolate(op, "l", "coil_fraction", l),
                           "%g..%g" % (low, high), "yes" if good else "NO"])
    print_table("Fig. 3a inset: coil inclination theta (rad) of the spiral, eq. 2's l = (R_f/r) sin theta + pi/2 - theta "
                "against the band half-width of our coil (r/R_f = %.4f)" % rho,
                ["l", "eq. 2", "tendril", "(tendril - eq. 2) R_f/r", "coil share", "tolerance", "within"], theta_rows,
                os.path.join(out, "bending_energy_theta.csv"))
    plot_bending_energy(ref, op, lstar, sigma, os.path.join(out, "bending_energy.png"), rho, low, high)
    return ok


def plot_bending_energy(ref, op, lstar, sigma, path, rho, low, high):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, axt) = plt.subplots(1, 2, figsize=(10, 4.2))
    col = lambda rows, k: [number(r.get(k)) for r in rows]
    ax.plot(col(ref, "l"), col(ref, "eq1"), "k-", label="eq. 1 (e-cone rim)")
    ax.plot(col(ref, "l"), col(ref, "eq2"), "k--", label="eq. 2 (spiral)")
    ax.plot(col(op, "l"), col(op, "bending"), "C0.", ms=3, label="tendril, mu = 0")
    ax.axvline(lstar, color="0.6", lw=0.8)
    ax.set(xscale="log", yscale="log", xlabel="l", ylabel="U_b R_f / (E_f I_f)", title="sigma = %d" % sigma)
    ax.legend()
    eq2 = [r for r in ref if math.isfinite(number(r.get("theta")))]
    axt.plot(col(eq2, "l"), col(eq2, "theta"), "k-", label="eq. 2: l = (R_f/r) sin theta + pi/2 - theta")
    axt.fill_between(col(eq2, "l"), [t + low * rho for t in col(eq2, "theta")], [t + high * rho for t in col(eq2, "theta")],
                     color="0.85", label="checked: eq. 2 %+g .. %+g r/R_f" % (low, high))
    after = [r for r in op if number(r.get("l")) > lstar]
    axt.plot(col(after, "l"), col(after, "coil_inclination"), "C0.", ms=3, label="tendril: band half-width of the coil")
    axt.axvline(lstar, color="0.6", lw=0.8)
    # Just past l* the saddle is no coil yet (its lobes read up to 0.7 rad): the axis stops at 0.3.
    axt.set(xlabel="l", ylabel="coil inclination theta (rad)", title="inset of Fig. 3a", ylim=(0, 0.3),
            xlim=(lstar - 0.1, max(col(ref, "l"))))
    axt.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    tmp = path + ".tmp%d.png" % os.getpid()
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    plt.close(fig)


def disorder_friction(runner, size, out):
    """Fig. 4a: turning disorder D against friction mu in a rigid sphere, several realizations.

    The paper (Fig. 4a, at l = 10, 6-10 realizations): D ~ 0 in the spiral phase at low mu, clearly
    positive in the classical phase, the transition near mu ~ 0.5. Ours: D of the last state of
    runs at sigma = 20 with wall and self friction mu_s = mu, mu_d = 0.9 mu, one per seed, mean and
    standard error per mu, at a reduced l (l = 10 is out of reach here: repro/README.md). Reproduced
    when the lowest mu is ordered (mean D below the classifier's 0.2) and the highest is clearly
    more disordered: mean D(high) - mean D(low) > 0.2 and > 2 combined standard errors.
    """
    quick = size == "quick"
    mus = [0.0, 1.0] if quick else [0.0, 0.3, 0.6, 1.0]
    seeds = [1, 2] if quick else [1, 2, 3]
    settings = {"resolution": 64, "l_end": 2.5} if quick else {"resolution": 64, "l_end": 3}
    rows, stats = [], {}
    for mu in mus:
        values, walls, reached = [], [], True
        for seed in seeds:
            # Only the last state is used: observe every 50th step (the files are rewritten as
            # they grow, which took a quarter of a frictional run's 50,000 steps).
            run_dir, wall = runner.run("disorder_mu%g_seed%d" % (mu, seed), CONTACT_SCENE,
                                       dict(settings, sigma=20, mu=mu, seed=seed,
                                            **{"observers.%d.every" % i: 50 for i in range(3)}))
            op, complete = grown_to(run_dir, settings["l_end"])
            reached &= complete
            values.append(number(op[-1].get("turning_disorder")) if op else math.nan)
            walls.append(wall)
        n = len(values)
        mean = sum(values) / n
        se = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1) / n) if n > 1 else math.nan
        stats[mu] = (mean, se, reached)
        rows.append(["%g" % mu, "spiral (D ~ 0)" if mu < 0.5 else "classical (D > 0)", "%.3f" % mean, "%.3f" % se,
                     " ".join("%.3f" % v for v in values), "%.0f s" % sum(walls), "yes" if reached else "NO"])
    (lo, lo_se, lo_ok), (hi, hi_se, hi_ok) = stats[mus[0]], stats[mus[-1]]
    gap = hi - lo
    ok = lo_ok and hi_ok and lo < 0.2 and gap > 0.2 and gap > 2 * math.hypot(lo_se, hi_se)
    print_table("Fig. 4a: turning disorder D against mu, rigid sphere (epsilon -> 0), sigma = 20, %d elements, "
                "l = %g (paper: l = 10), %d seeds (paper: spiral at low mu, classical above mu ~ 0.5); "
                "D(mu = %g) - D(mu = %g) = %.3f, 2 SE = %.3f: %s"
                % (settings["resolution"], settings["l_end"], len(seeds), mus[-1], mus[0], gap,
                   2 * math.hypot(lo_se, hi_se), "ordered below, disordered above" if ok else "NOT separated"),
                ["mu", "paper", "mean D", "SE", "runs", "wall", "reached l"], rows,
                os.path.join(out, "disorder_friction.csv"))
    return ok



CASES["polar_field"] = polar_field
CASES["injection_vs_uniform"] = injection_vs_uniform
CASES.update(bending_energy=bending_energy, disorder_friction=disorder_friction)


def main(argv):
    ap = argparse.ArgumentParser(prog="tendril repro", description=__doc__.split("\n")[0])
    ap.add_argument("case", nargs="?", help="what to reproduce (--list names them)")
    ap.add_argument("--size", choices=("quick", "full"), default="quick")
    ap.add_argument("--out", help="where the runs and tables go (default: a temporary folder, removed)")
    ap.add_argument("--list", action="store_true", help="name the cases and what they reproduce")
    args = ap.parse_args(argv)
    if args.list or not args.case:
        for name, fn in CASES.items():
            print("%-*s  %s" % (max(map(len, CASES)), name, fn.__doc__.strip().splitlines()[0]))
        return 0 if args.list else 2
    if args.case not in CASES:
        print("tendril repro: no case '%s' (known: %s)" % (args.case, ", ".join(CASES)), file=sys.stderr)
        return 2
    out = args.out or tempfile.mkdtemp(prefix="tendril_repro_")
    os.makedirs(out, exist_ok=True)
    try:
        runner = Runner(out)
        start = time.monotonic()
        ok = CASES[args.case](runner, args.size, out)
        print("%s: %s in %.1f s (size %s); tables in %s" % (args.case, "reproduced" if ok else "NOT reproduced",
                                                           time.monotonic() - start, args.size,
                                                           out if args.out else "(removed)"))
        return 0 if ok else 1
    except InputError as e:
        print("tendril repro: " + str(e), file=sys.stderr)
        return 2
    except RuntimeError as e:
        print("tendril repro: " + str(e), file=sys.stderr)
        return 1
    finally:
        if not args.out:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
