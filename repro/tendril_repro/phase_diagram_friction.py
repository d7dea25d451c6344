"""Fig. 5 (lower half) at reduced resolution: the four phases over epsilon and mu at sigma = 30, gamma = 1e4.

The paper: a cut through the phase space at fixed sigma and gamma holds all four morphologies.
Without friction a stiff sheet keeps the ring coiling (spiral) and a soft one lets it fold
(folded); friction enforces locality, trapping the ring in the disordered classical phase in a
stiff sheet, and in a soft sheet, which then wraps tightly around the ring, forcing it to twist
(warped: torsion and sheet-sheet contact). Mixed states lie between. Ours: one `tendril sweep` of
scenes/paper/ring_in_sheet.yaml over epsilon x mu (sigma = 30, gamma = 1e4, a level-4 sheet as
the upper half's thin row needs, 64 elements, to l = 4 as the paper's snapshots), each run
classified by the order-parameters observer at its end. Checked: the four corners have the
paper's phases (stiff sheet: spiral at mu = 0, classical at the largest mu; soft sheet: folded
at mu = 0, warped at the largest mu); in no epsilon column does an ordered run (spiral, folded)
lie at a larger mu than a disordered one (classical, warped); in no mu row does a run that
leaves the sheet alone (spiral, classical) lie at a softer sheet than one that deforms it
(folded, warped). The brackets of both transitions are printed and drawn
(phase_diagram_friction.png); the paper's boundaries are drawn, not tabulated, so only these
qualitative features are checked.
"""
import os

from .common import number, print_table
from .phase_diagram import draw, phases

SCENE = "paper/ring_in_sheet.yaml"
SIZES = {
    # The four corners: 4 runs on a level-4 sheet, each 1-3 h on one core.
    "quick": {"epsilon": [10, 10000], "mu": [0, 1]},
    # 3 x 3: 9 runs (a job for `tendril sweep --slurm` or a night).
    "full": {"epsilon": [10, 1000, 10000], "mu": [0, 0.5, 1]},
}
# A run that stalls stops after four hours with its checkpoint and is reported as not
# finished; rerunning the command continues it.
SETTINGS = {"sigma": 30, "gamma": 10000, "level": 4, "resolution": 64, "l_end": 4, "integrator.wall_time": 14400}
ORDERED = {"spiral", "folded"}        # low friction: global rearrangements order the ring
DISORDERED = {"classical", "warped"}  # friction traps it
SHEET_AT_REST = {"spiral", "classical"}  # the sheet holds its shape
SHEET_DEFORMED = {"folded", "warped"}    # the ring deforms the sheet around it
CORNERS = {("low", "low"): "spiral", ("low", "high"): "classical", ("high", "low"): "folded", ("high", "high"): "warped"}


def out_of_order(grid, lower, upper, axis):
    """Pairs of runs (a, b) on one line of the other axis where a run of `upper` lies below (in
    `axis`: 0 epsilon, 1 mu) a run of `lower`: the transition lower -> upper must rise along it."""
    bad = []
    for a, va in grid.items():
        for b, vb in grid.items():
            if a[1 - axis] == b[1 - axis] and a[axis] < b[axis] and va["phase"] in upper and vb["phase"] in lower:
                bad.append((a, b))
    return sorted(bad)


def brackets(grid, lower, upper, axis):
    """Per line of the other axis: (its value, the largest `axis` value of a `lower` run, the
    smallest of an `upper` run), where every lower run lies below every upper one."""
    out = []
    for line in sorted({k[1 - axis] for k in grid}):
        on = [(k[axis], v["phase"]) for k, v in grid.items() if k[1 - axis] == line]
        lo = [x for x, p in on if p in lower]
        hi = [x for x, p in on if p in upper]
        if lo and hi and max(lo) < min(hi):
            out.append((line, max(lo), min(hi)))
    return out


def analyse(results, out, title, wall):
    """Classifies the sweep's runs, checks the corners and the order of the transitions, prints
    and writes the table and the picture; returns whether the paper's picture is reproduced."""
    grid = phases(results, ("epsilon", "mu"))
    eps = sorted({e for e, _ in grid})
    mus = sorted({m for _, m in grid})
    rows, ok = [], True
    for (e, m), v in sorted(grid.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        corner = ("low" if e == eps[0] else "high" if e == eps[-1] else None,
                  "low" if m == mus[0] else "high" if m == mus[-1] else None)
        paper = CORNERS.get(corner, "")
        good = (not paper or v["phase"] == paper) and v["finished"]
        ok &= good
        rows.append(["epsilon = %g, mu = %g" % (e, m), paper, v["phase"],
                     "%.3f" % number(v.get("order_parameters.last.turning_disorder")),
                     "%.3f" % number(v.get("order_parameters.last.torsional_order")),
                     "%.3f" % number(v.get("order_parameters.last.contact_fraction")),
                     v.get("order_parameters.last.strands", ""),
                     "%.0f" % number(v.get("wall_time.total")), "yes" if good else "NO"])
    checks = [("friction disorders the ring (ordered below disordered in mu)", out_of_order(grid, ORDERED, DISORDERED, 1)),
              ("a soft sheet deforms (at rest below deformed in epsilon)", out_of_order(grid, SHEET_AT_REST, SHEET_DEFORMED, 0))]
    for what, bad in checks:
        ok &= not bad
        rows.append([what, "no exception", "none" if not bad else "; ".join("(%g, %g) vs (%g, %g)" % (a + b) for a, b in bad),
                     "", "", "", "", "", "yes" if not bad else "NO"])
    columns = brackets(grid, ORDERED, DISORDERED, 1)
    for e, lo, hi in columns:
        rows.append(["ordered -> disordered at epsilon = %g" % e, "", "mu in (%g, %g)" % (lo, hi), "", "", "", "", "", ""])
    lines = brackets(grid, SHEET_AT_REST, SHEET_DEFORMED, 0)
    for m, lo, hi in lines:
        rows.append(["sheet at rest -> deformed at mu = %g" % m, "", "epsilon in (%g, %g)" % (lo, hi), "", "", "", "", "", ""])
    picture = os.path.join(out, "phase_diagram_friction.png")
    drawn = draw(grid, lines, None, picture, title, ylabel="mu = mu_s (mu_d = 0.9 mu_s)", ylog=False, columns=columns)
    print_table(title + " (sweep %.0f s%s)" % (wall, "; picture " + picture if drawn else ""),
                ["what", "paper", "tendril", "D", "<theta_3^2> L^2", "Omega_c / Omega", "strands", "wall s", "within"], rows,
                os.path.join(out, "phase_diagram_friction.csv"))
    return ok


def adopt_frictionless_runs(runner, grid):
    """Without friction this cut's runs are the upper half's gamma = 1e4 row (the same scene and
    numbers on the same level-4 sheet; only the wall-time limit differs). Where
    `tendril repro phase_diagram --size full` finished one under the same --out, it is copied in
    rather than made again: hours each."""
    for e in grid["epsilon"]:
        if 0 in grid["mu"]:
            source = os.path.join(runner.root, "phase_diagram", "runs",
                                  "epsilon=%g_gamma=%g_level=%d_seed=1" % (e, SETTINGS["gamma"], SETTINGS["level"]))
            runner.adopt("phase_diagram_friction", "epsilon=%g_mu=0_seed=1" % e, source, SCENE,
                         dict(SETTINGS, epsilon=e, mu=0, seed=1))


def phase_diagram_friction(runner, size, out):
    grid = SIZES[size]
    adopt_frictionless_runs(runner, grid)
    spec = {"scene": SCENE, "grid": {"epsilon": grid["epsilon"], "mu": grid["mu"]}, "seeds": [1],
            "set": dict(SETTINGS), "threads_per_run": 1}
    results, wall = runner.sweep("phase_diagram_friction", spec)
    title = ("Fig. 5 (lower half): phases at sigma = %g, gamma = %g, l = %g; level %d sheet, %d elements"
             % (SETTINGS["sigma"], SETTINGS["gamma"], SETTINGS["l_end"], SETTINGS["level"], SETTINGS["resolution"]))
    return analyse(results, out, title, wall)


phase_diagram_friction.__doc__ = __doc__
