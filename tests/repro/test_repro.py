#!/usr/bin/python3
"""Test of `tendril repro`: each case at its quick size through the CLI; the exit status, the
printed comparison and the table it wrote agree, and the numbers are the paper's."""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def first_contact(tendril, tmp):
    out = os.path.join(tmp, "first_contact")
    p = subprocess.run([tendril, "repro", "first_contact", "--out", out], capture_output=True, text=True)
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "first_contact: exit %d" % p.returncode)
    check("paper: l* = 2.127 as r -> 0" in p.stdout, "first_contact: the paper's value is printed")
    check("first_contact: reproduced" in p.stdout, "first_contact: the verdict is printed")
    with open(os.path.join(out, "first_contact.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    by_sigma = {r["sigma"]: r for r in rows}
    check(set(by_sigma) == {"20", "40", "r->0 (fit)"}, "first_contact: rows " + str(sorted(by_sigma)))
    for sigma in ("20", "40"):
        r = by_sigma.get(sigma)
        if r:
            ours, ref = float(r["tendril"]), float(r["reference(sigma)"])
            check(abs(ours / ref - 1) < 0.01, "first_contact: sigma %s: %s against %s" % (sigma, ours, ref))
            check(r["tendril"] in p.stdout, "first_contact: the table printed is the table written")
    fit = by_sigma.get("r->0 (fit)")
    if fit:
        # The paper's r -> 0 value (Guven & Vazquez-Montejo 2012), independent of this code.
        check(abs(float(fit["tendril"]) / 2.127 - 1) < 0.02, "first_contact: r -> 0 limit " + fit["tendril"])


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def polar_field(tendril, tmp):
    out = os.path.join(tmp, "polar_field")
    p = subprocess.run([tendril, "repro", "polar_field", "--out", out], capture_output=True, text=True)
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "polar_field: exit %d" % p.returncode)
    check("polar_field: reproduced" in p.stdout, "polar_field: the verdict is printed")
    rows = {r["what"]: r for r in read_table(os.path.join(out, "polar_field.csv"))}
    # Supplementary Note 3: the folds wind n = 2k - 1 times (1, 3, ...), not 3^k.
    for k in (1, 2):
        r = rows.get("fold %d" % (k - 1))
        check(r is not None and r["tendril"] == "n = %d" % (2 * k - 1), "polar_field: fold %d is n = %d: %s" % (k - 1, 2 * k - 1, r))
    # Closed forms: the circle buckles out of plane at T R^2 / EI = 4, l = (4 / 3)^(1/3) for
    # kappa = 3, p = 2 (dynamics passes it a little late); a bundle of 3 strands on one circle
    # stores U_b R_f / EI = 9 pi / l.
    b = rows.get("buckling of the circle")
    if b:
        l_cr = (4 / 3) ** (1 / 3)
        check(l_cr <= float(b["tendril"]) <= 1.15 * l_cr, "polar_field: buckling at l = %s (closed form %.4f)" % (b["tendril"], l_cr))
    f = rows.get("fold 1")
    if f and f["U_b l/(n^2 pi)"]:
        check(abs(float(f["U_b l/(n^2 pi)"]) - 1) < 0.03, "polar_field: the 3-fold bundle's bending " + f["U_b l/(n^2 pi)"])


def injection_vs_uniform(tendril, tmp):
    out = os.path.join(tmp, "injection_vs_uniform")
    p = subprocess.run([tendril, "repro", "injection_vs_uniform", "--out", out], capture_output=True, text=True)
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "injection_vs_uniform: exit %d" % p.returncode)
    rows = read_table(os.path.join(out, "injection_vs_uniform.csv"))
    check({r["growth"] for r in rows} == {"uniform", "injection"}, "injection_vs_uniform: both growth modes")
    for r in rows:
        # The first fold of the polar field winds 3 times (Supplementary Note 3, n = 2k - 1), by
        # either growth; the bundle is the 3-fold circle, U_b R_f / EI = 9 pi / l.
        check(r["n"] == "3" and r["strands"] == "3", "injection_vs_uniform: %s: n = %s, strands %s" % (r["growth"], r["n"], r["strands"]))
        check(abs(float(r["U_b l/(n^2 pi)"]) - 1) < 0.03, "injection_vs_uniform: %s bundle %s" % (r["growth"], r["U_b l/(n^2 pi)"]))
    u = [r for r in rows if r["growth"] == "uniform"]
    i = [r for r in rows if r["growth"] == "injection"]
    for a, b in zip(u, i):
        check(abs(float(b["first contact l"]) / float(a["first contact l"]) - 1) < 0.05,
              "injection_vs_uniform: first contact %s against %s" % (b["first contact l"], a["first contact l"]))
    # The rigid frictionless sphere: both ways of growing coil into the spiral, touching
    # themselves first where the elastica on the sphere does and storing eq. 2's bending energy
    # (both computed here from `tendril reference`, not read from the table).
    sphere = read_table(os.path.join(out, "injection_vs_uniform_sphere.csv"))
    check({r["growth"] for r in sphere} == {"uniform", "injection"}, "injection_vs_uniform: both growth modes in the sphere")
    ref = subprocess.run([tendril, "reference", "--sigma", "20", "--l", "3:3", "--points", "1"], capture_output=True, text=True)
    ref = list(csv.DictReader(ref.stdout.splitlines()))[0]
    for r in sphere:
        check(float(r["D"]) < 0.2, "injection_vs_uniform: sphere, %s: D = %s, not a spiral" % (r["growth"], r["D"]))
        check(abs(float(r["first contact l"]) / float(ref["l_star"]) - 1) < 0.01,
              "injection_vs_uniform: sphere, %s: first contact %s against the elastica's %s" % (r["growth"], r["first contact l"], ref["l_star"]))
        check(abs(float(r["U_b R_f/EI at the end"]) / float(ref["eq2"]) - 1) < 0.08,
              "injection_vs_uniform: sphere, %s: U_b %s against eq. 2's %s" % (r["growth"], r["U_b R_f/EI at the end"], ref["eq2"]))


def run_case(tendril, tmp, case):
    out = os.path.join(tmp, case)
    p = subprocess.run([tendril, "repro", case, "--out", out], capture_output=True, text=True)
    print(p.stdout + p.stderr)
    check(p.returncode == 0, "%s: exit %d" % (case, p.returncode))
    check("%s: reproduced" % case in p.stdout, "%s: the verdict is printed" % case)
    path = os.path.join(out, case + ".csv")
    if not os.path.isfile(path):
        check(False, "%s: %s written" % (case, path))
        return p, []
    with open(path, newline="") as f:
        return p, list(csv.DictReader(f))


def bending_energy(tendril, tmp):
    """Fig. 3a at sigma = 20: ours against eq. 1 and eq. 2 of `tendril reference`, each value
    also computed here from the reference directly (not from the table it is checked against)."""
    p, rows = run_case(tendril, tmp, "bending_energy")
    ref = subprocess.run([tendril, "reference", "--sigma", "20", "--l", "1:4", "--points", "41"],
                         capture_output=True, text=True)
    check(ref.returncode == 0, "bending_energy: tendril reference runs")
    table = {float(r["l"]): r for r in csv.DictReader(ref.stdout.splitlines())}
    l_star = float(next(iter(table.values()))["l_star"])
    kinds = set()
    for r in rows:
        l, ours = float(r["l"]), float(r["tendril"])
        near = min(table, key=lambda x: abs(x - l))
        eq = "eq1" if l < l_star else "eq2"
        kinds.add(eq)
        paper = float(table[near][eq])
        # eq. 1 is the exact elastica before contact; eq. 2 the paper's approximation of the spiral.
        tol = 0.03 if eq == "eq1" else 0.08
        check(abs(ours / paper - 1) < tol, "bending_energy: l = %g: %g against %s %g" % (l, ours, eq, paper))
        check(r["tendril"] in p.stdout, "bending_energy: the table printed is the table written")
    check(kinds == {"eq1", "eq2"}, "bending_energy: both sides of l* are checked (%s)" % sorted(kinds))
    check(os.path.getsize(os.path.join(tmp, "bending_energy", "bending_energy.png")) > 10000,
          "bending_energy: the picture is written")
    # The inset: our coil's band half-width against eq. 2's theta, solved here from the paper's
    # l = (R_f/r) sin theta + pi/2 - theta with R_f/r = sigma - 1 = 19 (the rigid sphere's R_f = R - r).
    # Ours lies above (eq. 2 assumes the densest coil) by at most two tube radii r/R_f: at 64 and
    # 128 elements it was +0.7 .. +1.7 r/R_f, the two within 0.22 r/R_f of each other (repro/README.md).
    rho = 1 / 19

    def eq2_theta(l):
        lo, hi = 0.0, math.pi / 2
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if (1 / rho) * math.sin(mid) + math.pi / 2 - mid < l else (lo, mid)
        return lo

    theta_rows = read_table(os.path.join(tmp, "bending_energy", "bending_energy_theta.csv"))
    check(len(theta_rows) >= 3 and min(float(r["l"]) for r in theta_rows) > l_star and max(float(r["l"]) for r in theta_rows) > 3.5,
          "bending_energy: theta at three or more l past l* up to l > 3.5: %s" % [r["l"] for r in theta_rows])
    for r in theta_rows:
        l, ours = float(r["l"]), float(r["tendril"])
        paper = eq2_theta(l)
        check(abs(float(r["eq. 2"]) - paper) < 1e-3, "bending_energy: eq. 2's theta at l = %g: %s, solved here %.4f" % (l, r["eq. 2"], paper))
        check(-0.25 <= (ours - paper) / rho <= 2, "bending_energy: theta at l = %g: %g against eq. 2 %.4f" % (l, ours, paper))
        check(r["tendril"] in p.stdout, "bending_energy: the theta table printed is the table written")


def disorder_friction(tendril, tmp):
    """Fig. 4a: D small (spiral) at mu = 0, large (classical) at mu = 1, the paper's sides of its
    transition near mu = 0.5; levels from the paper's D ~ 0 (spiral) and D > 0 (classical)."""
    p, rows = run_case(tendril, tmp, "disorder_friction")
    by_mu = {float(r["mu"]): r for r in rows}
    check(min(by_mu, default=1) < 0.5 < max(by_mu, default=0), "disorder_friction: mu on both sides of 0.5")
    if by_mu:
        lo, hi = by_mu[min(by_mu)], by_mu[max(by_mu)]
        check(float(lo["mean D"]) < 0.2, "disorder_friction: spiral at low mu, D = " + lo["mean D"])
        check(float(hi["mean D"]) - float(lo["mean D"]) > 0.2, "disorder_friction: classical at high mu, D = " + hi["mean D"])
        check(all(r["reached l"] == "yes" for r in rows), "disorder_friction: every run reached its l")


def converse(tendril, tmp):
    """The converse problem: the shrinking sphere's first contact at the l* a ring grown in a
    sphere of the sigma of that moment has, sigma then = (20 - 1) / l* + 1 (R_f shrinks as
    exp(-t) from R - r), U_b on eq. 1 and eq. 2 at that sigma, the spiral without friction and
    the classical morphology with mu = 1."""
    p, rows = run_case(tendril, tmp, "converse")
    by_what = {r["what"]: r for r in rows}
    star = by_what.get("first self-contact l*")
    check(star is not None, "converse: the first contact row")
    if star:
        lstar, ref = float(star["tendril"]), float(star["growth at that sigma"].split("=")[1])
        check(abs(lstar / ref - 1) < 0.01, "converse: l* %g against l*(sigma) %g" % (lstar, ref))
        check(abs(float(star["sigma then"]) - (19 / lstar + 1)) < 2e-3, "converse: sigma at first contact")
        check(1.95 < ref < 2.127, "converse: the reference l* lies below the thin limit 2.127")
    for r in rows:
        if r["what"].startswith("U_b"):
            ours, paper = float(r["tendril"]), float(r["growth at that sigma"].split("=")[1])
            check(abs(ours / paper - 1) <= float(r["tolerance"].rstrip("%")) / 100, "converse: " + r["what"])
    spiral = [r for r in rows if r["what"].startswith("turning") and r["friction"] == "mu = 0"]
    classical = [r for r in rows if r["what"].startswith("turning") and r["friction"] == "mu = 1"]
    check(len(spiral) == 1 and float(spiral[0]["tendril"]) < 0.2, "converse: the spiral without friction")
    check(classical and all(float(r["tendril"]) > 0.2 for r in classical), "converse: classical with mu = 1")
    check(rows and all(r["within"] == "yes" for r in rows), "converse: every row within")


def main(bindir):
    tendril = os.path.join(bindir, "tendril")
    tmp = tempfile.mkdtemp(prefix="tendril_repro_test_")
    try:
        p = subprocess.run([tendril, "repro", "--list"], capture_output=True, text=True)
        check(p.returncode == 0 and "first_contact" in p.stdout, "repro --list names the cases")
        p = subprocess.run([tendril, "repro", "no_such_case"], capture_output=True, text=True)
        check(p.returncode == 2 and "no case 'no_such_case'" in p.stderr, "an unknown case is bad input (2)")
        # `test_repro.py BINDIR [CASE...]`: the named cases (tests/repro/CMakeLists.txt runs the
        # slower ones as tests of their own, so they run in parallel).
        cases = sys.argv[2:] or ["first_contact"]
        for case in cases:
            globals()[case](tendril, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
