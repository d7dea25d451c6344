#!/usr/bin/python3
"""Fig. 5's lower half, the analysis (repro/tendril_repro/phase_diagram_friction.py) on synthetic
sweep tables over epsilon x mu whose phases are known: friction disorders the ring above a
critical mu, a soft sheet deforms above a critical epsilon. The case must name the four corners,
bracket both transitions, draw the picture and say reproduced; a wrong corner, an ordered run
above a disordered one in its column, a sheet at rest softer than a deformed one in its row, and
an unfinished run must each make it say not reproduced. Usage:
test_phase_diagram_friction_analysis.py REPRO_SOURCE_DIR"""
import csv
import importlib
import importlib.util
import io
import os
import sys
import tempfile
from contextlib import redirect_stdout

sys.path.insert(0, sys.argv[1])
pf = importlib.import_module("tendril_repro.phase_diagram_friction")
failures = []
EPS = [10, 1000, 10000]
MUS = [0, 0.5, 1]


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL: " + msg)


def table(phase_of):
    rows = []
    for e in EPS:
        for m in MUS:
            p = phase_of(e, m)
            rows.append({"run": "epsilon=%g_mu=%g_seed=1" % (e, m), "epsilon": str(e), "mu": str(m),
                         "status": "finished" if p != "interrupted" else "", "reason": "",
                         "order_parameters.last.phase": p if p != "interrupted" else "",
                         "order_parameters.last.turning_disorder": "0.5" if p in ("classical", "warped") else "0",
                         "order_parameters.last.torsional_order": "20" if p == "warped" else "0.1",
                         "order_parameters.last.contact_fraction": "0.1" if p == "warped" else "0",
                         "order_parameters.last.strands": "3", "order_parameters.last.l": "3.1",
                         "wall_time.total": "3600"})
    return rows


def paper(e, m):  # disordered from mu = 0.5 on; the sheet deforms from epsilon = 1000 on
    return {(False, False): "spiral", (False, True): "classical", (True, False): "folded",
            (True, True): "warped"}[(e >= 1000, m >= 0.5)]


def analyse(rows, out):
    with redirect_stdout(io.StringIO()) as printed:
        ok = pf.analyse(rows, out, "synthetic", 1.0)
    return ok, printed.getvalue()


def main():
    out = tempfile.mkdtemp(prefix="phase_diagram_friction_test_")
    ok, printed = analyse(table(paper), out)
    check(ok, "the paper's four phases are reproduced:\n" + printed)
    with open(os.path.join(out, "phase_diagram_friction.csv"), newline="") as f:
        written = {r["what"]: r for r in csv.DictReader(f)}
    check(written["epsilon = 10, mu = 1"]["paper"] == "classical" and written["epsilon = 10000, mu = 0"]["paper"] == "folded",
          "the corners are named")
    check(written["epsilon = 1000, mu = 0.5"]["paper"] == "", "an inner run has no expected phase")
    for e in EPS:
        check(written["ordered -> disordered at epsilon = %g" % e]["tendril"] == "mu in (0, 0.5)", "the mu bracket at %g" % e)
    for m in MUS:
        check(written["sheet at rest -> deformed at mu = %g" % m]["tendril"] == "epsilon in (10, 1000)", "the epsilon bracket at %g" % m)
    if importlib.util.find_spec("matplotlib"):
        check(os.path.getsize(os.path.join(out, "phase_diagram_friction.png")) > 1000, "the picture is drawn")
    else:
        print("matplotlib missing: the picture is not checked")

    def with_run(key, phase):
        return lambda e, m: phase if (e, m) == key else paper(e, m)
    # A wrong corner.
    check(not analyse(table(with_run((10000, 1), "folded")), out)[0], "a folded soft sheet at mu = 1 is not the paper's")
    # An ordered run above a disordered one in its column (an inner run, so no corner decides).
    ok, printed = analyse(table(lambda e, m: "spiral" if (e, m) == (10, 0.5) else
                                "classical" if (e, m) == (10, 0) else paper(e, m)), out)
    check(not ok and "(10, 0) vs (10, 0.5)" in printed, "disorder below order is found:\n" + printed)
    # A sheet at rest at a softer sheet than a deformed one in its row.
    ok, printed = analyse(table(lambda e, m: "warped" if (e, m) == (10, 0.5) else
                                "classical" if (e, m) == (1000, 0.5) else paper(e, m)), out)
    check(not ok and "(10, 0.5) vs (1000, 0.5)" in printed, "rest above deformed is found:\n" + printed)
    # Mixed runs may sit anywhere between.
    check(analyse(table(with_run((1000, 0.5), "mixed")), out)[0], "a mixed run between the phases is allowed")
    # An unfinished run.
    ok, printed = analyse(table(with_run((1000, 0), "interrupted")), out)
    check(not ok and "at l = 3.10" in printed, "an unfinished run is named and not reproduced:\n" + printed)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
