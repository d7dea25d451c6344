#!/usr/bin/python3
"""The phase diagram's analysis (repro/tendril_repro/phase_diagram.py) on synthetic sweep tables
whose boundary is known: a 4 x 3 grid over epsilon and gamma where a run folds when
log10 epsilon > b(log10 gamma) for a quadratic b, and coils below. The case must classify every
run, bracket the boundary in each gamma row, fit the quadratic through the brackets' middles
exactly, draw the picture, and say reproduced; a spiral placed at a weaker confinement than a
fold, a boundary rising with gamma, a wrong corner and a failed run must each make it say not
reproduced. The sweep's runs carry each gamma row's sheet level (the full size's thin row on level
4), finest rows first. Usage: test_phase_diagram_analysis.py REPRO_SOURCE_DIR"""
import csv
import importlib
import importlib.util
import io
import math
import os
import sys
import tempfile
from contextlib import redirect_stdout

sys.path.insert(0, sys.argv[1])
pd = importlib.import_module("tendril_repro.phase_diagram")
failures = []
EPS = [10, 100, 1000, 10000]
GAM = [100, 1000, 10000]


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def table(phase_of):
    rows = []
    for e in EPS:
        for g in GAM:
            p = phase_of(e, g)
            rows.append({"run": "epsilon=%g_gamma=%g_seed=1" % (e, g), "epsilon": str(e), "gamma": str(g),
                         "status": "failed" if p == "failed" else "finished", "reason": "no convergence" if p == "failed" else "",
                         "order_parameters.last.phase": "" if p == "failed" else p,
                         "order_parameters.last.winding_number": "3" if p == "folded" else "0",
                         "order_parameters.last.strands": "3" if p == "folded" else "2",
                         "order_parameters.last.turning_disorder": "1" if p == "folded" else "0",
                         "order_parameters.last.chirality": "0.4", "wall_time.total": "600"})
    return rows


def boundary(x):  # log10 epsilon_c against x = log10 gamma: 3.5 at gamma = 100, 2.2 at 1000, 0.3 at 10^4
    return 3.5 - 1.0 * (x - 2) - 0.3 * (x - 2) ** 2


def smooth(e, g):
    return "folded" if math.log10(e) > boundary(math.log10(g)) else "spiral"


def analyse(rows, out):
    with redirect_stdout(io.StringIO()) as printed:
        ok = pd.analyse(rows, out, "synthetic", 1.0)
    return ok, printed.getvalue()


def main():
    out = tempfile.mkdtemp(prefix="phase_diagram_test_")
    grid = pd.phases(table(smooth))
    check(grid[(10.0, 100.0)]["phase"] == "spiral" and grid[(10000.0, 10000.0)]["phase"] == "folded", "corners")
    # The rows' brackets: gamma 100 folds from 10^4 (3.5 < 4), 1000 from 1000 (2.2 < 3), 10^4
    # everywhere.
    brackets = pd.boundary_brackets(grid)
    check(brackets == [(100.0, 1000.0, 10000.0), (1000.0, 100.0, 1000.0)], "brackets with both phases: %s" % brackets)
    # gamma = 10^4 folds everywhere: no bracket there (no spiral). Add a spiral at epsilon = 10 by
    # moving the boundary's last point: then the quadratic through three middles is exact.
    def three_rows(e, g):
        if g == 10000:
            return "folded" if e > 10 else "spiral"
        return smooth(e, g)
    brackets = pd.boundary_brackets(pd.phases(table(three_rows)))
    check(len(brackets) == 3 and brackets[2] == (10000.0, 10.0, 100.0), "three brackets: %s" % brackets)
    coeffs = pd.fit_boundary(brackets)
    mids = [(math.log10(g), 0.5 * (math.log10(lo) + math.log10(hi))) for g, lo, hi in brackets]
    check(all(abs(sum(c * x ** k for k, c in enumerate(coeffs)) - y) < 1e-9 for x, y in mids),
          "the quadratic passes through the three middles: %s" % coeffs)
    line = pd.fit_boundary(brackets[:2])
    check(len(line) == 2 and abs(line[1] - (mids[1][1] - mids[0][1])) < 1e-12, "a line through two rows: %s" % line)
    check(pd.fit_boundary(brackets[:1]) is None, "no fit from one row")

    ok, printed = analyse(table(three_rows), out)
    check(ok, "the smooth synthetic diagram is reproduced:\n" + printed)
    with open(os.path.join(out, "phase_diagram.csv"), newline="") as f:
        written = list(csv.DictReader(f))
    check(len([r for r in written if r["what"].startswith("epsilon = ")]) == 12, "one table row per run")
    check(any(r["what"] == "boundary at gamma = 1000" and r["tendril"] == "epsilon in (100, 1000)" for r in written),
          "the bracket at gamma = 1000 is printed")
    if importlib.util.find_spec("matplotlib"):
        check(os.path.getsize(os.path.join(out, "phase_diagram.png")) > 1000, "the picture is drawn")
    else:
        print("matplotlib missing: the picture is not checked")

    # A spiral at a weaker confinement than a fold (epsilon 1000, gamma 10^4 folds below it).
    def island(e, g):
        return "spiral" if (e, g) == (10000, 10000) else three_rows(e, g)
    check(pd.weaker_spirals(pd.phases(table(island))) == [(10000.0, 10000.0)], "the out-of-place spiral is found")
    check(not analyse(table(island), out)[0], "an out-of-place spiral is not reproduced")
    # The boundary rising with gamma.
    def rising(e, g):
        return "folded" if math.log10(e) > {100: 1.5, 1000: 2.5, 10000: 3.5}[g] else "spiral"
    check(not analyse(table(rising), out)[0], "a boundary rising with gamma is not reproduced")
    # A failed run.
    def failed(e, g):
        return "failed" if (e, g) == (100, 1000) else three_rows(e, g)
    ok, printed = analyse(table(failed), out)
    check(not ok and "failed: no convergence" in printed, "a failed run is named and not reproduced")
    # Mixed runs near the boundary are allowed.
    def mixed(e, g):
        return "mixed" if (e, g) == (1000, 1000) else three_rows(e, g)
    check(analyse(table(mixed), out)[0], "a mixed run near the boundary is allowed")

    # The sweep's runs: every epsilon x gamma once, with its row's level, the level-4 row first.
    full = pd.sweep_points("full")
    check(sorted((p["epsilon"], p["gamma"]) for p in full) == sorted((e, g) for e in EPS for g in GAM),
          "the full sweep is the 4 x 3 grid: %s" % full)
    check(all(p["level"] == (4 if p["gamma"] == 10000 else 3) for p in full), "gamma = 1e4 on level 4, the rest on 3")
    check([p["gamma"] for p in full[:4]] == [10000] * 4, "the level-4 row starts first")
    check(all(p["level"] == 3 for p in pd.sweep_points("quick")), "the quick sweep is all level 3")
    check(all(p.get("integrator.newton") == ("reuse" if p["level"] == 3 else None) for p in full),
          "level 3 with newton: reuse, level 4 with the template's krylov")
    check(pd.levels_text({100: 3, 1000: 3, 10000: 4}) == "level 3 sheet (level 4 at gamma = 10000)"
          and pd.levels_text({100: 3}) == "level 3 sheet", "the title names the levels")
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
