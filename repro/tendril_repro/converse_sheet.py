"""The converse problem in the sheet: a fixed ring in a shrinking elastic sheet takes the morphologies of growth.

The paper (Discussion): "an invariant filament getting gradually compressed by a shrinking
shell yields the same morphologies" as a growing one; sigma (and possibly gamma) decrease over
time, and the analytical and scaling arguments hold with l := L / 2 pi R_f, R_f no longer
constant. Ours: scenes/paper/ring_in_shrinking_sheet.yaml, whose sheet reference shrinks so
that l(t) = R_f(0) / R_f(t) = exp(t), against scenes/paper/ring_in_sheet.yaml growing as
l = exp(t) from the same start (sigma = 20, gamma = 400, epsilon = 1e4, mu = 0), side by side:
first self-contact, the folds (plateaus of winding number and strands) and each bundle's
U_b R_f / EI l / (n^2 pi) over its plateau (1 for n strands on one circle; in the shrinking
sheet R_f is R_f(t) = R_f(0) / l, so the observer's `bending`, measured against R_f(0), is
divided by l). Reproduced when the shrinking sheet folds the ring into the bundles growth
does, in the same order, each on its circle within 3 %.
"""
import math
import os

from .common import crossing, number, print_table, read_csv
from .folds import bundle_bending, winding_plateaus

GROWTH = "paper/ring_in_sheet.yaml"
SHRINKING = "paper/ring_in_shrinking_sheet.yaml"


def as_growth(rows):
    """A shrinking run's observations in growth's terms: l = exp(t) (the ring keeps its length,
    so the observer's l stays 1) and U_b R_f(t) / EI = bending / l."""
    out = []
    for r in rows:
        l = math.exp(number(r.get("time")))
        out.append(dict(r, l="%.12g" % l, bending="%.12g" % (number(r.get("bending")) / l)))
    return out


def folds_of(rows):
    """[(n, l where the plateau starts, U_b l / (n^2 pi) over it)] of a run's observations."""
    return [(n, l0, bundle_bending(on, n) if n >= 3 else math.nan) for n, l0, _, on in winding_plateaus(rows)]


def reference_scale(p, l):
    """The shrinking scene's s at l = exp(t): s = (R_f(0) / l + h/2 + 1.05 r) / (R - sag)."""
    r = 0.0005
    R = p["sigma"] * r
    h = R / math.sqrt(p["gamma"])
    sag = (1.0515 * R / 2 ** p["level"]) ** 2 / (6 * R)
    R_f = R - h / 2 - r - sag - 0.05 * r
    return (R_f / l + h / 2 + 1.05 * r) / (R - sag)


def converse_sheet(runner, size, out):
    settings = {"level": 3, "resolution": 128 if size == "quick" else 256, "l_end": 4, "sigma": 20, "gamma": 400,
                "epsilon": 1e4, "mu": 0}
    r = 0.0005
    reuse = {"integrator.newton": "reuse"}  # the fastest on a level-3 sheet (bench/price_list)
    shrink_dir, shrink_wall = runner.run("converse_sheet_shrinking", SHRINKING, dict(settings, **reuse))
    grow_dir, grow_wall = runner.run("converse_sheet_growth", GROWTH, dict(settings, **reuse))
    grow = read_csv(os.path.join(grow_dir, "order_parameters.csv"))
    shrink = as_growth(read_csv(os.path.join(shrink_dir, "order_parameters.csv")))
    ok = True
    reached = [bool(op) and number(op[-1]["l"]) >= 0.99 * settings["l_end"] for op in (grow, shrink)]
    ok &= all(reached)
    rows = [["first self-contact", "l = %.4f" % crossing(grow, "l", "far_distance", 2 * r),
             "l = %.4f" % crossing(shrink, "l", "far_distance", 2 * r), ""]]
    g_folds, s_folds = folds_of(grow), folds_of(shrink)
    for k in range(max(len(g_folds), len(s_folds))):
        g = g_folds[k] if k < len(g_folds) else None
        s = s_folds[k] if k < len(s_folds) else None
        good = bool(g and s) and g[0] == s[0] and (s[0] < 3 or abs(s[2] - 1) < 0.03)
        ok &= good

        def cell(f):
            if not f:
                return "none"
            return "n = %d from l = %.3f%s" % (f[0], f[1], ", U_b l/(n^2 pi) = %.4f" % f[2] if f[0] >= 3 else "")
        rows.append(["fold %d" % k, cell(g), cell(s), "yes" if good else "NO"])
    # The shrinking sheet's sigma and gamma when it folds (its thickness stays): where the
    # phase diagram is to be read at that moment.
    if len(s_folds) > 1:
        s = reference_scale(settings, s_folds[1][1])
        rows.append(["sigma, gamma when the shrinking sheet folds", "20, 400 (fixed)",
                     "%.2f, %.0f" % (settings["sigma"] * s, settings["gamma"] * s * s), ""])
    for op, name in ((grow, "growth"), (shrink, "shrinking sheet")):
        last = op[-1] if op else {}
        rows.append(["at the end (%s)" % name, "", "l = %.3f: winding %.3f, %s strands" % (
            number(last.get("l")), number(last.get("winding_number")), last.get("strands", "")), ""])
    print_table("The converse problem in the sheet: sigma = 20, gamma = 400, epsilon = 1e4, mu = 0 at the start; "
                "level %d sheet, %d elements, to l = %g (growth %.0f s, shrinking %.0f s%s)"
                % (settings["level"], settings["resolution"], settings["l_end"], grow_wall, shrink_wall,
                   "" if all(reached) else ", a run DID NOT REACH l_end"),
                ["what", "growing ring", "shrinking sheet", "same"], rows, os.path.join(out, "converse_sheet.csv"))
    return ok


converse_sheet.__doc__ = __doc__
