#!/usr/bin/python3
"""The folded cascade's analysis (repro/tendril_repro/folded_cascade.py) on a synthetic run whose
answers are known in closed form: a ring on its circle (U_b R_f/EI = pi/l) that buckles at
l = 2, a transient, a bundle of three on its circle (9 pi/l) from l = 3 that buckles at l = 6,
a transient; the membrane energy overtakes the bending twice. The case must find the folds
n = 1, 3, the bundle's U_b l/(9 pi) = 1, the buckling points one grid step past l = 2 and 6
(its 5 % criterion), alpha through them, and where the predominant energy changes.
Usage: test_folded_cascade_analysis.py REPRO_SOURCE_DIR"""
import csv
import importlib
import math
import os
import sys
import tempfile

sys.path.insert(0, sys.argv[1])
fc = importlib.import_module("tendril_repro.folded_cascade")
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def row(l, winding, strands, bending, membrane):
    return {"time": "%.12g" % math.log(l), "l": "%.12g" % l, "winding_number": winding, "strands": strands,
            "bending": "%.12g" % bending, "membrane": "%.12g" % membrane, "far_distance": 0.01 if l < 2.5 else 0.0009}


def synthetic():
    rows, h = [], 0.005
    for i in range(int(9 / h) + 1):
        l = 1 + i * h
        if l < 2:
            rows.append(row(l, 1, 1, math.pi / l, 8 * (l - 1)))               # membrane ahead from l = 1.3
        elif l < 2.5:
            rows.append(row(l, 1, 1, math.pi / l * (1 + 20 * (l - 2)), 1))     # the ring buckles at 2
        elif l < 3:
            rows.append(row(l, 2.12, 2, 7, 1))                                 # a transient
        elif l < 6.5:
            grow = 1 + 20 * (l - 6) if l > 6 else 1
            rows.append(row(l, 3, 3, 9 * math.pi / l * grow, 0.5 + 4 * max(0, l - 4.5)))  # the bundle, buckling at 6
        else:
            rows.append(row(l, 0, 6, 18, 4))
    return rows


class FakeRunner:
    def __init__(self, folder):
        self.folder = folder

    def run(self, name, scene, settings):
        return self.folder, 1.0


def main():
    tmp = tempfile.mkdtemp(prefix="tendril_fold_analysis_")
    rows = synthetic()
    with open(os.path.join(tmp, "order_parameters.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    out = os.path.join(tmp, "out")
    os.makedirs(out)
    fc.folded_cascade(FakeRunner(tmp), "full", out)
    with open(os.path.join(out, "folded_cascade.csv"), newline="") as f:
        listed = list(csv.DictReader(f))
    table = {r["what"]: r for r in listed}
    check(table["fold 0"]["tendril"] == "n = 1", "fold 0 is the ring")
    check(table["fold 1"]["tendril"] == "n = 3" and table["fold 1"]["from l"] == "3.000", "fold 1: three strands from l = 3")
    check(abs(float(table["fold 1"]["U_b l/(n^2 pi)"]) - 1) < 1e-9, "the bundle on its circle: U_b l/(9 pi) = 1")
    # One grid step past the buckling: U_b is 1.1 times the circle's there.
    l1, l3 = 2.005, 6.005
    check(table["ring buckles"]["tendril"] == "l = %.3f" % l1, "the ring buckles at 2.005: " + table["ring buckles"]["tendril"])
    check(table["bundle of 3 buckles"]["tendril"] == "l = %.3f" % l3, "the bundle buckles at 6.005")
    alpha = math.log((9 * math.pi / l3 * 1.1) / (math.pi / l1 * 1.1)) / math.log(l3 / l1)
    row_alpha = table["U_b ~ l^alpha through the buckling points"]
    check(abs(float(row_alpha["tendril"]) - alpha) < 1e-3, "alpha %s against %.4f" % (row_alpha["tendril"], alpha))
    changes = [(r["what"].split()[0], float(r["tendril"].split("=")[1])) for r in listed if r["what"].endswith("takes over")]
    # Where the synthetic energies cross: 8 (l - 1) = pi / l; the ring's buckling (membrane 1 from
    # l = 2); 0.5 + 4 (l - 4.5) = 9 pi / l; the bundle's buckling past the membrane.
    def root(f, a, b):
        for _ in range(100):
            a, b = (a, (a + b) / 2) if f(a) * f((a + b) / 2) <= 0 else ((a + b) / 2, b)
        return a
    want = [("membrane", root(lambda l: 8 * (l - 1) - math.pi / l, 1, 2)), ("bending", 2.0),
            ("membrane", root(lambda l: 0.5 + 4 * (l - 4.5) - 9 * math.pi / l, 4.5, 6)),
            ("bending", root(lambda l: 9 * math.pi / l * (1 + 20 * (l - 6)) - (0.5 + 4 * (l - 4.5)), 6, 6.5))]
    check(len(changes) == len(want) and all(c[0] == w[0] and abs(c[1] - w[1]) <= 0.006 for c, w in zip(changes, want)),
          "the alternation: %s against %s" % (changes, want))
    # The synthetic bundle's alpha is 1, outside the paper's 0.80 +- 0.02: the case says so.
    check(row_alpha["within"] == "NO", "alpha far from the paper's is not reproduced")
    # A refold's alternation: the membrane took over between the previous fold (3) and that
    # bundle's buckling (6), the bending between the buckling and the refold (11).
    l_m, l_b = fc.refold_alternation([(2.0, "membrane"), (2.5, "bending"), (5.0, "membrane"), (7.0, "bending"),
                                      (12.0, "membrane")], 3.0, 6.0, 11.0)
    check((l_m, l_b) == (5.0, 7.0), "refold alternation: %s" % ((l_m, l_b),))
    l_m, l_b = fc.refold_alternation([(2.0, "membrane"), (7.0, "bending")], 3.0, 6.0, 11.0)
    check(math.isnan(l_m) and l_b == 7.0, "no membrane predominance during the bundle: %s" % ((l_m, l_b),))
    l_m, l_b = fc.refold_alternation([(5.0, "membrane"), (11.5, "bending")], 3.0, 6.0, 11.0)
    check(l_m == 5.0 and math.isnan(l_b), "the bending took over only after the refold: %s" % ((l_m, l_b),))
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
