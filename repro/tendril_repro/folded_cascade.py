"""Fig. 3b: a ring growing in a soft thin sheet folds again and again, its windings n = 3^k.

The paper (sigma = 20, gamma = 400, epsilon = 1e4, mu = 0): the ring folds into a bundle of n
strands, the bundle expands at U_b R_f / EI = n pi R_f / R_b = n^2 pi / l (its n strands on one
circle of radius R_b = l R_f / n) while stretching the sheet, until it buckles at a critical
radius R_c and folds again, tripling n (n = prod (2 m_k - 1), m_k = 2); the predominant energy
alternates between the filament's bending U_b and the sheet's membrane U_m; over the cascade
U_b ~ l^alpha, alpha = 0.80 +- 0.02 (R_c / R_f ~ l^((1 - alpha) / 2)). Ours:
scenes/paper/ring_in_sheet.yaml, the plateaus of order_parameters' winding number and strands
(folds), U_b l / (n^2 pi) over the middle half of each plateau (1 within 3 %), for each refold
that the membrane took over while the bundle before it expanded and the bending after that
bundle buckled, and alpha through the bundles' buckling points (where U_b leaves
n^2 pi / l by 5 %: U_b = pi l (R_f / R_c)^2) when the run has two of them.
"""
import math
import os

from .common import crossing, number, print_table, read_csv
from .folds import buckling_onset, bundle_bending, bundle_buckling, winding_plateaus

SCENE = "paper/ring_in_sheet.yaml"


def predominance_changes(rows, min_span=0.05):
    """Where the predominant energy changes: [(l, 'membrane' or 'bending')], each change lasting
    at least min_span * l (so that a fold's transient does not count)."""
    changes, state, since = [], None, None
    for r in rows:
        b, m, l = number(r["bending"]), number(r["membrane"]), number(r["l"])
        if not (math.isfinite(b) and math.isfinite(m)):
            continue
        now = "bending" if b >= m else "membrane"
        if now != state and (since is None or since[0] != now):
            since = (now, l)
        if since and since[0] != state and l - since[1] >= min_span * since[1]:
            if state is not None:
                changes.append((since[1], since[0]))
            state = since[0]
    return changes


def refold_alternation(changes, l_fold_prev, l_buckle_prev, l_fold):
    """How a refold alternates the predominant energy: the previous bundle stretches the sheet
    until the membrane predominates, and after it buckles the bending takes over again, before
    the next fold. Returns (l where the membrane took over, l where the bending did), each nan
    when missing."""
    membrane = [l for l, who in changes if who == "membrane" and l_fold_prev < l < l_buckle_prev]
    bending = [l for l, who in changes if who == "bending" and l_buckle_prev < l <= l_fold]
    return (membrane[-1] if membrane else math.nan), (bending[0] if bending else math.nan)


def folded_cascade(runner, size, out):
    quick = size == "quick"
    settings = ({"level": 3, "resolution": 128, "l_end": 4} if quick
                else {"level": 3, "resolution": 256, "l_end": 14})
    settings.update({"integrator.newton": "reuse", "sigma": 20, "gamma": 400, "epsilon": 1e4, "mu": 0})
    # The bundle of three buckles at l ~ 6.8 and has folded into nine by l = 11.44; a plateau
    # counts from a tenth of its l on, so the n = 9 fold is seen from l ~ 12.6.
    folds_wanted = 2 if quick else 3
    r = 0.0005
    run_dir, wall = runner.run("folded_cascade", SCENE, settings)
    op = read_csv(os.path.join(run_dir, "order_parameters.csv"))
    reached = bool(op) and math.exp(number(op[-1]["time"])) >= 0.999 * settings["l_end"]
    ok = reached
    plateaus = winding_plateaus(op)
    changes = predominance_changes(op)
    rows = [["first self-contact", "", "l = %.4f" % crossing(op, "l", "far_distance", 2 * r), "", "", "", "", ""]]
    buckling = []
    for k in range(folds_wanted):
        paper = 3 ** k
        if k >= len(plateaus):
            rows.append(["fold %d" % k, "n = %d" % paper, "none", "", "", "", "", "NO"])
            ok = False
            continue
        n, l0, l1, on = plateaus[k]
        ratio = bundle_bending(on, n) if n >= 3 else math.nan
        # A refold (k >= 2) follows the alternation: the membrane took over while the previous
        # bundle expanded, the bending after it buckled. The first fold comes out of the ring.
        alternation = ""
        alternates = True
        if k >= 2 and len(buckling) >= 1:
            l_m, l_c = refold_alternation(changes, plateaus[k - 1][1], buckling[-1][0], l0)
            alternates = math.isfinite(l_m) and math.isfinite(l_c)
            alternation = "U_m at %.3f, U_b at %.3f" % (l_m, l_c)
        elif k >= 2:
            alternates = False
        good = n == paper and (n < 3 or abs(ratio - 1) < 0.03) and alternates
        ok &= good
        rows.append(["fold %d" % k, "n = %d" % paper, "n = %d" % n, "%.3f" % l0, "%.3f" % l1,
                     "%.4f" % ratio if n >= 3 else "", alternation, "yes" if good else "NO"])
        l_b = bundle_buckling(on, n) if n >= 3 else math.nan
        if math.isfinite(l_b):
            ub = next(number(x["bending"]) for x in on if number(x["l"]) >= l_b)
            buckling.append((l_b, ub))
            rows.append(["bundle of %d buckles" % n, "", "l = %.3f" % l_b, "", "", "U_b R_f/EI = %.3f" % ub,
                         "R_c/R_f = %.3f" % math.sqrt(math.pi * l_b / ub), ""])
    for l, who in changes:
        rows.append(["%s takes over" % who, "U_b and U_m alternate", "l = %.3f" % l, "", "", "", "", ""])
    # alpha through the buckling points: the single ring's (where its U_b leaves the circle's
    # pi / l by 5 %, as the bundles' criterion) and each bundle's. Two points below l = 13, and
    # the criterion moves them (repro/README.md gives the spread); the paper fits four folds.
    if buckling and plateaus:
        l_ring = buckling_onset(plateaus[0][3])
        if math.isfinite(l_ring):
            buckling.insert(0, (l_ring, next(number(x["bending"]) for x in op if number(x["l"]) >= l_ring)))
            rows.insert(2, ["ring buckles", "", "l = %.3f" % l_ring, "", "", "U_b R_f/EI = %.3f" % buckling[0][1],
                            "R_c/R_f = %.3f" % math.sqrt(math.pi * l_ring / buckling[0][1]), ""])
    if len(buckling) >= 2:
        (la, ua), (lb, ub) = buckling[0], buckling[-1]
        alpha = math.log(ub / ua) / math.log(lb / la)
        good = abs(alpha - 0.80) <= 0.05
        ok &= good
        rows.append(["U_b ~ l^alpha through the buckling points", "alpha = 0.80 +- 0.02", "%.3f" % alpha, "%.3f" % la,
                     "%.3f" % lb, "", "", "yes" if good else "NO"])
    else:
        rows.append(["U_b ~ l^alpha", "alpha = 0.80 +- 0.02", "needs two buckling points", "", "", "", "", ""])
    last = op[-1] if op else {}
    rows.append(["at the end", "", "winding %.3f, %s strands" % (number(last.get("winding_number")), last.get("strands", "")),
                 "", "%.3f" % number(last.get("l")), "U_b R_f/EI = %.3f" % number(last.get("bending")),
                 "U_m R_f/EI = %.3f" % number(last.get("membrane")), ""])
    print_table("Fig. 3b: the folded cascade in a sheet, sigma = 20, gamma = 400, epsilon = 1e4, mu = 0; level %d sheet, "
                "%d elements, to l = %g (run %.0f s%s)" % (settings["level"], settings["resolution"], settings["l_end"], wall,
                                                           "" if reached else ", DID NOT REACH l_end"),
                ["what", "paper", "tendril", "from l", "to l", "U_b l/(n^2 pi)", "predominant energy before the fold", "within"], rows,
                os.path.join(out, "folded_cascade.csv"))
    return ok


folded_cascade.__doc__ = __doc__
