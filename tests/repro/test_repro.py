#!/usr/bin/python3
"""Test of `tendril repro`: each case at its quick size through the CLI; the exit status, the
printed comparison and the table it wrote agree, and the numbers are the paper's."""
import csv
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


def main(bindir):
    tendril = os.path.join(bindir, "tendril")
    tmp = tempfile.mkdtemp(prefix="tendril_repro_test_")
    try:
        p = subprocess.run([tendril, "repro", "--list"], capture_output=True, text=True)
        check(p.returncode == 0 and "first_contact" in p.stdout, "repro --list names the cases")
        p = subprocess.run([tendril, "repro", "no_such_case"], capture_output=True, text=True)
        check(p.returncode == 2 and "no case 'no_such_case'" in p.stderr, "an unknown case is bad input (2)")
        first_contact(tendril, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
